// The vertex-to-triangle incidence, by counting.
#include "core/geometry/vertex_triangles.h"

namespace gc {

VertexTriangles::VertexTriangles(const std::vector<std::array<int, 3>>& triangles,
                                 std::size_t numVertices)
    : first(numVertices + 1, 0) {
  for (const auto& t : triangles)
    for (int v : t) ++first[std::size_t(v) + 1];
  for (std::size_t v = 0; v < numVertices; ++v) first[v + 1] += first[v];
  faces.resize(first[numVertices]);
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int v : triangles[f]) faces[next[std::size_t(v)]++] = int(f);
}

}  // namespace gc
