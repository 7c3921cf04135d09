// Box cages around models: enclosure (winding number 1), validity, sizes, flat sets, bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "core/geometry/box_cage.h"
#include "core/geometry/cage_validation.h"
#include "core/geometry/winding_number.h"
#include "support/error_message.h"

using namespace gc;

namespace {

std::vector<glm::dvec3> pointsOnSphere(std::size_t count, glm::dvec3 centre, double radius,
                                       std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<glm::dvec3> pts;
  while (pts.size() < count) {
    const glm::dvec3 d(g(rng), g(rng), g(rng));
    if (glm::length(d) > 1e-6) pts.push_back(centre + radius * glm::normalize(d));
  }
  return pts;
}

/// Checks that the box is a valid outward cage with nothing to warn about and that every point
/// has winding number 1 with respect to it and lies strictly inside its bounds.
void checkEncloses(Cage3 box, const std::vector<glm::dvec3>& points) {
  std::vector<std::string> warnings;
  CHECK(validateCage(box, "box", warnings).empty());
  CHECK(warnings.empty());
  CHECK(signedMeasure(box) > 0.0);
  glm::dvec3 lo = box.vertices[0], hi = box.vertices[0];
  for (const auto& v : box.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  for (const auto& p : points) {
    CHECK(windingNumber(box, p) == Approx(1.0).margin(1e-9));
    for (int k = 0; k < 3; ++k) {
      CHECK(lo[k] < p[k]);
      CHECK(p[k] < hi[k]);
    }
  }
}

int expectedVertices(const std::array<int, 3>& n) {
  return (n[0] + 1) * (n[1] + 1) * (n[2] + 1) - (n[0] - 1) * (n[1] - 1) * (n[2] - 1);
}

}  // namespace

TEST_CASE("a box around points on a sphere encloses every point", "[core][box-cage]") {
  const auto pts = pointsOnSphere(300, {1.0, -2.0, 0.5}, 1.5, 11);
  const Cage3 box = makeBoxCageAround(pts, {3, 2, 4}, 0.1);
  checkEncloses(box, pts);
  // The bounding box of a sphere sample is nearly the cube of side 3; the box grows it by 0.1 of
  // its diagonal on every side.
  glm::dvec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double grow = 0.1 * glm::length(hi - lo);
  glm::dvec3 boxLo = box.vertices[0], boxHi = box.vertices[0];
  for (const auto& v : box.vertices) {
    boxLo = glm::min(boxLo, v);
    boxHi = glm::max(boxHi, v);
  }
  for (int k = 0; k < 3; ++k) {
    CHECK(boxLo[k] == Approx(lo[k] - grow).epsilon(1e-12));
    CHECK(boxHi[k] == Approx(hi[k] + grow).epsilon(1e-12));
  }
  CHECK(signedMeasure(box) ==
        Approx((hi.x - lo.x + 2 * grow) * (hi.y - lo.y + 2 * grow) * (hi.z - lo.z + 2 * grow))
            .epsilon(1e-12));
}

TEST_CASE("box subdivisions give the grid's surface vertex and face counts", "[core][box-cage]") {
  const auto pts = pointsOnSphere(50, {0, 0, 0}, 1.0, 3);
  for (const std::array<int, 3> n :
       {std::array<int, 3>{1, 1, 1}, {2, 3, 4}, {1, 5, 1}, {64, 1, 2}, {7, 7, 7}}) {
    const Cage3 box = makeBoxCageAround(pts, n, 0.05);
    CHECK(int(box.numVertices()) == expectedVertices(n));
    CHECK(int(box.numFaces()) == 4 * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0]));
    checkEncloses(box, pts);
  }
}

TEST_CASE("flat, collinear and single-point sets get a box with thickness", "[core][box-cage]") {
  SECTION("points in a plane") {
    std::vector<glm::dvec3> pts;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) pts.push_back({i * 0.3, j * 0.2, 4.0});
    // A tiny margin leaves the thin axis to the padding: at least 1e-3 of the diagonal.
    const Cage3 box = makeBoxCageAround(pts, {4, 4, 1}, 1e-9);
    checkEncloses(box, pts);
    double zmin = 1e9, zmax = -1e9;
    for (const auto& v : box.vertices) {
      zmin = std::min(zmin, v.z);
      zmax = std::max(zmax, v.z);
    }
    const double diagonal = std::hypot(2.7, 1.8);
    CHECK(zmax - zmin == Approx(1e-3 * diagonal).epsilon(1e-6));
    CHECK(0.5 * (zmin + zmax) == Approx(4.0).epsilon(1e-12));
  }
  SECTION("points on a line") {
    const std::vector<glm::dvec3> pts = {{-1, 2, 3}, {0, 2, 3}, {5, 2, 3}};
    checkEncloses(makeBoxCageAround(pts, {2, 1, 1}, 0.2), pts);
  }
  SECTION("one point, repeated") {
    const std::vector<glm::dvec3> pts = {{0.5, -0.25, 7}, {0.5, -0.25, 7}};
    const Cage3 box = makeBoxCageAround(pts, {2, 2, 2}, 0.5);
    checkEncloses(box, pts);
    CHECK(signedMeasure(box) == Approx(1e-9).epsilon(1e-6));  // a cube of side 1e-3
  }
  SECTION("one point far from the origin") {
    const std::vector<glm::dvec3> pts = {{3e9, -1e9, 2e9}};
    checkEncloses(makeBoxCageAround(pts, {1, 1, 1}, 0.1), pts);
  }
}

TEST_CASE("box cage arguments are checked", "[core][box-cage]") {
  using test::invalidInputMessage;
  const std::vector<glm::dvec3> pts = {{0, 0, 0}, {1, 1, 1}};
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround({}, {1, 1, 1}, 0.1);
        }) == "box cage: there are no model points to put a box around");
  for (double margin : {0.0, -0.1, 1.0000001, std::nan("")})
    CHECK(invalidInputMessage([&] {
            makeBoxCageAround(pts, {1, 1, 1}, margin);
          }).find("margin must be in (0, 1]") != std::string::npos);
  CHECK_NOTHROW(makeBoxCageAround(pts, {1, 1, 1}, 1.0));
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround(pts, {1, 0, 1}, 0.1);
        }) == "box cage: subdivisions along axis 1 must be 1..64, got 0");
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround(pts, {1, 1, 65}, 0.1);
        }) == "box cage: subdivisions along axis 2 must be 1..64, got 65");
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround(pts, {-3, 1, 1}, 0.1);
        }) == "box cage: subdivisions along axis 0 must be 1..64, got -3");
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround({{0, 0, 0}, {1, std::nan(""), 0}}, {1, 1, 1}, 0.1);
        }) == "box cage: model point 1 has a non-finite coordinate");
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround({{inf, 0, 0}}, {1, 1, 1}, 0.1);
        }) == "box cage: model point 0 has a non-finite coordinate");
  CHECK(invalidInputMessage([&] {
          makeBoxCageAround({{-1e308, 0, 0}, {1e308, 0, 0}}, {1, 1, 1}, 0.1);
        }) == "box cage: the model points are too large or too far apart for a box cage");
}
