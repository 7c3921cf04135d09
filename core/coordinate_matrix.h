// Dense point x coefficient matrix stored in tiles of 256 points (column-major inside a tile), so
// that full deformations stream it once and partial updates read contiguous 1-2 KB runs per column.
#pragma once

#include <cstddef>
#include <vector>

namespace gc {

/// rows = points, cols = coefficients. Element (p, c) lives at
/// data[((p / kTile) * cols + c) * kTile + p % kTile]; the last tile is zero-padded. Weights use
/// 256-point tiles (partial updates read 1 KB runs per column); gradients, which are only ever
/// combined in full, use 16-point tiles so the Jacobian accumulators stay in registers.
template <typename Real, std::size_t Tile = 256>
class CoordinateMatrix {
 public:
  static constexpr std::size_t kTile = Tile;

  CoordinateMatrix() = default;
  CoordinateMatrix(std::size_t rows, std::size_t cols)
      : rows_(rows), cols_(cols), data_(numTilesFor(rows) * cols * kTile, Real(0)) {}

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  std::size_t numTiles() const { return numTilesFor(rows_); }
  /// Bytes held by the coefficients (padding included).
  std::size_t bytes() const { return data_.size() * sizeof(Real); }
  bool empty() const { return rows_ == 0; }

  Real get(std::size_t p, std::size_t c) const { return data_[index(p, c)]; }
  void set(std::size_t p, std::size_t c, double value) { data_[index(p, c)] = Real(value); }
  /// Stores row p from cols() doubles.
  void setRow(std::size_t p, const double* values) {
    Real* base = &data_[(p / kTile) * cols_ * kTile + p % kTile];
    for (std::size_t c = 0; c < cols_; ++c) base[c * kTile] = Real(values[c]);
  }
  /// Stores row p from values with the given stride between consecutive coefficients.
  void setRowStrided(std::size_t p, const double* values, std::size_t stride) {
    Real* base = &data_[(p / kTile) * cols_ * kTile + p % kTile];
    for (std::size_t c = 0; c < cols_; ++c) base[c * kTile] = Real(values[c * stride]);
  }
  /// The kTile values of column c in tile t.
  const Real* tileColumn(std::size_t t, std::size_t c) const {
    return &data_[(t * cols_ + c) * kTile];
  }

 private:
  static std::size_t numTilesFor(std::size_t rows) { return (rows + kTile - 1) / kTile; }
  std::size_t index(std::size_t p, std::size_t c) const {
    return ((p / kTile) * cols_ + c) * kTile + p % kTile;
  }
  std::size_t rows_ = 0, cols_ = 0;
  std::vector<Real> data_;
};

}  // namespace gc
