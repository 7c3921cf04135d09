// Uniform bucket grid over boxes, for point location in 2D and 3D.
#include "core/harmonic/box_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gc {

template <int D>
BoxGrid<D>::BoxGrid(const std::vector<Vec>& lo, const std::vector<Vec>& hi, double cellsPerItem) {
  const std::size_t n = lo.size();
  lo_ = Vec(std::numeric_limits<double>::max());
  hi_ = Vec(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < n; ++i) {
    lo_ = glm::min(lo_, lo[i]);
    hi_ = glm::max(hi_, hi[i]);
  }
  if (n == 0) {
    lo_ = hi_ = Vec(0.0);
    start_.assign(2, 0);
    return;
  }
  const Vec extent = glm::max(hi_ - lo_, Vec(1e-300));
  double volume = 1.0, largest = 0.0;
  for (int k = 0; k < D; ++k) largest = std::max(largest, extent[k]);
  for (int k = 0; k < D; ++k) volume *= std::max(extent[k], largest * 1e-3);
  const double buckets = std::clamp(cellsPerItem * double(n), 1.0, 64.0 * 1024 * 1024);
  const double side = std::pow(volume / buckets, 1.0 / D);
  for (int k = 0; k < D; ++k) {
    count_[k] = std::clamp(int(std::ceil(extent[k] / side)), 1, 4096);
    cell_[k] = extent[k] / count_[k];
  }
  std::size_t total = 1;
  for (int k = 0; k < D; ++k) total *= std::size_t(count_[k]);
  start_.assign(total + 1, 0);
  // Two passes over each box's buckets: count, then fill.
  auto visit = [&](std::size_t i, auto&& f) {
    glm::vec<D, int, glm::defaultp> a, b;
    for (int k = 0; k < D; ++k) {
      a[k] = std::clamp(int(std::floor((lo[i][k] - lo_[k]) / cell_[k])), 0, count_[k] - 1);
      b[k] = std::clamp(int(std::floor((hi[i][k] - lo_[k]) / cell_[k])), 0, count_[k] - 1);
    }
    if constexpr (D == 2) {
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) f(std::size_t(y) * std::size_t(count_.x) + std::size_t(x));
    } else {
      for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
          for (int x = a.x; x <= b.x; ++x)
            f((std::size_t(z) * std::size_t(count_.y) + std::size_t(y)) * std::size_t(count_.x) +
              std::size_t(x));
    }
  };
  for (std::size_t i = 0; i < n; ++i) visit(i, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(std::size_t(start_.back()));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    visit(i, [&](std::size_t c) { items_[std::size_t(fill[c]++)] = int(i); });
}

template <int D>
long BoxGrid<D>::bucket(const Vec& p) const {
  long index = 0;
  for (int k = D - 1; k >= 0; --k) {
    if (!(p[k] >= lo_[k] && p[k] <= hi_[k])) return -1;  // outside, or NaN
    const int i = std::min(int((p[k] - lo_[k]) / cell_[k]), count_[k] - 1);
    index = index * count_[k] + i;
  }
  return index;
}

template <int D>
std::pair<const int*, const int*> BoxGrid<D>::candidates(const Vec& p) const {
  const long b = items_.empty() ? -1 : bucket(p);
  if (b < 0) return {nullptr, nullptr};
  const int* base = items_.data();
  return {base + start_[std::size_t(b)], base + start_[std::size_t(b) + 1]};
}

template class BoxGrid<2>;
template class BoxGrid<3>;

}  // namespace gc
