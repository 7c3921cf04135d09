// Winding numbers at any finite distance and for cages of any size: no overflow, no underflow.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/geometry/winding_number.h"
#include "tests/support/cage_family.h"

using namespace gc;

namespace {

template <typename C>
C scaled(C cage, double s) {
  for (auto& v : cage.vertices) v *= s;
  return cage;
}

}  // namespace

TEST_CASE("winding numbers are 0 far away and 1 inside, whatever the units", "[winding]") {
  for (double s : {1e-150, 1e-60, 1.0, 1e60, 1e150}) {
    INFO("cage scaled by " << s);
    const Cage3 cube = scaled(test::cubeCage(), s);
    const Cage2 l = scaled(test::lPolygonCage(), s);
    CHECK(std::abs(windingNumber(cube, glm::dvec3(0.5 * s, 0.4 * s, 0.3 * s)) - 1.0) < 1e-12);
    CHECK(std::abs(windingNumber(l, glm::dvec2(0.5 * s, 0.5 * s)) - 1.0) < 1e-12);
    for (double far : {1e3, 1e30, 1e100, 1e150, 1e200, 1e300}) {
      INFO("point at " << far);
      CHECK(std::abs(windingNumber(cube, glm::dvec3(far, -0.7 * far, 0.2 * far))) < 1e-9);
      CHECK(std::abs(windingNumber(l, glm::dvec2(-far, 0.3 * far))) < 1e-9);
    }
    const double big = std::numeric_limits<double>::max();
    CHECK(std::abs(windingNumber(cube, glm::dvec3(big, big, -big))) < 1e-9);
    CHECK(std::abs(windingNumber(l, glm::dvec2(-big, big))) < 1e-9);
  }
}
