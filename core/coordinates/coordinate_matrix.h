// Dense point x coefficient matrix stored in tiles of 256 points (column-major inside a tile), so
// that full deformations stream it once and partial updates read contiguous 1-2 KB runs per column.
#pragma once

#include <algorithm>
#include <cstddef>

#include "core/util/page_buffer.h"

namespace gc {

/// rows = points, cols = coefficients. Full tiles hold kTile points: element (p, c) lives at
/// data[((p / kTile) * cols + c) * kTile + p % kTile]. The last tile, when partial, holds only its
/// r = rows % kTile points (column stride r), so storage is exactly rows x cols values whatever
/// the point count (one point in a million-face cage takes a million values, not 256 times that).
/// Weights use 256-point tiles (partial updates read 1 KB runs per column); gradients, which are
/// only ever combined in full, use 16-point tiles so the Jacobian accumulators stay in registers.
/// Values are unspecified until set (a bind sets every one); large storage reuses the pages of
/// matrices released before (PageBuffer).
template <typename Real, std::size_t Tile = 256>
class CoordinateMatrix {
 public:
  static constexpr std::size_t kTile = Tile;

  CoordinateMatrix() = default;
  CoordinateMatrix(std::size_t rows, std::size_t cols)
      : rows_(rows), cols_(cols), data_(rows * cols) {}

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  std::size_t numTiles() const { return (rows_ + kTile - 1) / kTile; }
  /// Points held by tile t: kTile, or fewer in the last tile.
  std::size_t tileRows(std::size_t t) const { return std::min(kTile, rows_ - t * kTile); }
  /// Bytes held by the coefficients.
  std::size_t bytes() const { return data_.size() * sizeof(Real); }
  bool empty() const { return rows_ == 0; }

  Real get(std::size_t p, std::size_t c) const { return data_[index(p, c)]; }
  void set(std::size_t p, std::size_t c, double value) { data_[index(p, c)] = Real(value); }
  /// Stores rows [first, first + count) from rows of values: row i at rows[i * rowStride], its
  /// cols() values consecutive. Written column by column in runs (a row at a time would store
  /// every value to a line of its own, cols() lines at a kTile stride that share few cache sets).
  void setRows(std::size_t first, std::size_t count, const double* rows, std::size_t rowStride) {
    for (std::size_t p = first, end = first + count; p < end;) {
      const std::size_t t = p / kTile, n = tileRows(t), offset = p % kTile;
      const std::size_t run = std::min(end, t * kTile + n) - p;
      Real* base = &data_[t * cols_ * kTile + offset];
      const double* from = rows + (p - first) * rowStride;
      for (std::size_t c = 0; c < cols_; ++c)
        for (std::size_t i = 0; i < run; ++i) base[c * n + i] = Real(from[i * rowStride + c]);
      p += run;
    }
  }
  /// Stores rows [first, first + count) from columns of values: column c at columns[c * stride],
  /// one value per row.
  void setColumns(std::size_t first, std::size_t count, const double* columns, std::size_t stride) {
    for (std::size_t p = first, end = first + count; p < end;) {
      const std::size_t t = p / kTile, n = tileRows(t), offset = p % kTile;
      const std::size_t run = std::min(end, t * kTile + n) - p;
      Real* base = &data_[t * cols_ * kTile + offset];
      const double* from = columns + (p - first);
      for (std::size_t c = 0; c < cols_; ++c)
        for (std::size_t i = 0; i < run; ++i) base[c * n + i] = Real(from[c * stride + i]);
      p += run;
    }
  }
  /// The tileRows(t) values of column c in tile t.
  const Real* tileColumn(std::size_t t, std::size_t c) const {
    return &data_[t * cols_ * kTile + c * tileRows(t)];
  }
  Real* tileColumn(std::size_t t, std::size_t c) { return &data_[t * cols_ * kTile + c * tileRows(t)]; }

 private:
  std::size_t index(std::size_t p, std::size_t c) const {
    const std::size_t t = p / kTile;
    return t * cols_ * kTile + c * tileRows(t) + p % kTile;
  }
  std::size_t rows_ = 0, cols_ = 0;
  PageBuffer<Real> data_;  // unspecified until written (a bind writes every value)
};

/// Gradient storage: 16-point tiles.
template <typename Real>
using GradientMatrix = CoordinateMatrix<Real, 16>;

}  // namespace gc
