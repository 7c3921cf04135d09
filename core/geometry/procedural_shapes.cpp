// Generated cages, meshes and point sets.
#include "core/geometry/procedural_shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "core/geometry/winding_number.h"

namespace gc {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

Cage3 makeUvSphereCage(int rings, int segments, const glm::dvec3& radii) {
  Cage3 c;
  c.vertices.push_back({0, 0, radii.z});
  for (int i = 1; i <= rings; ++i) {
    const double theta = kPi * i / (rings + 1);
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      c.vertices.push_back({radii.x * std::sin(theta) * std::cos(phi),
                            radii.y * std::sin(theta) * std::sin(phi), radii.z * std::cos(theta)});
    }
  }
  c.vertices.push_back({0, 0, -radii.z});
  const int south = static_cast<int>(c.vertices.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) c.faces.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int u0 = ring(i, j), u1 = ring(i, j + 1), l0 = ring(i + 1, j), l1 = ring(i + 1, j + 1);
      c.faces.push_back({u0, l0, l1});
      c.faces.push_back({u0, l1, u1});
    }
  for (int j = 0; j < segments; ++j) c.faces.push_back({south, ring(rings, j + 1), ring(rings, j)});
  return c;
}

Cage3 makeBoxCage(const glm::dvec3& lo, const glm::dvec3& hi, const std::array<int, 3>& n) {
  Cage3 c;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> ijk) {
    auto it = index.find(ijk);
    if (it != index.end()) return it->second;
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * ijk[a] / n[a];
    c.vertices.push_back(p);
    return index[ijk] = static_cast<int>(c.vertices.size()) - 1;
  };
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, cc = (a + 2) % 3;  // e_b x e_c = e_a
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n[b]; ++i)
        for (int j = 0; j < n[cc]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> ijk;
            ijk[a] = side * n[a];
            ijk[b] = i + di;
            ijk[cc] = j + dj;
            return vertex(ijk);
          };
          const int p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          if (side == 1) {
            c.faces.push_back({p00, p10, p11});
            c.faces.push_back({p00, p11, p01});
          } else {
            c.faces.push_back({p00, p11, p10});
            c.faces.push_back({p00, p01, p11});
          }
        }
  }
  return c;
}

std::vector<glm::dvec3> samplePointsInEllipsoid(std::size_t count, const glm::dvec3& radii,
                                                std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> pts;
  pts.reserve(count);
  while (pts.size() < count) {
    const glm::dvec3 p(u(rng), u(rng), u(rng));
    if (glm::dot(p, p) <= 1.0) pts.push_back(p * radii);
  }
  return pts;
}

Cage2 makeStarCage(int spikes, double inner, double outer) {
  Cage2 c;
  const int n = 2 * spikes;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n, r = i % 2 == 0 ? outer : inner;
    c.vertices.push_back({r * std::cos(a), r * std::sin(a)});
    c.faces.push_back({i, (i + 1) % n});
  }
  return c;
}

std::vector<glm::dvec2> samplePointsInCage(const Cage2& cage, std::size_t count, std::uint32_t seed) {
  glm::dvec2 lo = cage.vertices.front(), hi = lo;
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
  std::vector<glm::dvec2> pts;
  pts.reserve(count);
  while (pts.size() < count) {
    const glm::dvec2 p(ux(rng), uy(rng));
    if (windingNumber(cage, p) > 0.5) pts.push_back(p);
  }
  return pts;
}

void twistAboutX(std::vector<glm::dvec3>& points, double x0, double x1, double turns) {
  for (auto& p : points) {
    const double t = std::clamp((p.x - x0) / (x1 - x0), 0.0, 1.0);
    const double a = turns * 2 * kPi * t, ca = std::cos(a), sa = std::sin(a);
    p = {p.x, ca * p.y - sa * p.z, sa * p.y + ca * p.z};
  }
}

}  // namespace gc
