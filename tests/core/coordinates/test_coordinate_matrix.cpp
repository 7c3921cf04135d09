// The tiled coefficient storage: sized by the real point count (no padding of the last tile), and
// the tile-wise combinations equal to a plain row-by-row sum for every tile shape.
#include <catch2/catch.hpp>
#include <glm/glm.hpp>
#include <algorithm>
#include <random>
#include <vector>

#include "core/coordinates/coordinate_matrix.h"
#include "core/coordinates/linear_combination.h"

using namespace gc;

TEST_CASE("coordinate storage holds exactly rows x columns values", "[matrix]") {
  // One point in a cage with a million coefficients: 8 MB, not 256 tiles' worth (2 GB).
  const CoordinateMatrix<double> one(1, 1000000);
  CHECK(one.bytes() == 1000000 * sizeof(double));
  for (std::size_t rows : {1u, 15u, 16u, 17u, 255u, 256u, 257u, 1000u}) {
    const CoordinateMatrix<float> w(rows, 7);
    CHECK(w.bytes() == rows * 7 * sizeof(float));
    const GradientMatrix<float> g(rows, 7);
    CHECK(g.bytes() == rows * 7 * sizeof(float));
  }
}

TEST_CASE("tile-wise combinations equal the plain sums with partial last tiles", "[matrix]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t rows : {1u, 5u, 16u, 31u, 256u, 300u, 513u}) {
    INFO("rows " << rows);
    const std::size_t cols = 11;
    CoordinateMatrix<double> W(rows, cols);
    std::array<GradientMatrix<double>, 3> G{GradientMatrix<double>(rows, cols),
                                            GradientMatrix<double>(rows, cols),
                                            GradientMatrix<double>(rows, cols)};
    std::vector<double> plain(rows * cols), plainG(rows * cols * 3);
    for (std::size_t p = 0; p < rows; ++p)
      for (std::size_t c = 0; c < cols; ++c) {
        plain[p * cols + c] = u(rng);
        W.set(p, c, plain[p * cols + c]);
        for (int k = 0; k < 3; ++k) {
          plainG[(p * cols + c) * 3 + k] = u(rng);
          G[k].set(p, c, plainG[(p * cols + c) * 3 + k]);
        }
      }
    for (std::size_t p = 0; p < rows; ++p)
      for (std::size_t c = 0; c < cols; ++c) REQUIRE(W.get(p, c) == plain[p * cols + c]);
    std::vector<glm::dvec3> C(cols);
    for (auto& c : C) c = {u(rng), u(rng), u(rng)};
    std::vector<glm::dvec3> out(rows);
    combineAll(W, C, out.data(), 2);
    std::vector<glm::dmat3> J(rows);
    combineJacobians<double, glm::dvec3, glm::dmat3, 3>(G, C, J.data(), 2);
    const std::vector<std::size_t> columns = {2, 9};
    const std::vector<glm::dvec3> deltas = {C[2], -C[9]};
    std::vector<glm::dvec3> partial = out;
    combineColumns(W, columns, deltas, partial.data(), 2);
    for (std::size_t p = 0; p < rows; ++p) {
      glm::dvec3 expected(0.0);
      glm::dmat3 expectedJ(0.0);
      for (std::size_t c = 0; c < cols; ++c) {
        expected += plain[p * cols + c] * C[c];
        for (int k = 0; k < 3; ++k) expectedJ[k] += plainG[(p * cols + c) * 3 + k] * C[c];
      }
      CHECK(glm::length(out[p] - expected) <= 1e-13);
      for (int k = 0; k < 3; ++k) CHECK(glm::length(J[p][k] - expectedJ[k]) <= 1e-13);
      const glm::dvec3 expectedPartial =
          expected + plain[p * cols + 2] * C[2] - plain[p * cols + 9] * C[9];
      CHECK(glm::length(partial[p] - expectedPartial) <= 1e-13);
    }
  }
}

TEST_CASE("setColumns stores the same values as set, across tiles and a partial last tile", "[matrix]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t rows : {7u, 16u, 40u, 300u}) {
    INFO("rows " << rows);
    const std::size_t cols = 5;
    GradientMatrix<float> byColumns(rows, cols), bySet(rows, cols);
    // Chunks of 24 points (not tile-aligned): columns of `count` values each.
    for (std::size_t first = 0; first < rows; first += 24) {
      const std::size_t count = std::min<std::size_t>(24, rows - first);
      std::vector<double> columns(cols * count);
      for (std::size_t c = 0; c < cols; ++c)
        for (std::size_t i = 0; i < count; ++i) {
          columns[c * count + i] = u(rng);
          bySet.set(first + i, c, columns[c * count + i]);
        }
      byColumns.setColumns(first, count, columns.data(), count);
    }
    for (std::size_t p = 0; p < rows; ++p)
      for (std::size_t c = 0; c < cols; ++c) REQUIRE(byColumns.get(p, c) == bySet.get(p, c));
  }
}

TEST_CASE("setRows stores the same values as set, across tiles and a partial last tile", "[matrix]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t rows : {7u, 256u, 300u, 600u}) {
    INFO("rows " << rows);
    const std::size_t cols = 5, stride = 6;  // a row's values, then one value not stored
    CoordinateMatrix<float> byRows(rows, cols), bySet(rows, cols);
    // Chunks of 96 points (not tile-aligned): rows of `stride` values each.
    for (std::size_t first = 0; first < rows; first += 96) {
      const std::size_t count = std::min<std::size_t>(96, rows - first);
      std::vector<double> values(count * stride);
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t c = 0; c < stride; ++c) {
          values[i * stride + c] = u(rng);
          if (c < cols) bySet.set(first + i, c, values[i * stride + c]);
        }
      byRows.setRows(first, count, values.data(), stride);
    }
    for (std::size_t p = 0; p < rows; ++p)
      for (std::size_t c = 0; c < cols; ++c) REQUIRE(byRows.get(p, c) == bySet.get(p, c));
  }
}
