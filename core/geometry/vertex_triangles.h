// Which triangles meet at each vertex of a triangle mesh (a compressed incidence, built once).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace gc {

/// Vertex v's triangles are faces[first[v] .. first[v + 1]), in increasing order.
struct VertexTriangles {
  VertexTriangles() = default;
  /// Triangles referring to vertices 0..numVertices - 1 (checked by the caller).
  VertexTriangles(const std::vector<std::array<int, 3>>& triangles, std::size_t numVertices);
  std::vector<std::size_t> first;
  std::vector<int> faces;
};

}  // namespace gc
