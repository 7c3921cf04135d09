// Checks of a 2D kernel's batched evaluation (evaluateMany, evaluateManyFloatGradients) against
// its point-by-point evaluate().
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/coordinates/coordinate_kernel.h"
#include "support/cage_family.h"

namespace gc::test {

/// Random points around cage, with points on a vertex, on and near an edge, far away and beyond
/// the double range among them: evaluateMany() with and without gradients (the same
/// coefficients to the bit) against evaluate() (1e-13, gradients 1e-12 of the row's largest),
/// then the float gradients into tiles, aligned and not (float rounding only).
inline void checkBatchesMatchEvaluate(const CoordinateKernel<2>& g, const Cage2& cage) {
  const std::size_t nc = std::size_t(g.numCoefficients());
  glm::dvec2 lo = cage.vertices[0], hi = lo;
  for (const auto& v : cage.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
  std::vector<glm::dvec2> pts = randomPointsInBox<2>(7, 45, lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo));
  pts[2] = cage.vertices[1];                                                            // on a vertex
  pts[5] = 0.5 * (cage.vertices[cage.faces[0][0]] + cage.vertices[cage.faces[0][1]]);  // on an edge
  pts[6] = pts[5] + glm::dvec2(1e-9, -2e-9) * glm::length(hi - lo);                    // near it
  pts[11] = glm::dvec2(1e7, -3e6) * glm::length(hi - lo);                               // far away
  pts[12] = glm::dvec2(1e200, 0.0);                                                     // beyond the range
  for (int count : {1, 8, 13, 45}) {
    INFO(count << " points");
    const std::size_t m = std::size_t(count);
    std::vector<double> plain(m * nc), withGrads(plain.size()), grads(plain.size() * 2);
    std::unique_ptr<bool[]> on(new bool[m]), onGrads(new bool[m]);
    g.evaluateMany(pts.data(), count, plain.data(), nullptr, on.get());
    g.evaluateMany(pts.data(), count, withGrads.data(), grads.data(), onGrads.get());
    double worst = 0, worstGrad = 0;
    for (std::size_t i = 0; i < m; ++i) {
      std::vector<double> one(nc), oneGrads(2 * nc);
      const bool onCage = g.evaluate(pts[i], one.data(), oneGrads.data());
      CHECK(onCage == on[i]);
      CHECK(onCage == onGrads[i]);
      double scale = 1;
      for (double v : oneGrads) scale = std::max(scale, std::abs(v));
      for (std::size_t c = 0; c < nc; ++c) {
        const double a = plain[i * nc + c], b = withGrads[i * nc + c];
        CHECK(a == b);  // the same coefficients with or without gradients
        REQUIRE(std::isfinite(a));
        worst = std::max(worst, std::abs(a - one[c]) / (1 + std::abs(one[c])));
        for (std::size_t k = 0; k < 2; ++k)
          worstGrad = std::max(worstGrad, std::abs(grads[(2 * c + k) * m + i] - oneGrads[2 * c + k]) / scale);
      }
    }
    CHECK(worst <= 1e-13);
    CHECK(worstGrad <= 1e-12);
    for (const std::size_t firstRow : {std::size_t(0), std::size_t(8), std::size_t(5)}) {
      INFO("first row " << firstRow);
      std::array<GradientMatrix<float>, 2> tiles;
      for (auto& t : tiles) t = GradientMatrix<float>(firstRow + m + 3, nc);
      std::vector<double> coeffs(m * nc);
      g.evaluateManyFloatGradients(pts.data(), count, coeffs.data(), tiles, firstRow, on.get());
      // (A first row inside a tile takes the default path, point by point through evaluate().)
      double worstFloat = 0, worstCoeff = 0;
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t c = 0; c < nc; ++c) {
          const double a = coeffs[i * nc + c], b = plain[i * nc + c];
          if (firstRow % 8 == 0) CHECK(a == b);
          worstCoeff = std::max(worstCoeff, std::abs(a - b) / (1 + std::abs(b)));
          for (std::size_t k = 0; k < 2; ++k) {
            const double want = grads[(2 * c + k) * m + i];
            if (!(std::abs(want) <= std::numeric_limits<float>::max())) continue;  // beyond float's range
            worstFloat = std::max(worstFloat, std::abs(double(tiles[k].get(firstRow + i, c)) - want) /
                                                  std::max(1.0, std::abs(want)));
          }
        }
      CHECK(worstCoeff <= 1e-13);
      CHECK(worstFloat <= 1e-7);  // float rounding only (6e-8)
    }
  }
}

}  // namespace gc::test
