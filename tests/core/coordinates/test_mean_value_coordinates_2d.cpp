// Tests of 2D Mean Value Coordinates: precision, interpolation, reference, gradients, limits.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/coordinates/mean_value_coordinates_2d.h"
#include "support/batch_kernel_testing.h"
#include "support/cage_family.h"
#include "support/polygon_kernel_testing.h"

using namespace gc;
using namespace gc::test;

namespace {

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

glm::dvec2 combine(const Cage2& c, const std::vector<double>& lambda) {
  glm::dvec2 r(0.0);
  for (std::size_t i = 0; i < c.numVertices(); ++i) r += lambda[i] * c.vertices[i];
  return r;
}

/// An independent reference: per vertex, its neighbours found by searching the edge list, signed
/// angles from atan2 and tan(alpha / 2) from tan, all in long double (Hormann & Floater eq. 11).
std::vector<double> referenceMvc(const Cage2& c, const glm::dvec2& p) {
  using LD = long double;
  const std::size_t nv = c.numVertices();
  auto angle = [&](int i, int k) {  // signed angle at p from v_i to v_k
    const LD ax = LD(c.vertices[i].x) - p.x, ay = LD(c.vertices[i].y) - p.y;
    const LD bx = LD(c.vertices[k].x) - p.x, by = LD(c.vertices[k].y) - p.y;
    return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  };
  std::vector<LD> w(nv, 0);
  LD total = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    int prev = -1, next = -1;
    for (const auto& f : c.faces) {
      if (f[1] == int(i)) prev = f[0];
      if (f[0] == int(i)) next = f[1];
    }
    const LD r = std::hypot(LD(c.vertices[i].x) - p.x, LD(c.vertices[i].y) - p.y);
    w[i] = (std::tan(angle(prev, int(i)) / 2) + std::tan(angle(int(i), next) / 2)) / r;
    total += w[i];
  }
  std::vector<double> out(nv);
  for (std::size_t i = 0; i < nv; ++i) out[i] = double(w[i] / total);
  return out;
}

}  // namespace

TEST_CASE("MVC 2D: partition of unity and linear precision everywhere off the cage", "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    REQUIRE(k.numCoefficients() == int(cage.numVertices()));
    const double diam = cageDiameter(cage);
    for (const glm::dvec2& p : randomPoints(cage, 7, 400, 1.0)) {
      INFO("p = " << p.x << ", " << p.y);
      const Eval e = evalKernel(k, p);
      CHECK_FALSE(e.onCage);
      CHECK(std::fabs(sum(e.c) - 1) < 1e-12);
      CHECK(glm::length(combine(cage, e.c) - p) < 1e-10 * diam);
    }
  }
}

TEST_CASE("MVC 2D: agrees with an independent long-double reference", "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    std::vector<glm::dvec2> pts = randomPoints(cage, 11, 60, 1.0);
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const glm::dvec2 a = cage.vertices[cage.faces[j][0]], b = cage.vertices[cage.faces[j][1]];
      const glm::dvec2 n = faceNormal(cage, j), m = a + 0.37 * (b - a);
      for (double off : {1e-3, 1e-5, 1e-9, -1e-3, -1e-5, -1e-9}) pts.push_back(m + off * diam * n);
      for (double off : {1e-5, 1e-7, 1e-9})  // near a vertex, in several directions
        for (const glm::dvec2& dir : {glm::normalize(a - b + n), glm::normalize(b - a + n),
                                      glm::normalize(b - a - 0.3 * n)})
          pts.push_back(a + off * diam * dir);
      pts.push_back(b + 0.5 * (b - a));  // on the edge's line
    }
    for (const glm::dvec2& p : pts) {
      if (distanceToCage(cage, p) < 1e-10 * diam) continue;  // a line that meets another edge
      INFO("p = " << p.x << ", " << p.y);
      const Eval e = evalKernel(k, p);
      const std::vector<double> ref = referenceMvc(cage, p);
      const double tol = 1e-12;  // required: 1e-8 far, 1e-6 near; reached: ~1e-15
      for (std::size_t i = 0; i < ref.size(); ++i) CHECK(std::fabs(e.c[i] - ref[i]) < tol);
    }
  }
}

TEST_CASE("MVC 2D: interpolates linearly on edges and is the Kronecker delta at vertices",
          "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const int ia = cage.faces[j][0], ib = cage.faces[j][1];
      const glm::dvec2 a = cage.vertices[ia], b = cage.vertices[ib], n = faceNormal(cage, j);
      for (double s : {0.5, 0.13, 0.999}) {
        const glm::dvec2 p = a + s * (b - a);
        INFO("edge " << j << " at " << s);
        const Eval e = evalKernel(k, p, true);
        CHECK(e.onCage);
        CHECK(allFinite(e.g));
        for (std::size_t i = 0; i < cage.numVertices(); ++i) {
          const double expected = int(i) == ia ? 1 - s : int(i) == ib ? s : 0.0;
          CHECK(std::fabs(e.c[i] - expected) < 1e-12);
        }
        // Continuity: just off the edge on both sides (1e-9 of the diameter) within 1e-6.
        for (int side : {-1, 1}) {
          const Eval off = evalKernel(k, p + double(side) * 1e-9 * diam * n, true);
          CHECK_FALSE(off.onCage);
          CHECK(allFinite(off.g));
          for (std::size_t i = 0; i < cage.numVertices(); ++i)
            CHECK(std::fabs(off.c[i] - e.c[i]) < 1e-6);
        }
      }
    }
    for (std::size_t i = 0; i < cage.numVertices(); ++i) {
      for (const glm::dvec2 off : {glm::dvec2(0.0), 1e-13 * diam * glm::dvec2(0.6, -0.8)}) {
        const Eval e = evalKernel(k, cage.vertices[i] + off, true);
        CHECK(e.onCage);
        CHECK(allFinite(e.g));
        for (std::size_t m = 0; m < cage.numVertices(); ++m) CHECK(e.c[m] == (m == i ? 1.0 : 0.0));
      }
    }
  }
}

TEST_CASE("MVC 2D: the polygon with a hole", "[mvc2d]") {
  const Cage2 cage = test::squareWithHoleCage();
  const MeanValueCoordinates2D k(cage);
  // Inside the hole (off the domain) the signed-angle coordinates are still an affine combination.
  for (const glm::dvec2& p : test::randomPointsInBox<2>(3, 100, {1.001, 1.001}, {2.999, 2.999})) {
    const Eval e = evalKernel(k, p);
    CHECK_FALSE(e.onCage);
    CHECK(std::fabs(sum(e.c) - 1) < 1e-12);
    CHECK(glm::length(combine(cage, e.c) - p) < 1e-10);
  }
  // In the domain near the hole, the hole's vertices take part; a point near the middle of a hole
  // edge interpolates that edge.
  const Eval e = evalKernel(k, {2.0, 1.0 - 1e-9});
  CHECK(e.c[4] == Approx(0.5).margin(1e-6));
  CHECK(e.c[7] == Approx(0.5).margin(1e-6));
  const Eval mid = evalKernel(k, {0.5, 2.0});
  for (int i = 4; i < 8; ++i) CHECK(std::fabs(mid.c[i]) > 1e-3);
}

TEST_CASE("MVC 2D: non-negative inside a convex polygon", "[mvc2d]") {
  Cage2 hexagon;
  for (int i = 0; i < 6; ++i)
    hexagon.vertices.push_back(
        {std::cos(i * 1.0471975511965976), std::sin(i * 1.0471975511965976)});
  test::closeLoops(hexagon, {6});
  const MeanValueCoordinates2D k(hexagon);
  for (const glm::dvec2& p : test::randomPointsInBox<2>(5, 200, {-0.8, -0.8}, {0.8, 0.8})) {
    if (std::fabs(p.y) > 0.85 || std::fabs(p.y) > std::sqrt(3.0) * (1 - std::fabs(p.x))) continue;
    const Eval e = evalKernel(k, p);
    for (double x : e.c) CHECK(x >= 0);
  }
}

TEST_CASE("MVC 2D: gradients match central differences", "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    const double diam = cageDiameter(cage), h = 1e-5 * diam;
    int checked = 0;
    for (const glm::dvec2& p : randomPoints(cage, 5, 60)) {
      if (distanceToCage(cage, p) < 0.02 * diam) continue;
      ++checked;
      const Eval e = evalKernel(k, p, true);
      const Eval valuesOnly = evalKernel(k, p);
      for (int c = 0; c < k.numCoefficients(); ++c)
        CHECK(std::fabs(valuesOnly.c[c] - e.c[c]) < 1e-14);
      double gsx = 0, gsy = 0;
      for (int axis = 0; axis < 2; ++axis) {
        glm::dvec2 dp(0.0);
        dp[axis] = h;
        const Eval plus = evalKernel(k, p + dp), minus = evalKernel(k, p - dp);
        for (int c = 0; c < k.numCoefficients(); ++c) {
          const double fd = (plus.c[c] - minus.c[c]) / (2 * h);
          INFO("p = " << p.x << ", " << p.y << " coefficient " << c << " axis " << axis);
          CHECK(std::fabs(e.g[2 * c + axis] - fd) < 1e-6 * (1 + std::fabs(fd)) / diam);
        }
      }
      // Derivatives of the identities: sum grad = 0, sum v_i grad^T = I.
      glm::dmat2 jac(0.0);
      for (int c = 0; c < k.numCoefficients(); ++c) {
        gsx += e.g[2 * c];
        gsy += e.g[2 * c + 1];
        for (int r = 0; r < 2; ++r)
          for (int col = 0; col < 2; ++col) jac[col][r] += cage.vertices[c][r] * e.g[2 * c + col];
      }
      CHECK(std::fabs(gsx) + std::fabs(gsy) < 1e-9 / diam);
      CHECK(std::fabs(jac[0][0] - 1) + std::fabs(jac[1][1] - 1) + std::fabs(jac[0][1]) +
                std::fabs(jac[1][0]) <
            1e-9);
    }
    CHECK(checked > 20);
  }
}

TEST_CASE("MVC 2D: gradients match central differences near edges", "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const glm::dvec2 a = cage.vertices[cage.faces[j][0]], b = cage.vertices[cage.faces[j][1]];
      const glm::dvec2 n = faceNormal(cage, j);
      for (double off : {1e-3, -1e-3, 1e-5, -1e-5}) {
        const glm::dvec2 p = a + 0.4 * (b - a) + off * diam * n;
        const double h = 1e-3 * std::fabs(off) * diam;
        const Eval e = evalKernel(k, p, true);
        for (int axis = 0; axis < 2; ++axis) {
          glm::dvec2 dp(0.0);
          dp[axis] = h;
          const Eval plus = evalKernel(k, p + dp), minus = evalKernel(k, p - dp);
          for (int c = 0; c < k.numCoefficients(); ++c) {
            const double fd = (plus.c[c] - minus.c[c]) / (2 * h);
            INFO("edge " << j << " offset " << off << " coefficient " << c << " axis " << axis);
            CHECK(std::fabs(e.g[2 * c + axis] - fd) < 1e-6 * (1 + std::fabs(fd)));
          }
        }
      }
    }
  }
}

TEST_CASE("MVC 2D: invariant under rotation, uniform scale and translation", "[mvc2d]") {
  const double scale = 0.3, angle = -2.1;
  const glm::dvec2 shift(7.0, -1.5);
  const glm::dmat2 rot(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
  auto map = [&](const glm::dvec2& p) { return scale * (rot * p) + shift; };
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    Cage2 moved = cage;
    for (auto& v : moved.vertices) v = map(v);
    const MeanValueCoordinates2D k(cage), km(moved);
    for (const glm::dvec2& p : randomPoints(cage, 21, 40)) {
      const Eval e = evalKernel(k, p, true), em = evalKernel(km, map(p), true);
      for (std::size_t i = 0; i < cage.numVertices(); ++i) {
        CHECK(std::fabs(e.c[i] - em.c[i]) < 1e-11);
        const glm::dvec2 g = rot * glm::dvec2(e.g[2 * i], e.g[2 * i + 1]) / scale;
        CHECK(glm::length(g - glm::dvec2(em.g[2 * i], em.g[2 * i + 1])) <
              1e-8 * (1 + glm::length(g)));
      }
    }
  }
}

TEST_CASE("MVC 2D: far away and extreme inputs stay finite", "[mvc2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const MeanValueCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (double far : {10.0, 1e3, 1e6, 1e12, 1e40, 1e200})
      for (const glm::dvec2 dir : {glm::dvec2(1, 0), glm::dvec2(-0.6, 0.8), glm::dvec2(0, -1)}) {
        const glm::dvec2 p = far * diam * dir;
        INFO("distance " << far << " diameters");
        const Eval e = evalKernel(k, p, true);
        CHECK_FALSE(e.onCage);
        CHECK(allFinite(e.c));
        CHECK(allFinite(e.g));
        // The coordinates grow like the distance; their rounding is ~ 1e-16 of that (the weight sum
        // is taken without cancellation far away; summed naively the error grows like far^3).
        if (far <= 1e6) {
          CHECK(std::fabs(sum(e.c) - 1) < 1e-14 * far);
          CHECK(glm::length(combine(cage, e.c) - p) < 1e-14 * far * diam);
        }
        // Relative linear precision at any distance (extended range beyond ~1e30 diameters).
        CHECK(glm::length(combine(cage, e.c) / far - p / far) < 1e-13 * diam);
        if (far <= 10) {  // the long-double reference is accurate enough up to here
          const std::vector<double> ref = referenceMvc(cage, p);
          for (std::size_t i = 0; i < ref.size(); ++i) CHECK(std::fabs(e.c[i] - ref[i]) < 1e-12);
        }
      }
  }
  for (double scale : {1e-150, 1e150}) {
    Cage2 cage = test::starPolygonCage(4);
    for (auto& v : cage.vertices) v *= scale;
    const MeanValueCoordinates2D k(cage);
    for (const glm::dvec2 p : {glm::dvec2(0.01, 0.02) * scale, glm::dvec2(3.0, 1.0) * scale}) {
      const Eval e = evalKernel(k, p, true);
      CHECK(allFinite(e.c));
      CHECK(allFinite(e.g));
      CHECK(std::fabs(sum(e.c) - 1) < 1e-9);
      CHECK(glm::length(combine(cage, e.c) - p) < 1e-9 * scale);
    }
  }
}

TEST_CASE("MVC 2D: rejects faces that refer to missing vertices", "[mvc2d]") {
  Cage2 cage = test::lPolygonCage();
  cage.faces.push_back({-1, 0});
  CHECK_THROWS(MeanValueCoordinates2D(cage));
}

TEST_CASE("MVC 2D: evaluateMany and float gradients match evaluate point by point", "[mvc2d]") {
  for (const Cage2& cage : {starPolygonCage(3), squareWithHoleCage(), lPolygonCage()}) {
    INFO("cage of " << cage.numVertices() << " vertices");
    checkBatchesMatchEvaluate(MeanValueCoordinates2D(cage), cage);
  }
}
