// Topology of 2D cages shared by the 2D coordinate kernels: face index checks and loop order.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// Throws InvalidInput "<owner>: face j refers to vertex k of nv" for the first face end that is
/// not a vertex of the cage (owner names the caller, e.g. "GreenCoordinates2D").
void checkFaceIndices(const Cage2& cage, const std::string& owner);

/// The face indices ordered into runs along their loops: each run follows the unique outgoing
/// edge of each end vertex, so consecutive entries share a vertex. Any face list works (broken
/// runs restart). The face indices must be valid (checkFaceIndices).
std::vector<int> chainOrder(const Cage2& cage);

}  // namespace gc
