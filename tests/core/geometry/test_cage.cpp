// Tests of cage face geometry.
#include <catch2/catch.hpp>

#include "support/cage_family.h"

using namespace gc;

TEST_CASE("cube cage normals point outward and areas add up", "[cage]") {
  const Cage3 cube = test::cubeCage();
  double area = 0;
  for (std::size_t j = 0; j < cube.numFaces(); ++j) {
    const glm::dvec3 n = faceNormal(cube, j);
    const auto& f = cube.faces[j];
    const glm::dvec3 centroid =
        (cube.vertices[f[0]] + cube.vertices[f[1]] + cube.vertices[f[2]]) / 3.0;
    CHECK(glm::dot(n, centroid - glm::dvec3(0.5)) > 0);
    area += faceMeasure(cube, j);
  }
  CHECK(area == Approx(6.0));
  CHECK(cageDiameter(cube) == Approx(std::sqrt(3.0)));
}

TEST_CASE("2D hole loop normals point out of the domain", "[cage]") {
  const Cage2 c = test::squareWithHoleCage();
  // Edge 4 runs (1,1)->(1,3), the hole's left side: its outward normal points into the hole (+x).
  const glm::dvec2 n = faceNormal(c, 4);
  CHECK(n.x == Approx(1.0));
  CHECK(n.y == Approx(0.0).margin(1e-15));
  CHECK(faceMeasure(c, 4) == Approx(2.0));
}
