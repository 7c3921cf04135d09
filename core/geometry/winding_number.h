// Generalised winding numbers of a point with respect to a cage (orientation and nesting tests).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// Winding number of p with respect to the faces listed in `faces` (indices into cage.faces; all
/// faces when empty): sum of signed solid angles / 4 pi in 3D, of signed angles / 2 pi in 2D.
/// 1 inside a closed outward-oriented cage, 0 outside.
double windingNumber(const Cage3& cage, const glm::dvec3& p, const std::vector<int>& faces = {});
double windingNumber(const Cage2& cage, const glm::dvec2& p, const std::vector<int>& faces = {});

/// How many of the `count` points lie outside the closed cage (winding number below 1/2 and not on
/// the cage, i.e. farther than kOnCageRelativeTolerance of its diameter from every face), the test
/// every layer uses for "points outside the cage".
/// `threads` as in parallelFor (0: all).
std::size_t countPointsOutside(const Cage3& cage, const glm::dvec3* points, std::size_t count,
                               int threads = 1);
std::size_t countPointsOutside(const Cage2& cage, const glm::dvec2* points, std::size_t count,
                               int threads = 1);

/// Signed volume (3D) or signed area (2D) enclosed by the listed faces (all when empty); positive
/// for outward (counter-clockwise) orientation.
double signedMeasure(const Cage3& cage, const std::vector<int>& faces = {});
double signedMeasure(const Cage2& cage, const std::vector<int>& faces = {});

}  // namespace gc
