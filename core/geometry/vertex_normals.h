// Area-weighted vertex normals of a triangle mesh, recomputed every frame a model moves.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/vertex_triangles.h"

namespace gc {

/// The sum of the (area-weighted) normals of a vertex's triangles, normalised (zero where it
/// vanishes or is not finite): the same as computeVertexNormals, in parallel. The vertex-triangle
/// incidence is built once, so each frame is two parallel passes (face normals, then each
/// vertex's sum of its faces' in a fixed order: the result does not depend on the threads).
class VertexNormals {
 public:
  VertexNormals() = default;
  /// Triangles referring to vertices 0..numVertices - 1 (checked by the caller).
  VertexNormals(const std::vector<std::array<int, 3>>& triangles, std::size_t numVertices);

  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  /// The vertex-triangle incidence built once (also for isClosedOrientedSurface).
  const VertexTriangles& incidence() const { return incidence_; }
  /// Writes 3 floats per vertex of `points` (numVertices of them) to `out`.
  void compute(const std::vector<glm::dvec3>& points, float* out, int threads) const;

 private:
  std::vector<std::array<int, 3>> triangles_;
  VertexTriangles incidence_;
  mutable std::vector<glm::dvec3> faceNormals_;
};

}  // namespace gc
