// Points on the cage bound with interiorOnCage move with the inside of the cage: at rest they stay
// where they are (Green's principal value would put them at w * eta), and under a deformation they
// land where points just inside land. MVC, continuous there, is unchanged.
#include <catch2/catch.hpp>

#include "core/deform/cage_deformer.h"
#include "core/geometry/procedural_shapes.h"
#include "core/geometry/winding_number.h"

#include <cmath>

using namespace gc;

namespace {

Cage2 lCage() {
  Cage2 c;
  c.vertices = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int i = 0; i < 6; ++i) c.faces.push_back({i, (i + 1) % 6});
  return c;
}

template <int D>
std::vector<typename Cage<D>::Vec> deformed(const std::string& method, const Cage<D>& rest,
                                            const Cage<D>& moved,
                                            const std::vector<typename Cage<D>::Vec>& points,
                                            bool interior) {
  CageDeformer<D> d(makeDeformationMethod<D>(method, {}));
  BindOptions options;
  options.interiorOnCage = interior;
  d.bind(rest, points, options);
  std::vector<typename Cage<D>::Vec> out(points.size());
  d.deform(moved, out.data());
  return out;
}

}  // namespace

TEST_CASE("2D points on the cage move with the inside", "[deform][on-cage]") {
  const Cage2 rest = lCage();
  // Vertices (convex and reflex), edge midpoints, and a point a third along an edge.
  const std::vector<glm::dvec2> onCage = {{0, 0}, {2, 1}, {1, 1}, {1, 0}, {1.5, 1}, {0, 2.0 / 3}};
  Cage2 moved = rest;
  for (auto& v : moved.vertices) v = glm::dvec2(1.3 * v.x + 0.2 * v.y, 0.9 * v.y - 0.1 * v.x * v.x);
  for (const std::string method : {"green", "mvc"}) {
    INFO(method);
    const auto atRest = deformed<2>(method, rest, rest, onCage, true);
    for (std::size_t i = 0; i < onCage.size(); ++i) {
      CHECK(atRest[i].x == Approx(onCage[i].x).margin(1e-12));
      CHECK(atRest[i].y == Approx(onCage[i].y).margin(1e-12));
    }
    // Under a deformation: the limit of points approaching from inside (towards the L's inside
    // point (0.5, 0.5), 1e-7 of the way).
    std::vector<glm::dvec2> near;
    for (const auto& p : onCage) near.push_back(p + 1e-7 * (glm::dvec2(0.5, 0.5) - p));
    const auto a = deformed<2>(method, rest, moved, onCage, true);
    const auto b = deformed<2>(method, rest, moved, near, true);
    for (std::size_t i = 0; i < onCage.size(); ++i) CHECK(glm::length(a[i] - b[i]) < 1e-5);
  }
  // Without the option Green keeps the principal value: w * eta at rest (w = 1/4 at (0, 0)).
  const auto principal = deformed<2>("green", rest, rest, {{0, 0.0}, {1, 0}}, false);
  CHECK(glm::length(principal[1] - glm::dvec2(0.5, 0.0)) < 1e-12);
}

TEST_CASE("3D points on the cage move with the inside", "[deform][on-cage]") {
  const Cage3 rest = makeBoxCage(glm::dvec3(-1.0), glm::dvec3(1.0), {2, 1, 1});
  const std::vector<glm::dvec3> onCage = {{-1, -1, -1}, {1, 0.3, -0.2}, {0, 1, 0}, {0.2, -1, 0.5}};
  Cage3 moved = rest;
  for (auto& v : moved.vertices) v = glm::dvec3(v.x + 0.3 * v.y * v.y, 1.2 * v.y, v.z - 0.2 * v.x);
  for (const std::string method : {"green", "mvc"}) {
    INFO(method);
    const auto atRest = deformed<3>(method, rest, rest, onCage, true);
    for (std::size_t i = 0; i < onCage.size(); ++i)
      CHECK(glm::length(atRest[i] - onCage[i]) < 1e-12);
    std::vector<glm::dvec3> near;
    for (const auto& p : onCage) near.push_back(p * (1.0 - 1e-7));
    const auto a = deformed<3>(method, rest, moved, onCage, true);
    const auto b = deformed<3>(method, rest, moved, near, true);
    for (std::size_t i = 0; i < onCage.size(); ++i) CHECK(glm::length(a[i] - b[i]) < 1e-5);
  }
}

TEST_CASE("a Green bind counts the points outside the cage from its coordinates",
          "[deform][on-cage]") {
  const Cage3 cage = makeBoxCage(glm::dvec3(-1.0), glm::dvec3(1.0), {2, 1, 1});
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 400; ++i)
    points.push_back(glm::dvec3(std::sin(1.3 * i), std::cos(0.7 * i), std::sin(0.31 * i)) * 1.4);
  points.push_back({1.0, 0.2, 0.1});  // on the cage: neither inside nor outside
  CageDeformer<3> green(makeDeformationMethod<3>("green", {}));
  green.bind(cage, points, {});
  REQUIRE(green.stats().outsideCounted);
  CHECK(green.stats().pointsOnCage == 1);
  CHECK(green.stats().pointsOutside == countPointsOutside(cage, points.data(), points.size()));
  CHECK(green.stats().pointsOutside > 50);
  // MVC does not know the winding from its coordinates; Green with exit faces neither.
  CageDeformer<3> mvc(makeDeformationMethod<3>("mvc", {}));
  mvc.bind(cage, points, {});
  CHECK_FALSE(mvc.stats().outsideCounted);
  MethodOptions exits;
  exits.exitFaces = {0};
  CageDeformer<3> partial(makeDeformationMethod<3>("green", exits));
  partial.bind(cage, points, {});
  CHECK_FALSE(partial.stats().outsideCounted);
}
