// Validation of cages (closed, manifold, consistently oriented, no degenerate elements, finite)
// and re-orientation of inward loops/components.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// Checks a 3D cage: finite coordinates, face indices in range, no zero-length edge, no zero-area
/// face, every edge shared by exactly two faces with opposite directions. Throws InvalidInput
/// naming `source` and the element. Components whose orientation is inward (judged by nesting:
/// a component inside an odd number of others must enclose negative volume) are flipped (vertex
/// order b <-> c); a warning is appended per flipped component. Returns the flipped faces.
std::vector<int> validateCage(Cage3& cage, const std::string& source,
                              std::vector<std::string>& warnings);

/// Checks a 2D cage: finite coordinates, indices in range, no zero-length edge, every vertex with
/// exactly one incoming and one outgoing edge (simple closed loops). Loops in the wrong direction
/// (outer loops must be counter-clockwise, holes clockwise, decided by nesting) are reversed with a
/// warning; edge k keeps its number, only its direction changes. Returns the flipped edges.
std::vector<int> validateCage(Cage2& cage, const std::string& source,
                              std::vector<std::string>& warnings);

/// Builds a 2D cage from loops of vertex indices (edge k of a loop joins its vertex k to k+1).
Cage2 cageFromLoops(const std::vector<glm::dvec2>& vertices,
                    const std::vector<std::vector<int>>& loops);

/// Reverses the listed faces (the same fix validateCage applied to the rest cage).
template <int D>
void flipFaces(Cage<D>& cage, const std::vector<int>& faces);

/// Checks that `deformed` has the same vertex count and the same faces as `rest` and finite
/// coordinates; throws InvalidInput naming `deformedSource` otherwise.
template <int D>
void checkDeformedCage(const Cage<D>& rest, const Cage<D>& deformed,
                       const std::string& deformedSource);

}  // namespace gc
