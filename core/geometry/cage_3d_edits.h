// Topology edits of a closed 3D cage (split an edge or a face, collapse an edge, delete a vertex,
// flip an edge), each keeping it closed, 2-manifold, consistently oriented and free of new
// self-intersections, and each saying how to make the same change to a deformed cage.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// One edit of a cage's topology: the edited cage, and how its vertices and faces come from the
/// cage before, so that any cage with the same faces (the deformed cage, a pose) gets the same
/// change (applyCage3Edit).
struct Cage3Edit {
  /// Vertex i of the edited cage from the cage before: the sum of weight * old vertex over
  /// `terms`, plus `offset` (the given point minus that combination: 0 for a point on the edge or
  /// face; a deformed cage gets the same offset, as a moved rest vertex keeps its deformation).
  struct VertexSource {
    std::vector<std::pair<int, double>> terms;
    glm::dvec3 offset{0.0};
  };
  Cage3 cage;                                 ///< the edited cage
  std::size_t oldVertexCount = 0;             ///< vertices of the cage before
  std::vector<VertexSource> vertices;         ///< one per vertex of `cage`
  std::vector<std::vector<int>> faceOrigins;  ///< per face of `cage`: the faces before it replaces
  std::vector<int> changedFaces;              ///< faces of `cage` new or moved, sorted
  std::vector<int> focus;                     ///< the vertices the edit made or joined (to select)
  std::string description;                    ///< "split edge 3-7 (new vertex 110)"
};

/// Splits edge ab at `at` projected on it (default its midpoint): faces (a, b, c) and (b, a, d)
/// become (a, m, c), (m, b, c), (b, m, d), (m, a, d) with the new vertex m appended; the first two
/// keep the old faces' numbers, the others are appended. The new vertex is at `at` itself.
Cage3Edit splitEdge(const Cage3& cage, int a, int b, std::optional<glm::dvec3> at = std::nullopt);

/// Splits face `face` (a, b, c) at `at` (default its centroid; the deformed cage gets the same
/// barycentric combination of the point's projection on the face): it becomes (a, b, m) and
/// (b, c, m), (c, a, m) are appended.
Cage3Edit splitFace(const Cage3& cage, int face, std::optional<glm::dvec3> at = std::nullopt);

/// Collapses edge ab into one vertex at `at` (default the midpoint): the lower index of the two
/// stays, the other is removed (later vertices move down by one) with the two faces beside the
/// edge. Refused when a and b share a neighbour other than the two across the edge (the link
/// condition: the cage would pinch) or when the edge is on a tetrahedron.
Cage3Edit collapseEdge(const Cage3& cage, int a, int b,
                       std::optional<glm::dvec3> at = std::nullopt);

/// Deletes vertex v with its fan of faces and fills the hole with triangles between its
/// neighbours: the triangulation whose largest angle between neighbouring faces' normals (the
/// faces around the hole included) is least, then of least area, among those that need no edge
/// the cage has elsewhere (Liepa's hole filling); when that one is refused, the first fan from a
/// neighbour that is not. The fill is appended, later vertices move down by one. Refused on a
/// tetrahedron.
Cage3Edit deleteVertex(const Cage3& cage, int v);

/// Flips edge ab: faces (a, b, c) and (b, a, d) become (c, a, d) and (d, b, c) in their places.
/// Refused when the cage has edge cd already.
Cage3Edit flipEdge(const Cage3& cage, int a, int b);

// Every edit needs a closed, edge-manifold, consistently oriented cage, and is refused with an
// InvalidInput naming the edit and the reason: an index out of range, vertices not joined by an
// edge, a result that would not be 2-manifold, would have a face of zero area, or whose new faces
// would intersect or touch the cage (intersections the cage had already do not count).

/// `other` (same faces as the cage the edit was made on) with the same change: vertices combined
/// by edit.vertices, faces edit.cage.faces. InvalidInput when its vertex count differs.
Cage3 applyCage3Edit(const Cage3Edit& edit, const Cage3& other);

/// The exit faces after the edit: a face is one when every face it replaces was (sorted).
std::vector<int> mapExitFaces(const Cage3Edit& edit, const std::vector<int>& exitFaces);

/// The face with the vertices a, b and c in any order, or -1.
int findCageFace(const Cage3& cage, int a, int b, int c);

/// Whether a and b are joined by an edge of the cage.
bool hasCageEdge(const Cage3& cage, int a, int b);

}  // namespace gc
