// A box cage generated around a model: the points' bounding box grown by a margin and subdivided.
#pragma once

#include <array>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// A box cage around `points`: their axis-aligned bounding box grown on every side by `margin`
/// times the box diagonal (margin in (0, 1]; a flat or one-point set is padded so no side is
/// thinner than 1e-3 of the diagonal, or 1e-3 when the diagonal is 0; every side also grows by at
/// least 1e-9 of the largest coordinate magnitude on its axis, so that the growth survives
/// rounding far from the origin), split into n[k] cells along axis k (1..64), as makeBoxCage
/// builds it: (n0+1)(n1+1)(n2+1) - (n0-1)(n1-1)(n2-1) vertices, 4 (n0 n1 + n1 n2 + n2 n0) faces.
/// Closed, outward, passes validateCage. Throws InvalidInput for no points, non-finite points,
/// points so large that the box overflows, margin outside (0, 1], or subdivisions outside 1..64.
/// Every point is strictly inside.
Cage3 makeBoxCageAround(const std::vector<glm::dvec3>& points, const std::array<int, 3>& n,
                        double margin);

}  // namespace gc
