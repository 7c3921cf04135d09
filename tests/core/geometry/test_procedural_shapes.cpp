// Tests of the generated cages and point sets.
#include <catch2/catch.hpp>

#include "core/geometry/cage_validation.h"
#include "core/geometry/procedural_shapes.h"
#include "core/geometry/winding_number.h"

using namespace gc;

TEST_CASE("generated sphere cages have the paper's sizes and are valid", "[procedural]") {
  Cage3 armadillo = makeUvSphereCage(9, 12, {1.0, 0.6, 1.4});
  CHECK(armadillo.numVertices() == 110);
  CHECK(armadillo.numFaces() == 216);
  Cage3 raptor = makeUvSphereCage(2, 7, {1.0, 1.0, 1.0});
  CHECK(raptor.numVertices() == 16);
  CHECK(raptor.numFaces() == 28);
  for (Cage3* c : {&armadillo, &raptor}) {
    std::vector<std::string> warnings;
    CHECK(validateCage(*c, "gen", warnings).empty());  // nothing flipped: outward as generated
    CHECK(warnings.empty());
  }
}

TEST_CASE("box cages are closed, outward and enclose their interior", "[procedural]") {
  Cage3 box = makeBoxCage({-1, -2, -3}, {1, 2, 3}, {2, 3, 4});
  std::vector<std::string> warnings;
  CHECK(validateCage(box, "box", warnings).empty());
  CHECK(box.numVertices() == std::size_t(3 * 4 * 5 - 1 * 2 * 3));
  CHECK(signedMeasure(box) == Approx(48.0));
  CHECK(windingNumber(box, glm::dvec3(0.3, 0.1, -0.2)) == Approx(1.0));
}

TEST_CASE("ellipsoid samples stay inside and are reproducible", "[procedural]") {
  const auto a = samplePointsInEllipsoid(1000, {1, 2, 3}, 7),
             b = samplePointsInEllipsoid(1000, {1, 2, 3}, 7);
  CHECK(a == b);
  for (const auto& p : a) CHECK(glm::dot(p / glm::dvec3(1, 2, 3), p / glm::dvec3(1, 2, 3)) <= 1.0);
}

TEST_CASE("twist turns the far end by the full angle", "[procedural]") {
  std::vector<glm::dvec3> p = {{0, 1, 0}, {1, 1, 0}, {0.5, 1, 0}};
  twistAboutX(p, 0, 1, 0.25);
  CHECK(p[0].y == Approx(1.0));
  CHECK(p[1].z == Approx(1.0));
  CHECK(p[1].y == Approx(0.0).margin(1e-15));
  CHECK(p[2].y == Approx(std::sqrt(0.5)));
}

TEST_CASE("a star cage is a valid concave polygon and its samples lie inside it", "[procedural]") {
  Cage2 star = makeStarCage(10, 0.55, 1.0);
  std::vector<std::string> warnings;
  CHECK(validateCage(star, "star", warnings).empty());
  CHECK(warnings.empty());
  CHECK(star.numVertices() == 20);
  CHECK(star.numFaces() == 20);
  CHECK(glm::length(star.vertices[0]) == Approx(1.0));
  CHECK(glm::length(star.vertices[1]) == Approx(0.55));
  // Concave: the middle of the segment between two spike tips lies outside.
  CHECK(windingNumber(star, 0.5 * (star.vertices[0] + star.vertices[2])) ==
        Approx(0.0).margin(1e-12));
  const auto a = samplePointsInCage(star, 2000, 3), b = samplePointsInCage(star, 2000, 3);
  CHECK(a == b);
  for (const auto& p : a) CHECK(windingNumber(star, p) == Approx(1.0));
}
