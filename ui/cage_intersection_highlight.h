// The faces of the drawn cage that intersect another, kept up to date for the view's highlight
// while vertices are dragged: found again only when the cage changed, and then only for the faces
// at the vertices that moved. No GL.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

class CageIntersectionHighlight {
 public:
  /// How the last update found its pairs.
  enum class Update { Unchanged, Moved, Full };

  /// The faces (3D triangles, 2D edges) of `cage` that cross or touch another face anywhere but
  /// in the vertices and edge they share (findSelfIntersections), sorted. Compared with the cage of
  /// the last call: the same cage gives the last result; the same faces with some vertices moved
  /// (a drag) find again only the pairs of the faces at those vertices (findSelfIntersectionsOf);
  /// anything else (another cage, other faces, most vertices moved) finds every pair. A cage that
  /// cannot be checked (an index out of range, a non-finite vertex) has none.
  const std::vector<int>& update(const Cage2& cage);
  const std::vector<int>& update(const Cage3& cage);

  const std::vector<int>& faces() const { return faces_; }
  /// The intersecting pairs of the last cage (a < b, sorted).
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  Update lastUpdate() const { return last_; }

 private:
  template <int D>
  const std::vector<int>& updateCage(const Cage<D>& cage, Cage<D>& previous);
  void setPairs(std::vector<std::pair<int, int>> pairs);

  int dim_ = 0;  ///< of the cage last checked (0: none, or it could not be checked)
  Cage2 previous2_;
  Cage3 previous3_;
  std::vector<std::vector<int>> vertexFaces_;  ///< the faces at each vertex of the last cage
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> faces_;
  Update last_ = Update::Full;
};

}  // namespace gc
