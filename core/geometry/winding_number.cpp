// Winding numbers and signed volumes by solid angles (3D) and angles (2D).
#include "core/geometry/winding_number.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/point_face_distance.h"
#include "core/util/parallel_for.h"

namespace gc {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Beyond these magnitudes of the vectors from the point to a face's corners, their products
/// (up to cubes) could leave the double range.
constexpr double kLarge = 1e100, kSmall = 1e-100;

double maxAbs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

template <typename F>
void forFaces(std::size_t total, const std::vector<int>& faces, F&& f) {
  if (faces.empty()) {
    for (std::size_t j = 0; j < total; ++j) f(j);
  } else {
    for (int j : faces) f(static_cast<std::size_t>(j));
  }
}

}  // namespace

double windingNumber(const Cage3& cage, const glm::dvec3& p, const std::vector<int>& faces) {
  double sum = 0.0;
  forFaces(cage.numFaces(), faces, [&](std::size_t j) {
    const auto& f = cage.faces[j];
    glm::dvec3 a = cage.vertices[f[0]] - p, b = cage.vertices[f[1]] - p,
               c = cage.vertices[f[2]] - p;
    // The solid angle does not change with the scale of a, b, c: bring them near 1 where the
    // products below would overflow (a point beyond ~1e100) or underflow (a tiny cage).
    const double scale = std::max({maxAbs(a), maxAbs(b), maxAbs(c)});
    if (scale > kLarge || (scale < kSmall && scale > 0.0)) {
      a /= scale;
      b /= scale;
      c /= scale;
    }
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den =
        la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    if (num == 0.0) return;  // coplanar: no contribution (principal value)
    sum += 2.0 * std::atan2(num, den);
  });
  return sum / (4.0 * kPi);
}

double windingNumber(const Cage2& cage, const glm::dvec2& p, const std::vector<int>& faces) {
  double sum = 0.0;
  forFaces(cage.numFaces(), faces, [&](std::size_t j) {
    const auto& f = cage.faces[j];
    glm::dvec2 a = cage.vertices[f[0]] - p, b = cage.vertices[f[1]] - p;
    const double scale = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
    if (scale > kLarge || (scale < kSmall && scale > 0.0)) {  // as in 3D: the angle is scale-free
      a /= scale;
      b /= scale;
    }
    const double cross = a.x * b.y - a.y * b.x;
    if (cross == 0.0) return;
    sum += std::atan2(cross, glm::dot(a, b));
  });
  return sum / (2.0 * kPi);
}

double signedMeasure(const Cage3& cage, const std::vector<int>& faces) {
  double vol = 0.0;
  const glm::dvec3 o = cage.vertices.empty() ? glm::dvec3(0.0) : cage.vertices[0];
  forFaces(cage.numFaces(), faces, [&](std::size_t j) {
    const auto& f = cage.faces[j];
    vol += glm::dot(cage.vertices[f[0]] - o,
                    glm::cross(cage.vertices[f[1]] - o, cage.vertices[f[2]] - o));
  });
  return vol / 6.0;
}

double signedMeasure(const Cage2& cage, const std::vector<int>& faces) {
  double area = 0.0;
  const glm::dvec2 o = cage.vertices.empty() ? glm::dvec2(0.0) : cage.vertices[0];
  forFaces(cage.numFaces(), faces, [&](std::size_t j) {
    const auto& f = cage.faces[j];
    const glm::dvec2 a = cage.vertices[f[0]] - o, b = cage.vertices[f[1]] - o;
    area += a.x * b.y - a.y * b.x;
  });
  return area / 2.0;
}

namespace {

template <class CageT, class Vec>
std::size_t countOutside(const CageT& cage, const Vec* points, std::size_t count, int threads) {
  std::vector<unsigned char> outside(count, 0);
  const double onCage = kOnCageRelativeTolerance * cageDiameter(cage);
  parallelFor(count, 1024, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (windingNumber(cage, points[i]) >= 0.5 - 1e-9) continue;
      // A point on the cage (a convex corner's winding fraction is below 1/2) is not outside.
      bool near = false;
      for (std::size_t j = 0; j < cage.numFaces() && !near; ++j)
        near = pointFaceDistance(cage, j, points[i]) <= onCage;
      outside[i] = near ? 0 : 1;
    }
  });
  std::size_t n = 0;
  for (unsigned char o : outside) n += o;
  return n;
}

}  // namespace

std::size_t countPointsOutside(const Cage3& cage, const glm::dvec3* points, std::size_t count,
                               int threads) {
  return countOutside(cage, points, count, threads);
}

std::size_t countPointsOutside(const Cage2& cage, const glm::dvec2* points, std::size_t count,
                               int threads) {
  return countOutside(cage, points, count, threads);
}

}  // namespace gc
