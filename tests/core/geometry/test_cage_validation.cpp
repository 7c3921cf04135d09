// Tests of cage validation messages and re-orientation.
#include <catch2/catch.hpp>

#include "core/geometry/cage_validation.h"
#include "core/geometry/winding_number.h"
#include "core/util/errors.h"
#include "support/cage_family.h"

using namespace gc;
using Catch::Matchers::Contains;

namespace {
template <int D>
std::string validationError(Cage<D> cage) {
  std::vector<std::string> warnings;
  try {
    validateCage(cage, "c.obj", warnings);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("valid cages of the family pass unchanged", "[validation]") {
  for (Cage3 c :
       {test::tetrahedronCage(), test::cubeCage(), test::lPrismCage(), test::torusCage()}) {
    std::vector<std::string> warnings;
    const auto before = c.faces;
    CHECK(validateCage(c, "c.obj", warnings).empty());
    CHECK(warnings.empty());
    CHECK(c.faces == before);
  }
  for (Cage2 c : {test::starPolygonCage(3), test::squareWithHoleCage(), test::lPolygonCage()}) {
    std::vector<std::string> warnings;
    CHECK(validateCage(c, "c.cage2", warnings).empty());
    CHECK(warnings.empty());
  }
}

TEST_CASE("3D validation names the bad element", "[validation]") {
  Cage3 open = test::cubeCage();
  open.faces.pop_back();
  CHECK_THAT(validationError(open),
             Contains("c.obj") && Contains("open") && Contains("edge 1-5") && Contains("face 4"));

  Cage3 nonManifold = test::cubeCage();
  nonManifold.vertices.push_back({0.5, -1, 0.5});
  nonManifold.faces.push_back({0, 1, 8});
  nonManifold.faces.push_back({1, 0, 8});
  CHECK_THAT(validationError(nonManifold), Contains("non-manifold edge 0-1"));

  Cage3 inconsistent = test::cubeCage();
  std::swap(inconsistent.faces[3][1], inconsistent.faces[3][2]);
  CHECK_THAT(validationError(inconsistent), Contains("inconsistent orientation"));

  Cage3 nan = test::cubeCage();
  nan.vertices[5].y = std::nan("");
  CHECK_THAT(validationError(nan), Contains("vertex 5") && Contains("non-finite"));

  Cage3 zeroEdge = test::cubeCage();
  zeroEdge.vertices[7] = zeroEdge.vertices[6];
  CHECK_THAT(validationError(zeroEdge), Contains("zero-length edge"));

  Cage3 zeroArea = test::tetrahedronCage();
  zeroArea.vertices[3] = {0.5, 0.5, 0.0};  // flattens the tetrahedron: faces 1..3 stay non-zero
  zeroArea.vertices[2] = {0.25, 0.25, 0.0};
  CHECK_THAT(validationError(zeroArea), Contains("zero area") || Contains("no volume"));

  Cage3 badIndex = test::cubeCage();
  badIndex.faces[2][1] = 42;
  CHECK_THAT(validationError(badIndex), Contains("face 2") && Contains("42"));

  CHECK_THAT(validationError(Cage3{}), Contains("no vertices"));
}

TEST_CASE("an inverted 3D cage is flipped with a warning", "[validation]") {
  Cage3 c = test::torusCage();
  for (auto& f : c.faces) std::swap(f[1], f[2]);
  std::vector<std::string> warnings;
  const auto flipped = validateCage(c, "t.obj", warnings);
  CHECK(flipped.size() == c.numFaces());
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("inward"));
  CHECK(signedMeasure(c) > 0);
  CHECK(windingNumber(c, glm::dvec3(2, 0, 0)) == Approx(1.0));
}

TEST_CASE("a nested inner shell must face inward; one facing outward is flipped", "[validation]") {
  Cage3 c = test::cubeCage();
  for (auto& v : c.vertices) v = v * 4.0 - 2.0;  // outer box [-2, 2]^3
  const Cage3 inner = test::cubeCage();          // inner box [0, 1]^3, outward: wrong for a void
  for (const auto& v : inner.vertices) c.vertices.push_back(v);
  for (auto f : inner.faces) c.faces.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  std::vector<std::string> warnings;
  const auto flipped = validateCage(c, "shell.obj", warnings);
  CHECK(flipped.size() == 12);
  CHECK(flipped.front() == 12);
  CHECK(windingNumber(c, glm::dvec3(0.5)) == Approx(0.0).margin(1e-12));
  CHECK(windingNumber(c, glm::dvec3(-1.5)) == Approx(1.0));
}

TEST_CASE("2D loops: holes clockwise, outer counter-clockwise, errors named", "[validation]") {
  Cage2 c = test::squareWithHoleCage();
  std::swap(c.faces[1][0], c.faces[1][1]);  // break loop 0
  CHECK_THAT(validationError(c), Contains("vertex"));

  // Both loops reversed: both are flipped back.
  Cage2 r = test::squareWithHoleCage();
  for (auto& e : r.faces) std::swap(e[0], e[1]);
  std::vector<std::string> warnings;
  CHECK(validateCage(r, "h.cage2", warnings).size() == 8);
  CHECK(warnings.size() == 2);
  CHECK(r.faces == test::squareWithHoleCage().faces);

  Cage2 open = test::lPolygonCage();
  open.faces.pop_back();
  CHECK_THAT(validationError(open), Contains("open"));

  Cage2 zero = test::lPolygonCage();
  zero.vertices[2] = zero.vertices[1];
  CHECK_THAT(validationError(zero), Contains("zero length"));
}

TEST_CASE("deformed cages must match the rest cage", "[validation]") {
  const Cage3 rest = test::cubeCage();
  Cage3 fewer = rest;
  fewer.vertices.pop_back();
  CHECK_THROWS_WITH(checkDeformedCage(rest, fewer, "d.obj"),
                    Contains("d.obj") && Contains("7 vertices"));
  Cage3 otherFaces = rest;
  otherFaces.faces[4] = {0, 1, 2};
  CHECK_THROWS_WITH(checkDeformedCage(rest, otherFaces, "d.obj"), Contains("face 4"));
  Cage3 nan = rest;
  nan.vertices[0].x = INFINITY;
  CHECK_THROWS_AS(checkDeformedCage(rest, nan, "d.obj"), InvalidInput);
  CHECK_NOTHROW(checkDeformedCage(rest, rest, "d.obj"));
}
