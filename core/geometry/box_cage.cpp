// The box cage around a model: bounding box, margin, padding of flat sets, subdivision.
#include "core/geometry/box_cage.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"
#include "core/geometry/procedural_shapes.h"

namespace gc {

Cage3 makeBoxCageAround(const std::vector<glm::dvec3>& points, const std::array<int, 3>& n,
                        double margin) {
  if (points.empty()) throw InvalidInput("box cage: there are no model points to put a box around");
  if (!(margin > 0.0 && margin <= 1.0))
    throw InvalidInput("box cage: the margin must be in (0, 1], got " + std::to_string(margin));
  for (int k = 0; k < 3; ++k)
    if (n[k] < 1 || n[k] > 64)
      throw InvalidInput("box cage: subdivisions along axis " + std::to_string(k) +
                         " must be 1..64, got " + std::to_string(n[k]));
  glm::dvec3 lo(0.0), hi(0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InvalidInput("box cage: model point " + std::to_string(i) +
                         " has a non-finite coordinate");
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  const double diagonal = glm::length(hi - lo);
  const double grow = margin * diagonal;
  const double thinnest = 1e-3 * (diagonal > 0.0 ? diagonal : 1.0);
  glm::dvec3 boxLo, boxHi;
  for (int k = 0; k < 3; ++k) {
    const double magnitude = std::max(std::abs(lo[k]), std::abs(hi[k]));
    const double side = std::max({grow, 0.5 * (thinnest - (hi[k] - lo[k])), 1e-9 * magnitude});
    boxLo[k] = lo[k] - side;
    boxHi[k] = hi[k] + side;
    if (!std::isfinite(boxLo[k]) || !std::isfinite(boxHi[k]) || !(boxLo[k] < lo[k]) ||
        !(boxHi[k] > hi[k]) || !std::isfinite(diagonal))
      throw InvalidInput(
          "box cage: the model points are too large or too far apart for a box cage");
  }
  return makeBoxCage(boxLo, boxHi, n);
}

}  // namespace gc
