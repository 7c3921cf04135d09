// Vertex normals in two parallel passes over a fixed vertex-triangle incidence.
#include "core/geometry/vertex_normals.h"

#include <cmath>

#include "core/util/parallel_for.h"

namespace gc {

namespace {
constexpr std::size_t kChunk = 8192;
}  // namespace

VertexNormals::VertexNormals(const std::vector<std::array<int, 3>>& triangles, std::size_t numVertices)
    : triangles_(triangles), incidence_(triangles, numVertices) {}

void VertexNormals::compute(const std::vector<glm::dvec3>& points, float* out, int threads) const {
  faceNormals_.resize(triangles_.size());
  parallelFor(triangles_.size(), kChunk, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const auto& t = triangles_[f];
      faceNormals_[f] = glm::cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    }
  });
  const std::vector<std::size_t>& first = incidence_.first;
  const std::vector<int>& faces = incidence_.faces;
  const std::size_t n = first.size() - 1;
  parallelFor(n, kChunk, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      glm::dvec3 sum(0.0);
      for (std::size_t i = first[v]; i < first[v + 1]; ++i) sum += faceNormals_[std::size_t(faces[i])];
      const double len = glm::length(sum);
      const glm::dvec3 unit = (len > 0 && std::isfinite(len)) ? sum / len : glm::dvec3(0.0);
      for (int k = 0; k < 3; ++k) out[3 * v + std::size_t(k)] = float(unit[k]);
    }
  });
}

}  // namespace gc
