// Self-intersections of a cage: pairs of faces (3D triangles, 2D edges) that cross or touch
// anywhere other than in the vertices and edge they share by index.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// Pairs of faces (3D: triangles; 2D: edges) that intersect or touch anywhere other than in the
/// vertices and edge they share by index; each pair (a, b) with a < b, sorted.
struct SelfIntersections {
  std::size_t count = 0;                   ///< all intersecting pairs
  std::vector<std::pair<int, int>> pairs;  ///< the first min(count, maxPairs), sorted
  bool any() const { return count > 0; }
};

/// The intersecting pairs of faces of a 3D cage. Candidates come from the faces' bounding boxes
/// (CGAL's box_intersection_d), every candidate is decided with exact predicates: faces with no
/// common vertex intersect when their triangles do; faces sharing one vertex when the edge
/// opposite it in one meets the other (which covers coplanar overlaps); faces sharing an edge
/// only when coplanar and on the same side of it (folded flat); faces with all three vertices in
/// common always. Degenerate (zero-area) faces are taken as the segment or point they are.
/// Throws InvalidInput for a face index out of range or a non-finite vertex. About n log n for
/// n faces (a 10,224-face sphere in 14 ms on the 2-core reference machine).
SelfIntersections findSelfIntersections(const Cage3& cage, std::size_t maxPairs = 64);

/// The same for the edges of a 2D cage: edges with no common vertex intersect when their segments
/// do; edges sharing a vertex only when they overlap beyond it (collinear, folding back); edges
/// sharing both vertices always.
SelfIntersections findSelfIntersections(const Cage2& cage, std::size_t maxPairs = 64);

/// The intersecting pairs that hold at least one of `faces` (3D triangles, 2D edges; any order,
/// repeats ignored), decided as findSelfIntersections decides them: what an edit or a drag could
/// have changed, found with those faces' boxes against every face's (about n + k log n for k
/// faces). InvalidInput for a face out of range, as for findSelfIntersections.
SelfIntersections findSelfIntersectionsOf(const Cage3& cage, const std::vector<int>& faces,
                                          std::size_t maxPairs = 64);
SelfIntersections findSelfIntersectionsOf(const Cage2& cage, const std::vector<int>& edges,
                                          std::size_t maxPairs = 64);

/// The first pair and the count, for messages: "faces 189 and 465 intersect (21 intersecting
/// pairs)", "edges 3 and 9 intersect" (dim 2: edges, 3: faces); "no faces intersect" when none.
std::string describeSelfIntersections(const SelfIntersections& found, int dim);

}  // namespace gc
