// Tests of the closed-form 3D Green Coordinates against their identities, a quadrature, and differences.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/coordinates/green_coordinates_3d.h"
#include "support/cage_family.h"
#include "support/green_quadrature_3d.h"

using namespace gc;

namespace {

const double kPi = 3.14159265358979323846;

struct NamedCage {
  std::string name;
  Cage3 cage;
};

std::vector<NamedCage> cageFamily() {
  return {{"tetrahedron", test::tetrahedronCage()},
          {"cube", test::cubeCage()},
          {"L-prism", test::lPrismCage()},
          {"torus", test::torusCage()}};
}

/// Coefficients of eta (nv + nf), with the on-cage flag.
std::vector<double> coords(const GreenCoordinates3D& g, const glm::dvec3& eta, bool* onCage = nullptr) {
  std::vector<double> c(g.numCoefficients());
  const bool on = g.evaluate(eta, c.data(), nullptr);
  if (onCage) *onCage = on;
  return c;
}

double sumPhi(const Cage3& cage, const std::vector<double>& c) {
  double s = 0;
  for (std::size_t i = 0; i < cage.numVertices(); ++i) s += c[i];
  return s;
}

/// sum phi_i v_i + sum psi_j n_j (paper eq. 7 with the rest cage).
glm::dvec3 reproduce(const Cage3& cage, const std::vector<double>& c) {
  glm::dvec3 r(0.0);
  const std::size_t nv = cage.numVertices();
  for (std::size_t i = 0; i < nv; ++i) r += c[i] * cage.vertices[i];
  for (std::size_t j = 0; j < cage.numFaces(); ++j) r += c[nv + j] * faceNormal(cage, j);
  return r;
}

/// v to an absolute margin (Approx alone would also accept a relative 1.2e-5).
Approx within(double v, double margin) { return Approx(v).epsilon(0.0).margin(margin); }

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

/// Distance from p to the triangle (a, b, c): the projection when it falls inside, else the nearest
/// point of the three sides.
double triangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const glm::dvec3 q = p - glm::dot(p - a, n) * n;
  const glm::dvec3 v[3] = {a, b, c};
  bool inside = true;
  for (int k = 0; k < 3; ++k)
    if (glm::dot(glm::cross(v[(k + 1) % 3] - v[k], q - v[k]), n) < 0) inside = false;
  if (inside) return std::abs(glm::dot(p - a, n));
  double best = std::numeric_limits<double>::max();
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 e = v[(k + 1) % 3] - v[k];
    const double t = std::clamp(glm::dot(p - v[k], e) / glm::dot(e, e), 0.0, 1.0);
    best = std::min(best, glm::length(p - v[k] - t * e));
  }
  return best;
}

double cageDistance(const Cage3& cage, const glm::dvec3& p) {
  double best = std::numeric_limits<double>::max();
  for (const auto& f : cage.faces)
    best = std::min(best, triangleDistance(p, cage.vertices[f[0]], cage.vertices[f[1]], cage.vertices[f[2]]));
  return best;
}

/// Inside test independent of the coordinates: parity of the crossings of a ray in a fixed generic
/// direction (Moller-Trumbore).
bool insideByRayParity(const Cage3& cage, const glm::dvec3& p) {
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.5773502691896258, 0.4142135623730950, 0.7071067811865476));
  int hits = 0;
  for (const auto& f : cage.faces) {
    const glm::dvec3 a = cage.vertices[f[0]], e1 = cage.vertices[f[1]] - a, e2 = cage.vertices[f[2]] - a;
    const glm::dvec3 pv = glm::cross(dir, e2);
    const double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 tv = p - a;
    const double u = glm::dot(tv, pv) / det;
    if (u < 0 || u > 1) continue;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(dir, qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (glm::dot(e2, qv) / det > 0) ++hits;
  }
  return hits % 2 == 1;
}

/// The cage bounding box grown by `margin` of its diameter on every side.
std::pair<glm::dvec3, glm::dvec3> grownBox(const Cage3& cage, double margin) {
  glm::dvec3 lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const double d = cageDiameter(cage) * margin;
  return {lo - glm::dvec3(d), hi + glm::dvec3(d)};
}

/// A point strictly inside face j (barycentric coordinates >= 0.1), seeded.
glm::dvec3 pointInFace(const Cage3& cage, std::size_t j, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 0.8);
  double b0 = u(rng), b1 = u(rng);
  while (b0 + b1 > 0.9) {
    b0 = u(rng);
    b1 = u(rng);
  }
  const auto& f = cage.faces[j];
  return b0 * cage.vertices[f[0]] + b1 * cage.vertices[f[1]] + (1 - b0 - b1) * cage.vertices[f[2]];
}

glm::dvec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

/// Checks that eta reproduces as w * eta with sum phi = w, for the winding number w expected.
void checkIdentities(const Cage3& cage, const std::vector<double>& c, const glm::dvec3& eta, double w, double tol) {
  const double diam = cageDiameter(cage);
  CHECK(sumPhi(cage, c) == within(w, tol));
  const glm::dvec3 r = reproduce(cage, c) - w * eta;
  CHECK(glm::length(r) <= tol * diam);
}

}  // namespace

TEST_CASE("green3d: the Gauss-Kronrod rule of the reference quadrature is exact to degree 22", "[green3d]") {
  for (int degree : {0, 1, 7, 13, 22}) {
    const test::QuadIntegrand<1, double> f = [degree](double x) { return test::QuadValue<1, double>{std::pow(x, degree)}; };
    double err = 0;
    const auto v = test::gaussKronrod15<1, double>(f, 0.0, 1.0, &err);
    CHECK(v[0] == Approx(1.0 / (degree + 1)).epsilon(1e-14));
  }
}

TEST_CASE("green3d: linear reproduction and partition of unity inside, zero outside", "[green3d]") {
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    REQUIRE(g.numCoefficients() == int(cage.numVertices() + cage.numFaces()));
    const double diam = cageDiameter(cage);
    const auto [lo, hi] = grownBox(cage, 0.1);
    int inside = 0, outside = 0;
    for (const glm::dvec3& p : test::randomPointsInBox<3>(11, 400, lo, hi)) {
      if (cageDistance(cage, p) < 1e-3 * diam) continue;
      const bool in = insideByRayParity(cage, p);
      (in ? inside : outside)++;
      bool on = true;
      const auto c = coords(g, p, &on);
      CHECK_FALSE(on);
      checkIdentities(cage, c, p, in ? 1.0 : 0.0, 1e-10);
      for (std::size_t j = 0; j < cage.numFaces(); ++j) CHECK(c[cage.numVertices() + j] >= 0.0);
    }
    CHECK(inside > 10);
    CHECK(outside > 10);
  }
}

TEST_CASE("green3d: invariant under rotation, uniform scale and translation", "[green3d]") {
  std::mt19937 rng(5);
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    // Rotation from a random unit quaternion, scale k, translation t.
    const glm::dvec3 axis = randomUnit(rng);
    const double angle = 1.234, k = 2.75;
    const glm::dvec3 t(3.5, -1.25, 0.75);
    auto rotate = [&](const glm::dvec3& v) {
      return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
             axis * glm::dot(axis, v) * (1 - std::cos(angle));
    };
    auto map = [&](const glm::dvec3& v) { return k * rotate(v) + t; };
    Cage3 moved = cage;
    for (auto& v : moved.vertices) v = map(v);
    const GreenCoordinates3D g(cage), gm(moved);
    const auto [lo, hi] = grownBox(cage, 0.2);
    for (const glm::dvec3& p : test::randomPointsInBox<3>(12, 40, lo, hi)) {
      const auto c = coords(g, p), cm = coords(gm, map(p));
      const std::size_t nv = cage.numVertices();
      for (std::size_t i = 0; i < nv; ++i) CHECK(cm[i] == within(c[i], 1e-11));
      for (std::size_t j = 0; j < cage.numFaces(); ++j) CHECK(cm[nv + j] == within(k * c[nv + j], 1e-11 * k));
    }
  }
}

TEST_CASE("green3d: points very close to a face, both sides", "[green3d]") {
  std::mt19937 rng(21);
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); j += 3) {
      const glm::dvec3 base = pointInFace(cage, j, rng), n = faceNormal(cage, j);
      for (double delta : {1e-5, 1e-8, 1e-11}) {
        INFO("face " << j << " offset " << delta);
        for (double side : {-1.0, 1.0}) {
          const glm::dvec3 p = base + side * delta * diam * n;
          bool on = true;
          const auto c = coords(g, p, &on);
          CHECK_FALSE(on);
          REQUIRE(allFinite(c));
          checkIdentities(cage, c, p, side < 0 ? 1.0 : 0.0, 1e-11);
        }
      }
    }
  }
}

TEST_CASE("green3d: points very close to edges and vertices", "[green3d]") {
  // The side of an edge a point falls on is not known in advance; the winding number must come out
  // 0 or 1 to rounding and the reproduction must match it. The plain solid-angle formula misses
  // this by ~1e-17 / distance near an edge (1e-6 at 1e-11).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const double diam = cageDiameter(cage);
    for (std::size_t j = 0; j < cage.numFaces(); j += 2) {
      const auto& f = cage.faces[j];
      const glm::dvec3 a = cage.vertices[f[0]], b = cage.vertices[f[1]];
      const glm::dvec3 onEdge = a + u(rng) * (b - a);
      for (double delta : {1e-6, 1e-9, 1e-11}) {
        for (const glm::dvec3& base : {onEdge, a}) {
          glm::dvec3 dir = randomUnit(rng);
          if (base == onEdge) dir = glm::normalize(dir - glm::dot(dir, b - a) / glm::dot(b - a, b - a) * (b - a));
          const glm::dvec3 p = base + delta * diam * dir;
          if (cageDistance(cage, p) < 2 * kOnCageRelativeTolerance * diam) continue;  // grazing: on the cage
          INFO("face " << j << " offset " << delta << (base == a ? " from a vertex" : " from an edge"));
          bool on = true;
          const auto c = coords(g, p, &on);
          CHECK_FALSE(on);
          REQUIRE(allFinite(c));
          const double w = sumPhi(cage, c) > 0.5 ? 1.0 : 0.0;
          checkIdentities(cage, c, p, w, 1e-12);
        }
      }
    }
  }
}

TEST_CASE("green3d: diagonal planes and face planes of the cube", "[green3d]") {
  // Every point of the plane x = y projects onto the diagonal edge of the bottom and top faces;
  // points on z = 0 outside the cube are coplanar with the two bottom faces.
  const Cage3 cube = test::cubeCage();
  const GreenCoordinates3D g(cube);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const double x = u(rng), z = u(rng);
    for (const glm::dvec3& p : {glm::dvec3(x, x, z), glm::dvec3(x, 1 - x, z), glm::dvec3(x, z, 0.0),
                                glm::dvec3(1.0, x, z), glm::dvec3(x, z, x)}) {
      const bool inCube = p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1;
      const double dist = cageDistance(cube, p);
      if (dist < 1e-9) continue;  // on a face: covered by the on-cage test
      INFO("p = " << p.x << " " << p.y << " " << p.z);
      const auto c = coords(g, p);
      REQUIRE(allFinite(c));
      checkIdentities(cube, c, p, inCube ? 1.0 : 0.0, 1e-11);
    }
  }
}

TEST_CASE("green3d: on the cage the principal value (solid-angle fraction)", "[green3d]") {
  const Cage3 cube = test::cubeCage();
  const GreenCoordinates3D g(cube);
  std::vector<double> grads(3 * g.numCoefficients());
  struct Case {
    glm::dvec3 p;
    double fraction;
  };
  const std::vector<Case> cases = {
      {{0.3, 0.6, 0.0}, 0.5},  {{1.0, 0.25, 0.7}, 0.5}, {{0.5, 0.5, 1.0}, 0.5},  // faces (last on a diagonal)
      {{0.4, 0.0, 0.0}, 0.25}, {{1.0, 1.0, 0.3}, 0.25}, {{0.0, 0.77, 1.0}, 0.25},  // cube edges
      {{0.0, 0.0, 0.0}, 0.125}, {{1.0, 1.0, 1.0}, 0.125}, {{1.0, 0.0, 1.0}, 0.125}};  // corners
  for (const auto& cs : cases) {
    INFO("p = " << cs.p.x << " " << cs.p.y << " " << cs.p.z);
    std::vector<double> c(g.numCoefficients());
    CHECK(g.evaluate(cs.p, c.data(), grads.data()));
    REQUIRE(allFinite(c));
    CHECK(allFinite(grads));
    checkIdentities(cube, c, cs.p, cs.fraction, 1e-12);
  }
  // A point within 1e-12 of the diameter counts as on the cage; 1e-11 does not.
  CHECK(g.evaluate({0.3, 0.6, 1e-13}, grads.data(), nullptr));
  CHECK_FALSE(g.evaluate({0.3, 0.6, 1e-11}, grads.data(), nullptr));
  // Within the tolerance of a face but a few tolerances from an edge or a corner: the principal value
  // of the closest cage point (the face), not of the displaced point, which the neighbouring faces
  // would see at a sizeable angle.
  const double tol = kOnCageRelativeTolerance * cageDiameter(cube);
  for (const glm::dvec3& p : {glm::dvec3(0.4, 5 * tol, 0.5 * tol), glm::dvec3(4 * tol, 3 * tol, -0.6 * tol),
                              glm::dvec3(1 - 6 * tol, 0.5, 1 + 0.7 * tol)}) {
    INFO("p = " << p.x << " " << p.y << " " << p.z);
    std::vector<double> c(g.numCoefficients());
    CHECK(g.evaluate(p, c.data(), nullptr));
    CHECK(sumPhi(cube, c) == within(0.5, 1e-12));
  }

  // The L-prism's reflex edge (x = y = 1) has an interior angle of 270 degrees; the tetrahedron's
  // corner at the origin is trirectangular.
  const Cage3 l = test::lPrismCage();
  const GreenCoordinates3D gl(l);
  const glm::dvec3 reflex(1.0, 1.0, 0.4);
  checkIdentities(l, coords(gl, reflex), reflex, 0.75, 1e-12);
  const Cage3 tet = test::tetrahedronCage();
  const GreenCoordinates3D gt(tet);
  checkIdentities(tet, coords(gt, {0, 0, 0}), {0, 0, 0}, 0.125, 1e-12);
  const glm::dvec3 slanted = (tet.vertices[1] + tet.vertices[2] + tet.vertices[3]) / 3.0;
  checkIdentities(tet, coords(gt, slanted), slanted, 0.5, 1e-12);

  // Every vertex of the torus: finite, and the winding number is a solid-angle fraction in (0, 1).
  const Cage3 torus = test::torusCage();
  const GreenCoordinates3D gtor(torus);
  for (const auto& v : torus.vertices) {
    bool on = false;
    const auto c = coords(gtor, v, &on);
    CHECK(on);
    REQUIRE(allFinite(c));
    const double w = sumPhi(torus, c);
    CHECK(w > 0.0);
    CHECK(w < 1.0);
    checkIdentities(torus, c, v, w, 1e-12);
  }
}

TEST_CASE("green3d: far away the coordinates are finite and decay", "[green3d]") {
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const double diam = cageDiameter(cage);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, -0.8, 0.52));
    const std::size_t nv = cage.numVertices();
    for (double dist : {1e2, 0.999e3, 1.001e3, 1e6, 1e12, 1e200}) {
      INFO("distance " << dist << " diameters");
      const glm::dvec3 p = dir * (dist * diam);
      std::vector<double> c(g.numCoefficients()), grads(3 * g.numCoefficients());
      CHECK_FALSE(g.evaluate(p, c.data(), grads.data()));
      REQUIRE(allFinite(c));
      REQUIRE(allFinite(grads));
      CHECK(std::abs(sumPhi(cage, c)) <= 1e-12);
      for (std::size_t j = 0; j < cage.numFaces(); ++j) {
        const double r = dist * diam;  // |p|, without overflowing at 1e200
        const double expected = faceMeasure(cage, j) / (4 * kPi * r);
        CHECK(c[nv + j] == Approx(expected).epsilon(std::max(2.0 / dist, 1e-12)));
      }
    }
  }
  // The face-quadrature branch (beyond 1e3 diameters) continues the closed form, whose phi (a sum of
  // cancelling dipoles there) carries ~1e-8 relative rounding.
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.6, 0.48, -0.64));
    const double diam = cageDiameter(cage);
    const auto inner = coords(g, dir * (0.99999999e3 * diam));
    const auto outer = coords(g, dir * (1.00000001e3 * diam));
    const std::size_t nv = cage.numVertices();
    double phiScale = 0;
    for (std::size_t i = 0; i < nv; ++i) phiScale = std::max(phiScale, std::abs(inner[i]));
    for (std::size_t i = 0; i < nv; ++i) CHECK(outer[i] == within(inner[i], 1e-6 * phiScale));
    for (std::size_t j = 0; j < cage.numFaces(); ++j) CHECK(outer[nv + j] == Approx(inner[nv + j]).epsilon(5e-8));  // the points are 2e-8 apart
  }
}

TEST_CASE("green3d: agrees with an independent quadrature of the integrals", "[green3d]") {
  struct Probe {
    Cage3 cage;
    std::vector<glm::dvec3> points;
  };
  const Cage3 cube = test::cubeCage();
  const double d = 1e-8;
  std::vector<Probe> probes = {
      {test::tetrahedronCage(),
       {{0.2, 0.15, 0.3}, {0.6, 0.6, 0.6}, {-0.3, 0.2, 0.4}, {0.25, 0.25, 1e-5}, {0.25, 0.25, -1e-5},
        {0.1, 0.2, 0.0}, {1.3, -0.2, 0.0}, {0.3, 1e-9, 0.3}}},
      {cube,
       {{0.3, 0.2, 0.4},
        {1.5, 0.3, 0.2},
        {0.3, 0.4, 1e-5},
        {0.3, 0.4, -1e-5},
        {0.3, 0.4, 1e-8},
        {0.3, 0.4, -1e-8},
        {0.3, 0.4, 1e-11},
        {0.7, 0.7, 0.35},   // on the diagonal plane x = y
        {1.4, 1.4, -0.2},   // same plane, outside
        {1.4, 0.4, 0.0},    // on the bottom plane, outside the cube
        {0.3, 0.6, 0.0},    // on a face: the principal value
        {0.5, 0.5, 1.0},    // on a diagonal edge between two coplanar faces
        {0.5, 0.5, d},      // 1e-8 above that diagonal edge
        {0.5 + d, 0.5, d},  // near it, off the diagonal plane
        {0.375, 0.0078125, 0.0078125},  // 1e-2 from a cube edge (dyadic, exact geometry)
        {0.375, 1.0 / (1 << 30), 1.0 / (1 << 29)},  // ~2e-9 from it
        {3.0, 4.0, 5.0}}},
      {test::lPrismCage(), {{0.5, 0.5, 0.5}, {1.5, 1.5, 0.5}, {1.0, 1.0, 0.5}, {1.25, 1.0 + 1e-6, 0.5}, {1.0 + 1e-7, 1.3, 0.2}}},
      {test::torusCage(6, 4), {{2.0, 0.1, 0.05}, {0.1, 0.0, 0.0}, {2.1, 1.3, 0.45}}}};
  double worst = 0;
  for (const auto& probe : probes) {
    const GreenCoordinates3D g(probe.cage);
    for (const glm::dvec3& p : probe.points) {
      INFO("p = " << p.x << " " << p.y << " " << p.z << " (" << probe.cage.numFaces() << " faces)");
      const auto c = coords(g, p);
      const auto q = test::greenCoordinatesByQuadrature3D(probe.cage, p);
      const double diff = maxAbsDiff(c, q);
      worst = std::max(worst, diff);
      CHECK(diff <= 1e-11);
    }
  }
  INFO("worst difference " << worst);
  CHECK(worst <= 1e-11);
}

TEST_CASE("green3d: near an edge at generic points, against a long-double quadrature", "[green3d]") {
  // A rotated, shifted cube, so that the differences v - eta round: the double quadrature then loses
  // ~1e-16 / distance near an edge (1e-10 here), so the reference is computed in long double.
  Cage3 cube = test::cubeCage();
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  const double angle = 0.7;
  for (auto& v : cube.vertices)
    v = v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) + axis * glm::dot(axis, v) * (1 - std::cos(angle)) +
        glm::dvec3(0.31, -0.17, 0.23);
  const GreenCoordinates3D g(cube);
  // Edge 0-1 (a cube edge) and the bottom diagonal 0-3 (between two coplanar faces).
  const glm::dvec3 v0 = cube.vertices[0], v1 = cube.vertices[1], v3 = cube.vertices[3], v5 = cube.vertices[5];
  const glm::dvec3 nBottom = faceNormal(cube, 0), nFront = faceNormal(cube, 4);
  const std::vector<glm::dvec3> points = {
      v0 + 0.37 * (v1 - v0) + 2e-8 * glm::normalize(nBottom + 0.3 * nFront),  // outside, near the cube edge
      v0 + 0.61 * (v3 - v0) - 3e-8 * nBottom + 1e-8 * glm::normalize(v5 - v0)};  // inside, near the diagonal
  for (const glm::dvec3& p : points) {
    const auto c = coords(g, p);
    const auto q = test::greenCoordinatesByQuadrature3D<long double>(cube, p, 1e-12);
    CHECK(maxAbsDiff(c, q) <= 1e-11);
    CHECK(std::min(std::abs(sumPhi(cube, q)), std::abs(sumPhi(cube, q) - 1)) <= 1e-12);
  }
}

TEST_CASE("green3d: gradients match central differences", "[green3d]") {
  auto check = [](const GreenCoordinates3D& g, const glm::dvec3& p, double step, double tol) {
    const int nc = g.numCoefficients();
    std::vector<double> c(nc), grads(3 * nc), cp(nc), cm(nc);
    g.evaluate(p, c.data(), grads.data());
    double scale = 0;
    for (double x : grads) scale = std::max(scale, std::abs(x));
    double worst = 0;
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 dp(0.0);
      dp[k] = step;
      g.evaluate(p + dp, cp.data(), nullptr);
      g.evaluate(p - dp, cm.data(), nullptr);
      for (int i = 0; i < nc; ++i) {
        const double fd = (cp[i] - cm[i]) / (2 * step);
        worst = std::max(worst, std::abs(fd - grads[i * 3 + k]) / scale);
      }
    }
    return worst <= tol;
  };
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const double diam = cageDiameter(cage);
    const auto [lo, hi] = grownBox(cage, 0.3);
    for (const glm::dvec3& p : test::randomPointsInBox<3>(17, 30, lo, hi)) {
      if (cageDistance(cage, p) < 0.02 * diam) continue;
      INFO("p = " << p.x << " " << p.y << " " << p.z);
      CHECK(check(g, p, 1e-5 * diam, 1e-6));
    }
  }
  const Cage3 cube = test::cubeCage();
  const GreenCoordinates3D g(cube);
  CHECK(check(g, {0.3, 0.4, 1e-3}, 1e-7, 1e-6));               // near a face
  CHECK(check(g, {0.4, 1e-4, -2e-4}, 1e-7, 1e-6));             // near an edge, outside
  CHECK(check(g, {0.5 + 1e-6, 0.5, 1e-6}, 1e-9, 1e-6));        // near a diagonal edge (exact-cross path)
  CHECK(check(g, {0.5, 0.5, 0.5 + 1e8 * std::sqrt(3.0)}, 1e4, 1e-6));  // face-quadrature branch
}

TEST_CASE("green3d: evaluateMany matches evaluate point by point", "[green3d]") {
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const int nc = g.numCoefficients();
    const double diam = cageDiameter(cage);
    const auto [lo, hi] = grownBox(cage, 0.3);
    std::vector<glm::dvec3> pts = test::randomPointsInBox<3>(23, 37, lo, hi);
    pts[3] = cage.vertices[1];                                           // on the cage
    pts[9] = (cage.vertices[cage.faces[2][0]] + cage.vertices[cage.faces[2][1]]) * 0.5;  // on an edge
    pts[10] = pts[9] + glm::dvec3(1e-10, -2e-10, 3e-10) * diam;           // near it
    pts[11] = cage.vertices[2] + glm::dvec3(0.6, -0.48, 0.64) * (1e-9 * diam);   // near a vertex
    pts[12] = cage.vertices[0] + glm::dvec3(-0.36, 0.48, 0.8) * (1e-11 * diam);  // nearer
    pts[17] = glm::dvec3(1e9, 2e8, -3e9) * diam;                          // face-quadrature branch
    pts[18] = glm::dvec3(-1e300, 0, 1e300);
    for (int count : {1, 5, 8, 13, 37}) {
      std::vector<double> many(std::size_t(count) * nc);
      std::unique_ptr<bool[]> onCage(new bool[count]);
      // Coefficients alone, and coefficients with gradients from the same pass.
      std::vector<double> withGrads(std::size_t(count) * nc), grads(std::size_t(count) * nc * 3);
      std::unique_ptr<bool[]> onCageGrads(new bool[count]);
      g.evaluateMany(pts.data(), count, many.data(), nullptr, onCage.get());
      g.evaluateMany(pts.data(), count, withGrads.data(), grads.data(), onCageGrads.get());
      for (int i = 0; i < count; ++i) {
        INFO("point " << i << " of " << count);
        std::vector<double> one(nc), oneGrads(std::size_t(nc) * 3);
        const bool on = g.evaluate(pts[i], one.data(), oneGrads.data());
        CHECK(on == onCage[i]);
        CHECK(on == onCageGrads[i]);
        const std::vector<double> row(many.begin() + std::size_t(i) * nc, many.begin() + std::size_t(i + 1) * nc);
        const std::vector<double> rowG(withGrads.begin() + std::size_t(i) * nc,
                                       withGrads.begin() + std::size_t(i + 1) * nc);
        std::vector<double> gradRow(std::size_t(nc) * 3);  // column j holds count values
        for (std::size_t j = 0; j < gradRow.size(); ++j) gradRow[j] = grads[j * count + i];
        REQUIRE(allFinite(row));
        REQUIRE(allFinite(gradRow));
        double worst = 0, worstG = 0, worstGrad = 0;
        for (int k = 0; k < nc; ++k) {
          worst = std::max(worst, std::abs(row[k] - one[k]) / (1 + std::abs(one[k])));
          worstG = std::max(worstG, std::abs(rowG[k] - one[k]) / (1 + std::abs(one[k])));
        }
        // Compared relative to the row's largest gradient. Near a cage vertex the gradient's terms
        // grow like diameter / distance and cancel, so both paths carry rounding of eps times that
        // ratio (16 eps allowed for it there).
        double scale = 1, nearest = std::numeric_limits<double>::infinity();
        for (double v : oneGrads) scale = std::max(scale, std::abs(v));
        for (const auto& v : cage.vertices) nearest = std::min(nearest, glm::length(v - pts[i]));
        const double gradTol =
            std::max(1e-12, 16 * std::numeric_limits<double>::epsilon() * diam / nearest);
        for (int k = 0; k < 3 * nc; ++k) worstGrad = std::max(worstGrad, std::abs(gradRow[k] - oneGrads[k]) / scale);
        CHECK(worst <= 1e-13);
        CHECK(worstG <= 1e-13);
        CHECK(worstGrad <= gradTol);
      }
    }
  }
}

TEST_CASE("green3d: float gradients straight into tiles match evaluate()", "[green3d]") {
  // The float pass (16 points at a time into 16-point tiles) against the double scalar path, for
  // aligned and unaligned first rows (the latter through the default path) and partial tiles.
  for (const auto& [name, cage] : cageFamily()) {
    INFO(name);
    const GreenCoordinates3D g(cage);
    const std::size_t nc = std::size_t(g.numCoefficients());
    const double diam = cageDiameter(cage);
    const auto [lo, hi] = grownBox(cage, 0.3);
    std::vector<glm::dvec3> pts = test::randomPointsInBox<3>(41, 53, lo, hi);
    pts[3] = cage.vertices[1];                                                           // on the cage
    pts[9] = (cage.vertices[cage.faces[2][0]] + cage.vertices[cage.faces[2][1]]) * 0.5;  // on an edge
    pts[10] = pts[9] + glm::dvec3(1e-10, -2e-10, 3e-10) * diam;                           // near it
    pts[20] = glm::dvec3(1e9, 2e8, -3e9) * diam;                                          // far
    for (const auto& [first, count] : {std::pair<std::size_t, int>{0, 41}, {16, 16}, {32, 5}, {5, 13}}) {
      INFO("first row " << first << ", " << count << " points");
      const std::size_t rows = first + std::size_t(count) + 7;
      std::array<GradientMatrix<float>, 3> grads;
      for (auto& m : grads) m = GradientMatrix<float>(rows, nc);
      std::vector<double> coeffs(std::size_t(count) * nc);
      std::unique_ptr<bool[]> onCage(new bool[std::size_t(count)]);
      g.evaluateManyFloatGradients(pts.data(), count, coeffs.data(), grads, first, onCage.get());
      double worstCoeff = 0, worstGrad = 0;
      for (int i = 0; i < count; ++i) {
        std::vector<double> one(nc), oneGrads(nc * 3);
        CHECK(g.evaluate(pts[std::size_t(i)], one.data(), oneGrads.data()) == onCage[std::size_t(i)]);
        double scale = 1;
        for (double v : oneGrads) scale = std::max(scale, std::abs(v));
        for (std::size_t c = 0; c < nc; ++c) {
          worstCoeff = std::max(worstCoeff, std::abs(coeffs[std::size_t(i) * nc + c] - one[c]) / (1 + std::abs(one[c])));
          for (int k = 0; k < 3; ++k) {
            const double got = grads[std::size_t(k)].get(first + std::size_t(i), c);
            REQUIRE(std::isfinite(got));
            worstGrad = std::max(worstGrad, std::abs(got - oneGrads[c * 3 + std::size_t(k)]) / scale);
          }
        }
      }
      // Float arithmetic over a face's ~20 terms: up to 4.6e-7 of the row's largest gradient seen
      // (8 float ulps; rounding the stored value alone costs 6e-8).
      CHECK(worstCoeff <= 1e-13);
      CHECK(worstGrad <= 2e-6);
    }
  }
}

TEST_CASE("green3d: several components and a cavity", "[green3d]") {
  // Two disjoint cubes; and a cube with an inward-facing inner cube (a hollow shell).
  const Cage3 cube = test::cubeCage();
  Cage3 two = cube, shell = cube;
  const int n = int(cube.numVertices());
  for (const auto& v : cube.vertices) two.vertices.push_back(v + glm::dvec3(3, 0, 0));
  for (const auto& f : cube.faces) two.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  for (const auto& v : cube.vertices) shell.vertices.push_back(glm::dvec3(0.25) + 0.5 * v);
  for (const auto& f : cube.faces) shell.faces.push_back({f[0] + n, f[2] + n, f[1] + n});
  const GreenCoordinates3D g2(two), gs(shell);
  checkIdentities(two, coords(g2, {0.3, 0.4, 0.5}), {0.3, 0.4, 0.5}, 1.0, 1e-12);
  checkIdentities(two, coords(g2, {3.6, 0.4, 0.5}), {3.6, 0.4, 0.5}, 1.0, 1e-12);
  checkIdentities(two, coords(g2, {2.0, 0.4, 0.5}), {2.0, 0.4, 0.5}, 0.0, 1e-12);
  checkIdentities(shell, coords(gs, {0.1, 0.5, 0.5}), {0.1, 0.5, 0.5}, 1.0, 1e-12);
  checkIdentities(shell, coords(gs, {0.5, 0.45, 0.55}), {0.5, 0.45, 0.55}, 0.0, 1e-12);
  checkIdentities(shell, coords(gs, {1.5, 0.5, 0.5}), {1.5, 0.5, 0.5}, 0.0, 1e-12);
}
