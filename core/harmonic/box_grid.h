// A uniform grid of buckets over axis-aligned boxes (mesh cells, cage faces): the candidates
// whose box may hold a point, without a scan over every box.
#pragma once

#include <glm/glm.hpp>
#include <utility>
#include <vector>

namespace gc {

/// Buckets of box indices over the boxes' bounding box; about cellsPerItem * #boxes buckets,
/// cubical in shape. A box is listed in every bucket it overlaps, so a point inside box i finds
/// i among candidates(point).
template <int D>
class BoxGrid {
 public:
  using Vec = glm::vec<D, double, glm::defaultp>;

  BoxGrid() = default;
  BoxGrid(const std::vector<Vec>& lo, const std::vector<Vec>& hi, double cellsPerItem = 1.0);

  /// The boxes listed in p's bucket, as [first, last); empty when p is outside the grid.
  std::pair<const int*, const int*> candidates(const Vec& p) const;

  std::size_t bytes() const { return (start_.size() + items_.size()) * sizeof(int); }

 private:
  long bucket(const Vec& p) const;
  Vec lo_{0.0}, hi_{0.0}, cell_{1.0};
  glm::vec<D, int, glm::defaultp> count_{1};
  std::vector<int> start_, items_;  ///< CSR: bucket b holds items_[start_[b]..start_[b + 1])
};

}  // namespace gc
