// Point-segment and point-triangle distances (closest point by Voronoi regions of the triangle).
#include "core/geometry/point_face_distance.h"

#include <algorithm>

namespace gc {

double pointSegmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(ap);  // vertex a
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(bp);  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + (d1 / (d1 - d3)) * ab));  // edge ab
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(cp);  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + (d2 / (d2 - d6)) * ac));  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)  // edge bc
    return glm::length(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double denom = 1.0 / (va + vb + vc);  // interior: project onto the plane
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

double pointFaceDistance(const Cage2& cage, std::size_t j, const glm::dvec2& p) {
  const auto& f = cage.faces[j];
  return pointSegmentDistance(p, cage.vertices[f[0]], cage.vertices[f[1]]);
}

double pointFaceDistance(const Cage3& cage, std::size_t j, const glm::dvec3& p) {
  const auto& f = cage.faces[j];
  return pointTriangleDistance(p, cage.vertices[f[0]], cage.vertices[f[1]], cage.vertices[f[2]]);
}

}  // namespace gc
