// Tests of 2D Green Coordinates: identities, quadrature reference, gradients, conformality, limits.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/coordinates/green_coordinates_2d.h"
#include "support/batch_kernel_testing.h"
#include "support/cage_family.h"
#include "support/green_quadrature_2d.h"
#include "support/polygon_kernel_testing.h"

using namespace gc;
using namespace gc::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Winding number of the cage loops around p (independent crossing count of a ray toward +x).
int windingNumber(const Cage2& c, const glm::dvec2& p) {
  int w = 0;
  for (const auto& f : c.faces) {
    const glm::dvec2 a = c.vertices[f[0]], b = c.vertices[f[1]];
    const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y && b.y > p.y && side > 0) ++w;
    if (a.y > p.y && b.y <= p.y && side < 0) --w;
  }
  return w;
}

double sumPhi(const Cage2& c, const std::vector<double>& coeffs) {
  double s = 0;
  for (std::size_t i = 0; i < c.numVertices(); ++i) s += coeffs[i];
  return s;
}

/// sum phi_i v_i + sum psi_j n_j.
glm::dvec2 reproduce(const Cage2& c, const std::vector<double>& coeffs) {
  glm::dvec2 r(0.0);
  const std::size_t nv = c.numVertices();
  for (std::size_t i = 0; i < nv; ++i) r += coeffs[i] * c.vertices[i];
  for (std::size_t j = 0; j < c.numFaces(); ++j) r += coeffs[nv + j] * faceNormal(c, j);
  return r;
}

/// Interior angle of the domain at vertex i (between its outgoing and reversed incoming edge).
double interiorAngle(const Cage2& c, int i) {
  glm::dvec2 in(0.0), out(0.0);
  for (const auto& f : c.faces) {
    if (f[1] == i) in = c.vertices[f[0]] - c.vertices[i];
    if (f[0] == i) out = c.vertices[f[1]] - c.vertices[i];
  }
  // Counter-clockwise from the outgoing edge to the incoming one sweeps the domain's side.
  double a = std::atan2(out.x * in.y - out.y * in.x, glm::dot(out, in));
  if (a < 0) a += 2 * kPi;
  return a;
}

/// The paper's closed form with its signs fixed (SRT = 2 |a x b|), for points off every
/// edge's supporting line: a second, differently arranged formula to compare with.
std::vector<double> notesClosedForm(const Cage2& c, const glm::dvec2& eta) {
  const std::size_t nv = c.numVertices();
  std::vector<double> out(nv + c.numFaces(), 0.0);
  for (std::size_t j = 0; j < c.numFaces(); ++j) {
    const int ia = c.faces[j][0], ib = c.faces[j][1];
    const glm::dvec2 a = c.vertices[ib] - c.vertices[ia], b = c.vertices[ia] - eta,
                     n = faceNormal(c, j);
    const double q = glm::dot(a, a), s = glm::dot(b, b), r = 2 * glm::dot(a, b), len = std::sqrt(q);
    const double ba = len * glm::dot(b, n), srt = 2 * std::fabs(a.x * b.y - a.y * b.x);
    const double l0 = std::log(s), l1 = std::log(s + q + r);
    const double a0 = std::atan(r / srt) / srt, a1 = std::atan((2 * q + r) / srt) / srt;
    const double a10 = a1 - a0, l10 = l1 - l0;
    out[nv + j] = -len / (4 * kPi) * ((4 * s - r * r / q) * a10 + r / (2 * q) * l10 + l1 - 2);
    out[ib] += ba / (2 * kPi) * (l10 / (2 * q) - a10 * r / q);
    out[ia] -= ba / (2 * kPi) * (l10 / (2 * q) - a10 * (2 + r / q));
  }
  return out;
}

}  // namespace

TEST_CASE("Green 2D: matches the sign-fixed paper closed form away from edge lines", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    if (name == "L" || name == "square with hole")
      continue;  // axis-aligned: points near edge lines
    INFO(name);
    const GreenCoordinates2D k(cage);
    for (const glm::dvec2& p : randomPoints(cage, 31, 50)) {
      if (distanceToCage(cage, p) < 0.01 * cageDiameter(cage)) continue;
      const Eval e = evalKernel(k, p);
      const std::vector<double> ref = notesClosedForm(cage, p);
      for (std::size_t c = 0; c < ref.size(); ++c) CHECK(std::fabs(e.c[c] - ref[c]) < 1e-11);
    }
  }
}

TEST_CASE("Green 2D: linear reproduction inside, zero identity outside, winding number",
          "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    REQUIRE(k.numCoefficients() == int(cage.numVertices() + cage.numFaces()));
    const double diam = cageDiameter(cage);
    int inside = 0, outside = 0;
    for (const glm::dvec2& p : randomPoints(cage, 7, 400)) {
      const int w = windingNumber(cage, p);
      const Eval e = evalKernel(k, p);
      INFO("p = " << p.x << ", " << p.y << ", winding " << w);
      CHECK_FALSE(e.onCage);
      // (The required 1e-10 relative; the closed form reaches ~1e-15, so test tighter.)
      CHECK(std::fabs(sumPhi(cage, e.c) - w) < 1e-13);
      CHECK(glm::length(reproduce(cage, e.c) - double(w) * p) < 1e-12 * diam);
      (w ? inside : outside) += 1;
    }
    CHECK(inside > 20);
    CHECK(outside > 20);
  }
}

TEST_CASE("Green 2D: sum phi is 0 inside the hole", "[green2d]") {
  const Cage2 cage = test::squareWithHoleCage();
  const GreenCoordinates2D k(cage);
  for (const glm::dvec2& p : test::randomPointsInBox<2>(3, 100, {1.01, 1.01}, {2.99, 2.99})) {
    const Eval e = evalKernel(k, p);
    CHECK(std::fabs(sumPhi(cage, e.c)) < 1e-12);
    CHECK(glm::length(reproduce(cage, e.c)) < 1e-10 * cageDiameter(cage));
  }
}

TEST_CASE("Green 2D: agrees with an independent quadrature of the integrals", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    std::vector<glm::dvec2> pts = randomPoints(cage, 11, 12);
    // Near edges (both sides), on edges, at vertices, on edge lines, far away.
    for (std::size_t j = 0; j < cage.numFaces(); j += 3) {
      const glm::dvec2 a = cage.vertices[cage.faces[j][0]], b = cage.vertices[cage.faces[j][1]];
      const glm::dvec2 n = faceNormal(cage, j), m = a + 0.37 * (b - a);
      for (double off : {1e-3, 1e-5, 1e-9, -1e-3, -1e-5, -1e-9}) pts.push_back(m + off * diam * n);
      pts.push_back(a + 0.61 * (b - a));         // on the edge
      pts.push_back(a);                          // at a vertex
      pts.push_back(a + 1e-7 * diam * (a - b));  // near a vertex on the edge's line
      pts.push_back(b + 0.5 * (b - a));          // on the edge's line, beyond b
    }
    pts.push_back(glm::dvec2(10 * diam, -3 * diam));
    for (const glm::dvec2& p : pts) {
      const Eval e = evalKernel(k, p);
      const std::vector<double> ref = test::greenByQuadrature2D(cage, p);
      INFO("p = " << p.x << ", " << p.y);
      for (std::size_t c = 0; c < ref.size(); ++c) {
        INFO("coefficient " << c);
        CHECK(std::fabs(e.c[c] - ref[c]) < 1e-12 * std::max(1.0, std::fabs(ref[c])));
      }
    }
  }
}

TEST_CASE("Green 2D: gradients match central differences", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage), h = 1e-5 * diam;
    int checked = 0;
    for (const glm::dvec2& p : randomPoints(cage, 5, 60)) {
      if (distanceToCage(cage, p) < 0.02 * diam) continue;
      ++checked;
      const Eval e = evalKernel(k, p, true);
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
      // Values with and without gradients (different code paths) agree.
      const Eval valuesOnly = evalKernel(k, p);
      for (int c = 0; c < k.numCoefficients(); ++c)
        CHECK(std::fabs(valuesOnly.c[c] - e.c[c]) < 1e-14);
    }
    CHECK(checked > 20);
  }
}

TEST_CASE("Green 2D: deformations are conformal (paper eq. 4 with s_j of eq. 13)", "[green2d]") {
  std::mt19937 rng(2024);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (int trial = 0; trial < 3; ++trial) {
      // A random deformation: perturbed vertices, then a rotation and scale.
      Cage2 deformed = cage;
      const double angle = noise(rng), scale = 1.5 + 0.3 * noise(rng);
      const glm::dmat2 rot(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
      for (auto& v : deformed.vertices)
        v = scale * (rot * (v + 0.06 * diam * glm::dvec2(noise(rng), noise(rng))));
      std::vector<double> s(cage.numFaces());
      for (std::size_t j = 0; j < cage.numFaces(); ++j)
        s[j] = faceMeasure(deformed, j) / faceMeasure(cage, j);
      int checked = 0;
      for (const glm::dvec2& p : randomPoints(cage, 13 + trial, 60, 0.0)) {
        if (windingNumber(cage, p) != 1) continue;
        ++checked;
        const Eval e = evalKernel(k, p, true);
        glm::dmat2 jac(0.0);  // column-major: jac[col][row]
        const std::size_t nv = cage.numVertices();
        for (std::size_t i = 0; i < nv; ++i)
          for (int r = 0; r < 2; ++r)
            for (int col = 0; col < 2; ++col)
              jac[col][r] += deformed.vertices[i][r] * e.g[2 * i + col];
        for (std::size_t j = 0; j < cage.numFaces(); ++j) {
          const glm::dvec2 n = s[j] * faceNormal(deformed, j);
          for (int r = 0; r < 2; ++r)
            for (int col = 0; col < 2; ++col) jac[col][r] += n[r] * e.g[2 * (nv + j) + col];
        }
        const double a = jac[0][0], b = jac[1][0], c = jac[0][1], d = jac[1][1];
        const double norm = std::sqrt(a * a + b * b + c * c + d * d);
        INFO("p = " << p.x << ", " << p.y << " J = " << a << " " << b << " / " << c << " " << d);
        CHECK((std::fabs(a - d) + std::fabs(b + c)) / norm < 1e-8);
        // Not trivially conformal because of a vanishing Jacobian.
        CHECK(norm > 1e-3);
      }
      CHECK(checked > 5);
    }
  }
}

TEST_CASE("Green 2D: gradients match central differences near edges", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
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

TEST_CASE("Green 2D: invariant under rotation, uniform scale and translation", "[green2d]") {
  const double scale = 3.7, angle = 0.8;
  const glm::dvec2 shift(-5.0, 2.5);
  const glm::dmat2 rot(std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle));
  auto map = [&](const glm::dvec2& p) { return scale * (rot * p) + shift; };
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    Cage2 moved = cage;
    for (auto& v : moved.vertices) v = map(v);
    const GreenCoordinates2D k(cage), km(moved);
    const std::size_t nv = cage.numVertices();
    for (const glm::dvec2& p : randomPoints(cage, 21, 40)) {
      const Eval e = evalKernel(k, p, true), em = evalKernel(km, map(p), true);
      for (std::size_t i = 0; i < nv; ++i) {
        CHECK(std::fabs(e.c[i] - em.c[i]) < 1e-12);
        // grad phi transforms as a covector: grad' = rot grad / scale.
        const glm::dvec2 g = rot * glm::dvec2(e.g[2 * i], e.g[2 * i + 1]) / scale;
        CHECK(glm::length(g - glm::dvec2(em.g[2 * i], em.g[2 * i + 1])) < 1e-10);
      }
      // psi' = scale psi - scale l log(scale) / (2 pi): log r picks up log(scale).
      for (std::size_t j = 0; j < cage.numFaces(); ++j) {
        const double expected =
            scale * e.c[nv + j] - scale * faceMeasure(cage, j) * std::log(scale) / (2 * kPi);
        CHECK(std::fabs(em.c[nv + j] - expected) < 1e-11);
      }
    }
  }
}

TEST_CASE("Green 2D: points very near an edge, on both sides", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const glm::dvec2 a = cage.vertices[cage.faces[j][0]], b = cage.vertices[cage.faces[j][1]];
      const glm::dvec2 n = faceNormal(cage, j);
      for (double along : {0.5, 0.03, 0.98})
        for (double dist : {1e-5, 1e-9}) {
          const glm::dvec2 m = a + along * (b - a);
          for (int side : {-1, 1}) {  // -1: against the outward normal, into the domain
            const glm::dvec2 p = m + double(side) * dist * diam * n;
            const double w = side < 0 ? 1.0 : 0.0;
            const Eval e = evalKernel(k, p, true);
            INFO("edge " << j << " along " << along << " distance " << dist << " side " << side);
            CHECK_FALSE(e.onCage);
            CHECK(allFinite(e.c));
            CHECK(allFinite(e.g));
            CHECK(std::fabs(sumPhi(cage, e.c) - w) < 1e-13);
            CHECK(glm::length(reproduce(cage, e.c) - w * p) < 1e-12 * diam);
          }
        }
    }
  }
}

TEST_CASE("Green 2D: points on edge supporting lines inside a concave cage", "[green2d]") {
  const Cage2 cage = test::lPolygonCage();
  const GreenCoordinates2D k(cage);
  // Lines y = 1 and x = 1 carry edges (2,1)-(1,1) and (1,1)-(1,2).
  const std::vector<glm::dvec2> inside = {
      {0.5, 1.0}, {0.2, 1.0}, {1e-6, 1.0}, {1.0, 0.5}, {1.0, 0.999999}};
  const std::vector<glm::dvec2> outside = {
      {2.5, 1.0}, {1.0, 2.7}, {-1.0, 1.0}, {1.0, -0.5}, {1.5, 1.0 + 1e-9}};
  for (int set = 0; set < 2; ++set)
    for (const glm::dvec2& p : set == 0 ? inside : outside) {
      const double w = set == 0 ? 1.0 : 0.0;
      INFO("p = " << p.x << ", " << p.y);
      const Eval e = evalKernel(k, p, true);
      CHECK_FALSE(e.onCage);
      CHECK(allFinite(e.c));
      CHECK(allFinite(e.g));
      CHECK(std::fabs(sumPhi(cage, e.c) - w) < 1e-12);
      CHECK(glm::length(reproduce(cage, e.c) - w * p) < 1e-12);
      const std::vector<double> ref = test::greenByQuadrature2D(cage, p);
      for (std::size_t c = 0; c < ref.size(); ++c) CHECK(std::fabs(e.c[c] - ref[c]) < 1e-12);
    }
}

TEST_CASE("Green 2D: on an edge the principal value holds (sum phi = 1/2)", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); ++j) {
      const glm::dvec2 a = cage.vertices[cage.faces[j][0]], b = cage.vertices[cage.faces[j][1]];
      for (double along : {0.5, 0.21, 0.999}) {
        const glm::dvec2 p = a + along * (b - a);
        INFO("edge " << j << " along " << along);
        const Eval e = evalKernel(k, p, true);
        CHECK(e.onCage);
        CHECK(allFinite(e.c));
        CHECK(allFinite(e.g));
        CHECK(std::fabs(sumPhi(cage, e.c) - 0.5) < 1e-10);
        CHECK(glm::length(reproduce(cage, e.c) - 0.5 * p) < 1e-10 * diam);
        // The principal value is the mean of the two one-sided limits.
        const glm::dvec2 n = faceNormal(cage, j);
        const Eval in = evalKernel(k, p - 1e-10 * diam * n),
                   out = evalKernel(k, p + 1e-10 * diam * n);
        CHECK_FALSE(in.onCage);
        for (int c = 0; c < k.numCoefficients(); ++c)
          CHECK(std::fabs(e.c[c] - 0.5 * (in.c[c] + out.c[c])) < 1e-7);
      }
    }
  }
}

TEST_CASE("Green 2D: at a vertex sum phi is the interior angle fraction", "[green2d]") {
  const Cage2 hole = test::squareWithHoleCage();
  const GreenCoordinates2D kh(hole);
  CHECK(sumPhi(hole, evalKernel(kh, {0.0, 0.0}).c) == Approx(0.25).margin(1e-12));
  CHECK(sumPhi(hole, evalKernel(kh, {4.0, 4.0}).c) == Approx(0.25).margin(1e-12));
  CHECK(sumPhi(hole, evalKernel(kh, {1.0, 3.0}).c) == Approx(0.75).margin(1e-12));  // hole corner
  const Cage2 ell = test::lPolygonCage();
  const GreenCoordinates2D kl(ell);
  CHECK(sumPhi(ell, evalKernel(kl, {1.0, 1.0}).c) == Approx(0.75).margin(1e-12));  // reflex corner
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t i = 0; i < cage.numVertices(); ++i) {
      const glm::dvec2 p = cage.vertices[i];
      const double fraction = interiorAngle(cage, int(i)) / (2 * kPi);
      INFO("vertex " << i << " fraction " << fraction);
      const Eval e = evalKernel(k, p, true);
      CHECK(e.onCage);
      CHECK(allFinite(e.c));
      CHECK(allFinite(e.g));
      CHECK(std::fabs(sumPhi(cage, e.c) - fraction) < 1e-12);
      CHECK(glm::length(reproduce(cage, e.c) - fraction * p) < 1e-10 * diam);
      // Just off the vertex (inside the tolerance band) the same principal value.
      const Eval nearby = evalKernel(k, p + 1e-13 * diam * glm::dvec2(0.6, 0.8));
      CHECK(nearby.onCage);
      CHECK(std::fabs(sumPhi(cage, nearby.c) - fraction) < 1e-10);
    }
  }
}

TEST_CASE("Green 2D: far away and extreme inputs stay finite", "[green2d]") {
  for (const auto& [name, cage] : polygonCageFamily()) {
    INFO(name);
    const GreenCoordinates2D k(cage);
    const double diam = cageDiameter(cage);
    for (double far : {1e3, 1e6, 1e12, 1e200})
      for (const glm::dvec2 dir : {glm::dvec2(1, 0), glm::dvec2(-0.6, 0.8), glm::dvec2(0, -1)}) {
        const glm::dvec2 p = far * diam * dir;
        INFO("distance " << far << " diameters");
        const Eval e = evalKernel(k, p, true);
        CHECK_FALSE(e.onCage);
        CHECK(allFinite(e.c));
        CHECK(allFinite(e.g));
        CHECK(std::fabs(sumPhi(cage, e.c)) < 1e-12);
        CHECK(glm::length(reproduce(cage, e.c)) < 1e-12 * diam);
        if (far <= 1e6) {
          const std::vector<double> ref = test::greenByQuadrature2D(cage, p);
          for (std::size_t c = 0; c < ref.size(); ++c)
            CHECK(std::fabs(e.c[c] - ref[c]) < 1e-12 * std::max(1.0, std::fabs(ref[c])));
        }
      }
  }
  // Cages far from the origin or at extreme scales.
  for (double scale : {1e-150, 1e150}) {
    Cage2 cage = test::starPolygonCage(4);
    for (auto& v : cage.vertices) v *= scale;
    const GreenCoordinates2D k(cage);
    for (const glm::dvec2 p : {glm::dvec2(0.01, 0.02) * scale, glm::dvec2(3.0, 1.0) * scale}) {
      const Eval e = evalKernel(k, p, true);
      CHECK(allFinite(e.c));
      CHECK(allFinite(e.g));
      CHECK(std::fabs(sumPhi(cage, e.c) - windingNumber(cage, p)) < 1e-9);
    }
  }
}

TEST_CASE("Green 2D: rejects faces that refer to missing vertices", "[green2d]") {
  Cage2 cage = test::lPolygonCage();
  cage.faces.push_back({2, 9});
  CHECK_THROWS(GreenCoordinates2D(cage));
}

TEST_CASE("Green 2D: evaluateMany and float gradients match evaluate point by point", "[green2d]") {
  for (const Cage2& cage : {starPolygonCage(3), squareWithHoleCage(), lPolygonCage()}) {
    INFO("cage of " << cage.numVertices() << " vertices");
    checkBatchesMatchEvaluate(GreenCoordinates2D(cage), cage);
  }
}
