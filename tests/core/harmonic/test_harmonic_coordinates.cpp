// The Harmonic Coordinates kernel: linear reproduction, boundary interpolation, positivity,
// accuracy of the default mesh, CGAL's Harmonic_coordinates_2 as a reference, outside points.
#include <CGAL/Barycentric_coordinates_2/Delaunay_domain_2.h>
#include <CGAL/Barycentric_coordinates_2/Harmonic_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/coordinates/harmonic_coordinates.h"
#include "core/util/errors.h"
#include "support/harmonic_cages.h"

using namespace gc;

namespace {

HarmonicCoordinatesOptions sized(double s) {
  HarmonicCoordinatesOptions o;
  o.meshSize = s;
  return o;
}

std::vector<double> evaluated(const CoordinateKernel<2>& k, const glm::dvec2& p,
                              bool* onCage = nullptr) {
  std::vector<double> c(std::size_t(k.numCoefficients()));
  const bool on = k.evaluate(p, c.data(), nullptr);
  if (onCage) *onCage = on;
  return c;
}

}  // namespace

TEST_CASE("harmonic coordinates reproduce linear functions inside 2D cages", "[harmonic]") {
  for (const Cage2& cage :
       {test::regularPolygonCage(6), test::lPolygon20Cage(), test::squareWithHoleCage(),
        test::twoSquaresCage(), test::starPolygonCage(5, 14)}) {
    const HarmonicCoordinates<2> hc(cage, sized(0.05));
    const std::size_t nv = cage.numVertices();
    REQUIRE(hc.numCoefficients() == int(nv) + 2);
    const double tol = 1e-9 * cageDiameter(cage);
    for (const auto& p : test::pointsInside(cage, 7, 300)) {
      const auto c = evaluated(hc, p);
      double sum = 0;
      glm::dvec2 x(0.0);
      for (std::size_t i = 0; i < nv; ++i) {
        sum += c[i];
        x += c[i] * cage.vertices[i];
      }
      CHECK(sum == Approx(1.0).margin(1e-9));
      CHECK(glm::length(x - p) <= tol);
      CHECK(c[nv] == 0.0);
      CHECK(c[nv + 1] == 0.0);
    }
  }
}

TEST_CASE("harmonic coordinates are the hat functions on the cage", "[harmonic]") {
  const Cage2 cage = test::squareWithHoleCage();
  const HarmonicCoordinates<2> hc(cage, sized(0.05));
  const std::size_t nv = cage.numVertices();
  for (std::size_t j = 0; j < cage.numFaces(); ++j)
    for (double t : {0.0, 0.125, 0.5, 0.9}) {
      const auto& f = cage.faces[j];
      const glm::dvec2 p =
          (1 - t) * cage.vertices[std::size_t(f[0])] + t * cage.vertices[std::size_t(f[1])];
      bool on = false;
      const auto c = evaluated(hc, p, &on);
      CHECK(on);
      for (std::size_t i = 0; i < nv; ++i) {
        const double hat = (int(i) == f[0] ? 1 - t : 0.0) + (int(i) == f[1] ? t : 0.0);
        CHECK(c[i] == Approx(hat).margin(1e-12));
      }
      // Just inside, the interpolated values are continuous with them.
      const glm::dvec2 e = cage.vertices[std::size_t(f[1])] - cage.vertices[std::size_t(f[0])];
      const glm::dvec2 inward = glm::normalize(glm::dvec2(-e.y, e.x)) * 1e-7;
      if (t > 0.0) {
        const auto d = evaluated(hc, p + inward, &on);
        CHECK_FALSE(on);
        for (std::size_t i = 0; i < nv; ++i) CHECK(d[i] == Approx(c[i]).margin(1e-5));
      }
    }
}

TEST_CASE("harmonic coordinates are positive and obey the maximum principle", "[harmonic]") {
  for (const Cage2& cage :
       {test::lPolygon20Cage(), test::starPolygonCage(9, 16), test::squareWithHoleCage()}) {
    const HarmonicCoordinates<2> hc(cage, sized(0.03));
    const std::size_t nv = cage.numVertices();
    // Nodal values (the discrete maximum principle holds for the non-obtuse-ish Delaunay mesh up
    // to a small undershoot) and values at random points.
    double least = 1, most = 0;
    for (double v : hc.nodalValues()) {
      least = std::min(least, v);
      most = std::max(most, v);
    }
    CHECK(least >= -1e-3);
    CHECK(most <= 1.0 + 1e-12);
    for (const auto& p : test::pointsInside(cage, 3, 300)) {
      const auto c = evaluated(hc, p);
      for (std::size_t i = 0; i < nv; ++i) {
        CHECK(c[i] >= -1e-3);
        CHECK(c[i] <= 1.0);
      }
    }
  }
}

TEST_CASE("the default mesh is within 5e-3 of the exact coordinates on a concave 20-vertex L",
          "[harmonic]") {
  const Cage2 cage = test::lPolygon20Cage();
  const HarmonicCoordinates<2> fine(cage, sized(0.008));
  const HarmonicCoordinates<2> standard(cage, HarmonicCoordinatesOptions{});
  std::vector<glm::dvec2> pts = test::pointsInside(cage, 11, 1500);
  // Points crowding the reentrant corner (1, 1), where the coordinates are least smooth.
  for (int k = 1; k <= 200; ++k) {
    const double r = 0.2 * std::pow(0.93, k), a = 0.05 + 4.6 * (k % 17) / 17.0 * 0.999;
    const glm::dvec2 p = glm::dvec2(1, 1) + r * glm::dvec2(std::cos(a), std::sin(a));
    if (windingNumber(cage, p) > 0.99) pts.push_back(p);
  }
  double error = 0;
  for (const auto& p : pts) {
    const auto a = evaluated(standard, p), b = evaluated(fine, p);
    for (std::size_t i = 0; i < a.size(); ++i) error = std::max(error, std::abs(a[i] - b[i]));
  }
  INFO("max difference to the fine mesh " << error);
  CHECK(error < 5e-3);
}

TEST_CASE("harmonic coordinates agree with CGAL's Harmonic_coordinates_2", "[harmonic]") {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_2;
  using Domain = CGAL::Barycentric_coordinates::Delaunay_domain_2<std::vector<Point>, K>;
  using Reference =
      CGAL::Barycentric_coordinates::Harmonic_coordinates_2<std::vector<Point>, Domain, K>;
  const Cage2 cage = test::starPolygonCage(4, 12);
  std::vector<Point> polygon;
  for (const auto& v : cage.vertices) polygon.emplace_back(v.x, v.y);
  Domain domain(polygon);
  const std::vector<Point> seeds = {Point(0, 0)};
  domain.create(0.02, seeds);
  Reference reference(polygon, domain);
  reference.compute();
  const HarmonicCoordinates<2> hc(cage, sized(0.02));
  double error = 0;
  for (const auto& p : test::pointsInside(cage, 5, 400)) {
    std::vector<double> r;
    reference(Point(p.x, p.y), std::back_inserter(r));
    const auto c = evaluated(hc, p);
    REQUIRE(r.size() == cage.numVertices());
    for (std::size_t i = 0; i < r.size(); ++i) error = std::max(error, std::abs(r[i] - c[i]));
  }
  INFO("max difference to CGAL " << error);
  // CGAL's mesh is uniform (edges of 0.02): its own error dominates (measured 3.5e-3, falling to
  // 1.4e-3 with edges of 0.01, while ours at mesh size 0.005 differs from ours at 0.02 by less).
  CHECK(error < 7e-3);
}

TEST_CASE("points outside the cage get their own coordinates in the extra columns", "[harmonic]") {
  const Cage2 cage = test::squareWithHoleCage();
  const HarmonicCoordinates<2> hc(cage, sized(0.1));
  const std::size_t nv = cage.numVertices();
  for (const glm::dvec2 p :
       {glm::dvec2(2, 2), glm::dvec2(-1, 0.5), glm::dvec2(7, 9), glm::dvec2(1.5, 2.9)}) {
    std::vector<double> c(nv + 2), g(2 * (nv + 2));
    CHECK_FALSE(hc.evaluate(p, c.data(), g.data()));
    for (std::size_t i = 0; i < nv; ++i) CHECK(c[i] == 0.0);
    CHECK(c[nv] == p.x);
    CHECK(c[nv + 1] == p.y);
    CHECK(g[nv * 2 + 0] == 1.0);
    CHECK(g[nv * 2 + 1] == 0.0);
    CHECK(g[(nv + 1) * 2 + 0] == 0.0);
    CHECK(g[(nv + 1) * 2 + 1] == 1.0);
  }
  // Just outside within 1e-9 of the diameter: still the boundary values, not the extra columns.
  const auto c = evaluated(hc, glm::dvec2(2, -1e-10));
  CHECK(c[nv] == 0.0);
  CHECK(c[0] + c[1] == Approx(1.0));
}

TEST_CASE("harmonic coordinates on a given tetrahedral mesh reproduce linear functions",
          "[harmonic]") {
  const Cage3 cage = test::cubeCage();
  const HarmonicCoordinates<3> hc(cage, test::cubeTetMesh(6), sized(0.1));
  const std::size_t nv = cage.numVertices();
  REQUIRE(hc.numCoefficients() == int(nv) + 3);
  std::vector<double> c(nv + 3), g(3 * (nv + 3));
  for (const glm::dvec3 p :
       {glm::dvec3(0.3, 0.4, 0.5), glm::dvec3(0.01, 0.9, 0.77), glm::dvec3(0.5, 0.5, 0.5)}) {
    CHECK_FALSE(hc.evaluate(p, c.data(), g.data()));
    glm::dvec3 x(0.0);
    glm::dmat3 jacobian(0.0);
    for (std::size_t i = 0; i < nv; ++i) {
      CHECK(c[i] >= -1e-12);
      x += c[i] * cage.vertices[i];
      for (int k = 0; k < 3; ++k) jacobian[k] += g[i * 3 + std::size_t(k)] * cage.vertices[i];
    }
    CHECK(glm::length(x - p) < 1e-12);
    for (int k = 0; k < 3; ++k)
      for (int r = 0; r < 3; ++r) CHECK(jacobian[k][r] == Approx(k == r ? 1.0 : 0.0).margin(1e-10));
  }
  // On a face: the triangle's hat functions.
  CHECK(hc.evaluate(glm::dvec3(0.25, 0.5, 0.0), c.data(), nullptr));
  double sum = 0;
  for (std::size_t i = 0; i < nv; ++i) sum += c[i];
  CHECK(sum == Approx(1.0));
  CHECK(c[4] == 0.0);
  for (const auto& f : hc.setupFigures()) CHECK(f.second >= 0.0);
}

TEST_CASE("the kernel's setup reports its phases and stops on cancel", "[harmonic]") {
  std::vector<std::string> phases;
  HarmonicCoordinatesOptions o = sized(0.05);
  double last = -1;
  bool monotone = true;
  o.progress = [&](const std::string& phase, double f) {
    if (phases.empty() || phases.back() != phase) phases.push_back(phase);
    monotone = monotone && f >= last;
    last = f;
  };
  const HarmonicCoordinates<2> hc(test::lPolygon20Cage(), o);
  CHECK(phases == std::vector<std::string>{"meshing", "factorisation", "solves", "gradients"});
  CHECK(monotone);
  CHECK(last == 1.0);
  const auto figures = hc.setupFigures();
  REQUIRE(figures.size() >= 6);
  CHECK(figures[0].first == "mesh nodes");
  CHECK(figures[0].second == double(hc.mesh().numNodes()));
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.progress = [&](const std::string& phase, double) {
    if (phase == "solves") cancel = true;
  };
  CHECK_THROWS_AS(HarmonicCoordinates<2>(test::lPolygon20Cage(), o), Cancelled);
}
