// The family of test cages shared by the property tests: tetrahedron, cube, concave L-prism,
// torus (genus 1), random star polygon, 2D polygon with a hole, 2D L.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/cage.h"

namespace gc::test {

inline Cage3 tetrahedronCage() {
  Cage3 c;
  c.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  c.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return c;
}

/// Unit cube [0,1]^3, the same 12 triangles as ../shared/contract/cube.obj (0-based).
inline Cage3 cubeCage() {
  Cage3 c;
  c.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  c.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return c;
}

/// The L polygon (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) extruded over z in [0,1] (concave).
inline Cage3 lPrismCage() {
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  Cage3 c;
  for (int z = 0; z < 2; ++z)
    for (auto& p : xy) c.vertices.push_back({p[0], p[1], double(z)});
  // Caps: a fan from the reflex vertex 3 (top counter-clockwise from above, bottom reversed).
  const int fan[4][3] = {{3, 4, 5}, {3, 5, 0}, {3, 0, 1}, {3, 1, 2}};
  for (auto& t : fan) {
    c.faces.push_back({6 + t[0], 6 + t[1], 6 + t[2]});
    c.faces.push_back({t[0], t[2], t[1]});
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    c.faces.push_back({i, j, 6 + j});
    c.faces.push_back({i, 6 + j, 6 + i});
  }
  return c;
}

/// A torus around the z axis (major radius 2, minor 0.7), nu x nv quads split into triangles.
inline Cage3 torusCage(int nu = 8, int nv = 6) {
  Cage3 c;
  const double kPi = 3.14159265358979323846;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      c.vertices.push_back(
          {(2 + 0.7 * std::cos(v)) * std::cos(u), (2 + 0.7 * std::cos(v)) * std::sin(u), 0.7 * std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = id(i, j), b = id(i + 1, j), cc = id(i + 1, j + 1), d = id(i, j + 1);
      c.faces.push_back({a, b, cc});
      c.faces.push_back({a, cc, d});
    }
  return c;
}

/// Closes the loops given as consecutive vertex ranges into edges (loop k: its vertex i to i+1).
inline void closeLoops(Cage2& c, const std::vector<int>& loopSizes) {
  int start = 0;
  for (int n : loopSizes) {
    for (int i = 0; i < n; ++i) c.faces.push_back({start + i, start + (i + 1) % n});
    start += n;
  }
}

/// A random star-shaped polygon (counter-clockwise), n vertices, radii in [0.4, 1].
inline Cage2 starPolygonCage(unsigned seed, int n = 12) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.4, 1.0);
  const double kPi = 3.14159265358979323846;
  Cage2 c;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n, r = radius(rng);
    c.vertices.push_back({r * std::cos(a), r * std::sin(a)});
  }
  closeLoops(c, {n});
  return c;
}

/// The square [0,4]^2 (counter-clockwise) with the square hole [1,3]^2 (clockwise).
inline Cage2 squareWithHoleCage() {
  Cage2 c;
  c.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
  closeLoops(c, {4, 4});
  return c;
}

/// The concave L polygon (0,0),(2,0),(2,1),(1,1),(1,2),(0,2), counter-clockwise.
inline Cage2 lPolygonCage() {
  Cage2 c;
  c.vertices = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  closeLoops(c, {6});
  return c;
}

/// Uniform random points in the box [lo, hi], seeded.
template <int D>
std::vector<typename Cage<D>::Vec> randomPointsInBox(unsigned seed, int count,
                                                     typename Cage<D>::Vec lo,
                                                     typename Cage<D>::Vec hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<typename Cage<D>::Vec> pts(count);
  for (auto& p : pts)
    for (int k = 0; k < D; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * u(rng);
  return pts;
}

}  // namespace gc::test
