// Euclidean distance from a point to one cage face (segment in 2D, triangle in 3D).
#pragma once

#include <cstddef>

#include "core/geometry/cage.h"

namespace gc {

/// Distance from p to the closed segment a-b.
double pointSegmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b);
/// Distance from p to the closed triangle a-b-c.
double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);

/// Distance from p to face j of the cage.
double pointFaceDistance(const Cage2& cage, std::size_t j, const glm::dvec2& p);
double pointFaceDistance(const Cage3& cage, std::size_t j, const glm::dvec3& p);

}  // namespace gc
