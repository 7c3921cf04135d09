// Cages and meshes for the harmonic-coordinate tests: a 20-vertex L, two components, points
// inside, and a tetrahedral mesh of the unit cube.
#pragma once

#include <random>
#include <vector>

#include "core/geometry/cage.h"
#include "core/geometry/winding_number.h"
#include "core/harmonic/simplex_mesh.h"
#include "support/cage_family.h"

namespace gc::test {

/// The L of lPolygonCage with its edges cut into 20 vertices (long edges in 4, short in 3); the
/// reentrant corner (1, 1) is vertex 10.
inline Cage2 lPolygon20Cage() {
  const std::vector<glm::dvec2> corners = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const int pieces[6] = {4, 3, 3, 3, 3, 4};
  Cage2 c;
  for (int e = 0; e < 6; ++e) {
    const glm::dvec2 a = corners[std::size_t(e)], b = corners[std::size_t(e + 1) % 6];
    for (int k = 0; k < pieces[e]; ++k) c.vertices.push_back(a + (b - a) * (double(k) / pieces[e]));
  }
  closeLoops(c, {20});
  return c;
}

/// Two disjoint squares, [0,1]^2 and [2,3]x[0,1], both counter-clockwise.
inline Cage2 twoSquaresCage() {
  Cage2 c;
  c.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {3, 0}, {3, 1}, {2, 1}};
  closeLoops(c, {4, 4});
  return c;
}

/// A regular convex polygon of n vertices on the unit circle, counter-clockwise.
inline Cage2 regularPolygonCage(int n) {
  Cage2 c;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / n;
    c.vertices.push_back({std::cos(a), std::sin(a)});
  }
  closeLoops(c, {n});
  return c;
}

/// `count` seeded random points with winding number 1 (strictly inside the cage).
inline std::vector<glm::dvec2> pointsInside(const Cage2& cage, unsigned seed, int count) {
  glm::dvec2 lo = cage.vertices[0], hi = lo;
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  std::vector<glm::dvec2> out;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (out.size() < std::size_t(count)) {
    const glm::dvec2 p(lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng));
    if (windingNumber(cage, p) > 0.99) out.push_back(p);
  }
  return out;
}

/// The unit cube cut into n^3 cubes of six tetrahedra each (Kuhn's subdivision).
inline SimplexMesh<3> cubeTetMesh(int n) {
  SimplexMesh<3> m;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.nodes.push_back(glm::dvec3(i, j, k) / double(n));
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          SimplexMesh<3>::Cell cell;
          cell[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            cell[std::size_t(s) + 1] = id(c[0], c[1], c[2]);
          }
          m.cells.push_back(cell);
        }
  return m;
}

}  // namespace gc::test
