// Scaffolding shared by the tests of the 2D coordinate kernels: the polygon cages, evaluation, points.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry/cage.h"
#include "support/cage_family.h"

namespace gc::test {

/// A test cage with the name its test messages show.
struct NamedCage {
  std::string name;
  Cage2 cage;
};

/// The 2D cages every 2D kernel property is checked on: random star polygons (5 to 40 vertices),
/// the concave L and a square with a hole.
inline std::vector<NamedCage> polygonCageFamily() {
  std::vector<NamedCage> out;
  for (unsigned seed : {1u, 2u, 3u, 17u, 99u}) {
    const int n = seed == 17u ? 40 : seed == 99u ? 5 : 12;
    out.push_back({"star " + std::to_string(seed), starPolygonCage(seed, n)});
  }
  out.push_back({"L", lPolygonCage()});
  out.push_back({"square with hole", squareWithHoleCage()});
  return out;
}

/// One evaluation of a kernel: coefficients c, gradients g (empty unless asked for), on-cage flag.
struct Eval {
  std::vector<double> c, g;
  bool onCage = false;
};

/// Evaluates kernel k at p; the outputs are pre-filled with -12345 so that unwritten entries show.
template <class Kernel>
Eval evalKernel(const Kernel& k, const glm::dvec2& p, bool withGrads = false) {
  Eval e;
  e.c.assign(k.numCoefficients(), -12345.0);
  if (withGrads) e.g.assign(2 * k.numCoefficients(), -12345.0);
  e.onCage = k.evaluate(p, e.c.data(), withGrads ? e.g.data() : nullptr);
  return e;
}

/// Whether every value is finite.
inline bool allFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Distance from p to the nearest edge of the cage.
inline double distanceToCage(const Cage2& c, const glm::dvec2& p) {
  double best = 1e300;
  for (const auto& f : c.faces) {
    const glm::dvec2 a = c.vertices[f[0]], ab = c.vertices[f[1]] - a;
    const double s = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    best = std::min(best, glm::length(a + s * ab - p));
  }
  return best;
}

/// Random points in the cage's bounding box grown by `grow` of its size on every side.
inline std::vector<glm::dvec2> randomPoints(const Cage2& c, unsigned seed, int count,
                                            double grow = 0.5) {
  glm::dvec2 lo = c.vertices[0], hi = lo;
  for (const auto& v : c.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const glm::dvec2 pad = grow * (hi - lo);
  return randomPointsInBox<2>(seed, count, lo - pad, hi + pad);
}

}  // namespace gc::test
