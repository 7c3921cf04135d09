// What the kernels' AVX-512 batches of 8 points share: the CPU check, the points' lanes, and
// where a batch puts its coefficients and gradients.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/coordinates/coordinate_matrix.h"
#include "core/geometry/cage.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GC_AVX512_BATCHES 1
#include <immintrin.h>
/// For the helpers below, called from the kernels' code compiled for AVX-512F.
#define GC_AVX512_TARGET __attribute__((target("avx512f")))
#endif

namespace gc {

#if GC_AVX512_BATCHES

/// Whether this CPU runs AVX-512F (asked once).
inline bool hasAvx512() {
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
}

/// The lanes of v as coefficient c of the rows first..first + lanes - 1 of row-major coeffs (nc
/// values per row).
GC_AVX512_TARGET inline void storeCoefficientLanes(double* coeffs, std::size_t nc, int first, int lanes,
                                                   std::size_t c, __m512d v) {
  alignas(64) double lane[8];
  _mm512_store_pd(lane, v);
  for (int l = 0; l < lanes; ++l) coeffs[std::size_t(first + l) * nc + c] = lane[l];
}

/// The 2D points first..first + 7 of etas (past the call's lanes the last one again) as lanes x,
/// y. Lanes beyond `limit` in a coordinate, farther than sqrt(far2) from centre or not finite
/// are set to centre (to keep the batch finite) and returned as the mask of lanes to redo.
GC_AVX512_TARGET inline unsigned loadPointLanes(const glm::dvec2* etas, int first, int lanes, glm::dvec2 centre,
                                                double limit, double far2, __m512d& x, __m512d& y) {
  alignas(64) double ex[8], ey[8];
  unsigned redo = 0;
  for (int l = 0; l < 8; ++l) {
    const glm::dvec2& p = etas[first + std::min(l, lanes - 1)];
    const glm::dvec2 off = p - centre;
    const bool inRange = std::fabs(p.x) < limit && std::fabs(p.y) < limit && glm::dot(off, off) <= far2;
    ex[l] = inRange ? p.x : centre.x;
    ey[l] = inRange ? p.y : centre.y;
    redo |= inRange ? 0u : 1u << l;
  }
  x = _mm512_load_pd(ex);
  y = _mm512_load_pd(ey);
  return redo;
}

/// Where a call's batches of 8 points put their gradients: columns of `count` doubles
/// (CoordinateKernel::evaluateMany's layout: coefficient c along axis k at columns[(c D + k)
/// count + point]), or, when tiles is given, rounded to float into rows firstRow.. of *tiles, each
/// batch into its half of a 16-point tile (firstRow a multiple of 8).
template <int D>
class BatchGradients {
 public:
  BatchGradients(double* columns, std::size_t count, std::array<GradientMatrix<float>, D>* tiles,
                 std::size_t firstRow)
      : columns_(columns), count_(count), tiles_(tiles), firstRow_(firstRow) {}

  /// One batch's destination.
  struct Batch {
    double* columns;  // the batch's first point in column 0 (null: tiles)
    std::size_t count;
    float* tile[D];   // the batch's first point in column 0 of each axis' tile
    std::size_t stride;
    __mmask8 mask;

    /// Coefficient c's gradient of the batch's points, one vector per axis.
    GC_AVX512_TARGET void store(std::size_t c, __m512d x, __m512d y) const {
      static_assert(D == 2);
      axis(c, 0, x);
      axis(c, 1, y);
    }
    GC_AVX512_TARGET void store(std::size_t c, __m512d x, __m512d y, __m512d z) const {
      static_assert(D == 3);
      axis(c, 0, x);
      axis(c, 1, y);
      axis(c, 2, z);
    }
    /// Coefficient c's derivative along axis k.
    GC_AVX512_TARGET void axis(std::size_t c, std::size_t k, __m512d v) const {
      if (columns)
        _mm512_mask_storeu_pd(columns + (D * c + k) * count, mask, v);
      else
        _mm512_mask_storeu_ps(tile[k] + c * stride, mask, _mm512_castps256_ps512(_mm512_maskz_cvtpd_ps(0xFF, v)));
    }
  };

  /// The batch of points first.. (lanes of them, at most 8). With prefetchColumns, when the batch
  /// starts its tile, that many columns of the tile's lines are fetched for writing while the
  /// batch computes (its stores, half a line each, would otherwise wait for them). (Here, not in
  /// a function of its own: GCC takes a function that only prefetches for one without effects
  /// and drops its calls.)
  Batch batch(int first, int lanes, std::size_t prefetchColumns = 0) const {
    Batch b{};
    b.count = count_;
    b.mask = __mmask8((1u << lanes) - 1u);
    if (!tiles_) {
      b.columns = columns_ ? columns_ + first : nullptr;  // (null: a batch without gradients)
      return b;
    }
    const std::size_t row = firstRow_ + std::size_t(first), tile = row / 16;
    b.stride = (*tiles_)[0].tileRows(tile);
    for (std::size_t k = 0; k < D; ++k) b.tile[k] = (*tiles_)[k].tileColumn(tile, 0) + row % 16;
    if (row % 16 == 0)
      for (std::size_t c = 0; c < prefetchColumns; ++c)
        for (std::size_t k = 0; k < D; ++k)
          _mm_prefetch(reinterpret_cast<const char*>(b.tile[k] + c * b.stride), _MM_HINT_ET0);
    return b;
  }
  /// The gradients of the call's point p from a row of evaluate() (D per coefficient, nc of them).
  void storeRow(int p, const double* row, std::size_t nc) const {
    for (std::size_t j = 0; j < D * nc; ++j)
      if (tiles_)
        (*tiles_)[j % D].set(firstRow_ + std::size_t(p), j / D, row[j]);
      else
        columns_[j * count_ + std::size_t(p)] = row[j];
  }

 private:
  double* columns_;
  std::size_t count_;
  std::array<GradientMatrix<float>, D>* tiles_;
  std::size_t firstRow_;
};

#endif

}  // namespace gc
