// Closed oriented surfaces: directed edges sorted and matched with their reverses.
#include "core/geometry/closed_surface.h"

#include <algorithm>
#include <cstdint>

namespace gc {

bool isClosedOrientedSurface(const std::vector<std::array<int, 3>>& triangles,
                             std::size_t numVertices) {
  if (triangles.empty()) return false;
  (void)numVertices;
  const auto key = [](int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  std::vector<std::uint64_t> edges;
  edges.reserve(triangles.size() * 3);
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
    for (int k = 0; k < 3; ++k) edges.push_back(key(t[k], t[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const std::uint64_t e : edges) {
    const std::uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
  }
  return true;
}

double signedVolume(const std::vector<glm::dvec3>& points,
                    const std::vector<std::array<int, 3>>& triangles) {
  double sixTimes = 0.0;
  for (const auto& t : triangles)
    sixTimes += glm::dot(points[std::size_t(t[0])],
                         glm::cross(points[std::size_t(t[1])], points[std::size_t(t[2])]));
  return sixTimes / 6.0;
}

}  // namespace gc
