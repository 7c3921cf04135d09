// Tile-wise, vectorisable accumulation of weights times cage coefficients.
#include "core/coordinates/linear_combination.h"

#include <algorithm>
#include <type_traits>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include <glm/glm.hpp>

#include "core/util/parallel_for.h"

namespace gc {
namespace {

constexpr std::size_t kT = CoordinateMatrix<float>::kTile;
constexpr std::size_t kTilesPerChunk = 16;

template <typename Real, int D>
void accumulateTile(const CoordinateMatrix<Real>& W, std::size_t t, const std::size_t* columns,
                    std::size_t numColumns, const glm::vec<D, double>* coeffs, double (*acc)[kT]) {
  const std::size_t n = W.tileRows(t);  // kT except in a partial last tile
  for (std::size_t k = 0; k < numColumns; ++k) {
    const Real* w = W.tileColumn(t, columns ? columns[k] : k);
    const glm::vec<D, double> c = coeffs[k];
    for (int d = 0; d < D; ++d) {
      const double cd = c[d];
      double* a = acc[d];
      if (n == kT) {
#if !defined(__clang__)  // clang has no ivdep; it checks the aliasing at run time instead
#pragma GCC ivdep
#endif
        for (std::size_t l = 0; l < kT; ++l) a[l] += static_cast<double>(w[l]) * cd;
      } else {
        for (std::size_t l = 0; l < n; ++l) a[l] += static_cast<double>(w[l]) * cd;
      }
    }
  }
}

template <typename Real, int D>
void combine(const CoordinateMatrix<Real>& W, const std::size_t* columns, std::size_t numColumns,
             const glm::vec<D, double>* coeffs, glm::vec<D, double>* out, bool add, int threads) {
  const std::size_t rows = W.rows();
  parallelFor(W.numTiles(), kTilesPerChunk, threads, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      alignas(64) double acc[D][kT] = {};
      accumulateTile<Real, D>(W, t, columns, numColumns, coeffs, acc);
      const std::size_t p0 = t * kT, n = std::min(kT, rows - p0);
      for (std::size_t l = 0; l < n; ++l)
        for (int d = 0; d < D; ++d) out[p0 + l][d] = (add ? out[p0 + l][d] : 0.0) + acc[d][l];
    }
  });
}

}  // namespace

#if defined(__AVX512F__)
/// out[k][d][l] = sum_c g_k[c][l] * C[c][d] for one 16-point tile of float gradients, with the nine
/// 16-lane accumulators held in registers.
void jacobianTile16(const float* g0, const float* g1, const float* g2, std::size_t cols,
                    const glm::dvec3* C, double (*out)[3][16]) {
  __m512d acc[3][3][2];
  for (auto& k : acc)
    for (auto& d : k) d[0] = d[1] = _mm512_setzero_pd();
  const float* g[3] = {g0, g1, g2};
  for (std::size_t c = 0; c < cols; ++c) {
    const __m512d cd[3] = {_mm512_set1_pd(C[c].x), _mm512_set1_pd(C[c].y), _mm512_set1_pd(C[c].z)};
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      const __m512d lo = _mm512_maskz_cvtps_pd(0xFF, _mm256_loadu_ps(g[k] + c * 16));
      const __m512d hi = _mm512_maskz_cvtps_pd(0xFF, _mm256_loadu_ps(g[k] + c * 16 + 8));
#pragma GCC unroll 3
      for (int d = 0; d < 3; ++d) {
        acc[k][d][0] = _mm512_fmadd_pd(lo, cd[d], acc[k][d][0]);
        acc[k][d][1] = _mm512_fmadd_pd(hi, cd[d], acc[k][d][1]);
      }
    }
  }
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) {
      _mm512_storeu_pd(out[k][d], acc[k][d][0]);
      _mm512_storeu_pd(out[k][d] + 8, acc[k][d][1]);
    }
}
#endif

/// acc[k][d][l] += sum_c G_k(l, c) C[c][d] over the tileRows(t) points of gradient tile t.
template <typename Real, typename Vec, std::size_t D>
void accumulateJacobianTile(const std::array<GradientMatrix<Real>, D>& G, const std::vector<Vec>& C,
                            std::size_t t, double (*acc)[D][GradientMatrix<Real>::kTile]) {
  const std::size_t n = G[0].tileRows(t);
  for (std::size_t c = 0; c < G[0].cols(); ++c) {
    const Vec cc = C[c];
    for (std::size_t k = 0; k < D; ++k) {
      const Real* w = G[k].tileColumn(t, c);
      for (std::size_t d = 0; d < D; ++d)
        for (std::size_t l = 0; l < n; ++l) acc[k][d][l] += static_cast<double>(w[l]) * cc[d];
    }
  }
}

template <typename Real, typename Vec, typename Mat, std::size_t D>
void combineJacobians(const std::array<GradientMatrix<Real>, D>& G, const std::vector<Vec>& C,
                      Mat* out, int threads) {
  constexpr std::size_t kG = GradientMatrix<Real>::kTile;
  const std::size_t rows = G[0].rows();
  [[maybe_unused]] const std::size_t cols = G[0].cols();
  parallelFor(G[0].numTiles(), 256, threads, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t) {
      alignas(64) double acc[D][D][kG] = {};
#if defined(__AVX512F__)
      if constexpr (std::is_same_v<Real, float> && D == 3) {
        if (G[0].tileRows(t) == kG)
          jacobianTile16(G[0].tileColumn(t, 0), G[1].tileColumn(t, 0), G[2].tileColumn(t, 0), cols,
                         C.data(), acc);
        else
          accumulateJacobianTile<Real, Vec, D>(G, C, t, acc);
      } else
#endif
      {
        accumulateJacobianTile<Real, Vec, D>(G, C, t, acc);
      }
      const std::size_t p0 = t * kG, n = std::min(kG, rows - p0);
      for (std::size_t l = 0; l < n; ++l)
        for (std::size_t k = 0; k < D; ++k)
          for (std::size_t d = 0; d < D; ++d) out[p0 + l][k][d] = acc[k][d][l];
    }
  });
}

template <typename Real, typename Vec>
void combineAll(const CoordinateMatrix<Real>& W, const std::vector<Vec>& C, Vec* out, int threads) {
  combine<Real, Vec::length()>(W, nullptr, W.cols(), C.data(), out, false, threads);
}

template <typename Real, typename Vec>
void combineColumns(const CoordinateMatrix<Real>& W, const std::vector<std::size_t>& columns,
                    const std::vector<Vec>& deltas, Vec* out, int threads) {
  if (columns.empty()) return;
  combine<Real, Vec::length()>(W, columns.data(), columns.size(), deltas.data(), out, true,
                               threads);
}

#define GC_INSTANTIATE(Real, Vec)                                                             \
  template void combineAll<Real, Vec>(const CoordinateMatrix<Real>&, const std::vector<Vec>&, \
                                      Vec*, int);                                             \
  template void combineColumns<Real, Vec>(const CoordinateMatrix<Real>&,                      \
                                          const std::vector<std::size_t>&,                    \
                                          const std::vector<Vec>&, Vec*, int);
template void combineJacobians<float, glm::dvec2, glm::dmat2, 2>(
    const std::array<GradientMatrix<float>, 2>&, const std::vector<glm::dvec2>&, glm::dmat2*, int);
template void combineJacobians<float, glm::dvec3, glm::dmat3, 3>(
    const std::array<GradientMatrix<float>, 3>&, const std::vector<glm::dvec3>&, glm::dmat3*, int);
template void combineJacobians<double, glm::dvec2, glm::dmat2, 2>(
    const std::array<GradientMatrix<double>, 2>&, const std::vector<glm::dvec2>&, glm::dmat2*, int);
template void combineJacobians<double, glm::dvec3, glm::dmat3, 3>(
    const std::array<GradientMatrix<double>, 3>&, const std::vector<glm::dvec3>&, glm::dmat3*, int);
GC_INSTANTIATE(float, glm::dvec2)
GC_INSTANTIATE(float, glm::dvec3)
GC_INSTANTIATE(double, glm::dvec2)
GC_INSTANTIATE(double, glm::dvec3)
#undef GC_INSTANTIATE

}  // namespace gc
