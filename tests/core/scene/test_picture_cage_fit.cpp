// Fitting a picture to its cage (the picture's placement, pixels to world) as the inverse of
// fitting the cage to the picture: the picture's corners land where the margin rule puts them,
// and the two fits agree, whichever runs first.
#include <catch2/catch.hpp>
#include <string>

#include "core/scene/picture_cage_fit.h"

using namespace gc;

namespace {

/// A closed loop through `points` (counter-clockwise).
Cage2 loop(const std::vector<glm::dvec2>& points) {
  Cage2 c;
  c.vertices = points;
  for (std::size_t i = 0; i < points.size(); ++i)
    c.faces.push_back({int(i), int((i + 1) % points.size())});
  return c;
}

Cage2 mapped(Cage2 cage, const Similarity2& s) {
  for (auto& v : cage.vertices) v = s.apply(v);
  return cage;
}

void boundsOf(const Cage2& cage, glm::dvec2& lo, glm::dvec2& hi) {
  lo = glm::dvec2(1e300);
  hi = glm::dvec2(-1e300);
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
}

}  // namespace

TEST_CASE("similarities: inverse and composition", "[scene][fit]") {
  const Similarity2 a{2.5, {1.0, -3.0}}, b{0.25, {-0.5, 4.0}};
  const glm::dvec2 p(7.0, -2.0);
  CHECK(a.after(b).apply(p).x == Approx(a.apply(b.apply(p)).x));
  CHECK(a.after(b).apply(p).y == Approx(a.apply(b.apply(p)).y));
  CHECK(a.inverse().apply(a.apply(p)).x == Approx(p.x));
  CHECK(a.inverse().apply(a.apply(p)).y == Approx(p.y));
  CHECK(Similarity2{}.isIdentity());
  CHECK_FALSE(a.isIdentity());
  CHECK(a.after(a.inverse()).scale == Approx(1.0));
}

TEST_CASE("a picture fitted to a small-units cage: its corners where the margin rule puts them",
          "[scene][fit]") {
  // A cage of 1.0 x 0.2 around (0.3, -0.1) and a picture of 200 x 100 pixels: the cage is wider
  // than the picture, so its width takes 95% of the picture's, 190 pixels: 1/190 units a pixel.
  const Cage2 cage = loop({{-0.2, -0.2}, {0.8, -0.2}, {0.8, 0.0}, {-0.2, 0.0}});
  const Similarity2 placement = fitPictureToCage(cage, 200, 100);
  CHECK(placement.scale == Approx(1.0 / 190.0));
  const glm::dvec2 lo = placement.apply({0.0, 0.0}), hi = placement.apply({200.0, 100.0});
  const glm::dvec2 centre(0.3, -0.1);
  CHECK(lo.x == Approx(centre.x - 100.0 / 190.0));
  CHECK(hi.x == Approx(centre.x + 100.0 / 190.0));
  CHECK(lo.y == Approx(centre.y - 50.0 / 190.0));
  CHECK(hi.y == Approx(centre.y + 50.0 / 190.0));
  // The cage's width is 95% of the picture's, with equal margins left and right.
  CHECK((0.8 - -0.2) / (hi.x - lo.x) == Approx(0.95));
  CHECK(-0.2 - lo.x == Approx(hi.x - 0.8));

  // A tall cage: its height takes 95% of the picture's.
  const Cage2 tall = loop({{0.0, 0.0}, {0.1, 0.0}, {0.1, 2.0}, {0.0, 2.0}});
  const Similarity2 t = fitPictureToCage(tall, 200, 100);
  CHECK(2.0 / (t.apply({0.0, 100.0}).y - t.apply({0.0, 0.0}).y) == Approx(0.95));
  CHECK(t.apply({100.0, 50.0}).x == Approx(0.05));
  CHECK(t.apply({100.0, 50.0}).y == Approx(1.0));
}

TEST_CASE("fitting the picture to the cage is the inverse of fitting the cage to the picture",
          "[scene][fit]") {
  const Cage2 cage =
      loop({{-0.55, -0.12}, {0.55, -0.12}, {0.55, 0.12}, {0.15, 0.3}, {-0.55, 0.12}});
  const int w = 1116, h = 500;
  const Similarity2 cageFit = fitCageToPicture(cage, w, h);
  const Similarity2 placement = fitPictureToCage(cage, w, h);
  // The cage in the picture's pixels after either fit is the same: the pictures and cages overlap
  // alike, one in pixels and one in the cage's units.
  for (const auto& v : cage.vertices) {
    const glm::dvec2 inPixels = placement.inverse().apply(v);
    CHECK(inPixels.x == Approx(cageFit.apply(v).x).epsilon(1e-12));
    CHECK(inPixels.y == Approx(cageFit.apply(v).y).epsilon(1e-12));
  }
  // Fit picture then fit cage: the cage already fits the placed picture, so it stays put.
  const Similarity2 again = fitCageToPicture(cage, w, h, placement);
  CHECK(again.scale == Approx(1.0).epsilon(1e-12));
  for (const auto& v : cage.vertices) {
    CHECK(again.apply(v).x == Approx(v.x).margin(1e-12));
    CHECK(again.apply(v).y == Approx(v.y).margin(1e-12));
  }
  // Fit cage then fit picture: the fitted cage is in pixels already, the placement the identity.
  const Similarity2 none = fitPictureToCage(mapped(cage, cageFit), w, h);
  CHECK(none.scale == Approx(1.0).epsilon(1e-12));
  CHECK(none.offset.x == Approx(0.0).margin(1e-9));
  CHECK(none.offset.y == Approx(0.0).margin(1e-9));
}

TEST_CASE("fitting a cage to a placed picture fits it where the picture lies", "[scene][fit]") {
  // A 100 x 50 picture placed at half a unit per pixel with its corner at (10, 20): it covers
  // [10, 60] x [20, 45]; a cage far off in other units lands inside with the 5% margin.
  const Similarity2 placement{0.5, {10.0, 20.0}};
  const Cage2 cage = loop({{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}});
  const Cage2 fitted = mapped(cage, fitCageToPicture(cage, 100, 50, placement));
  glm::dvec2 lo, hi;
  boundsOf(fitted, lo, hi);
  CHECK(hi.y - lo.y == Approx(0.95 * 25.0));
  CHECK(hi.x - lo.x == Approx(0.95 * 25.0));
  CHECK(0.5 * (lo.x + hi.x) == Approx(35.0));
  CHECK(0.5 * (lo.y + hi.y) == Approx(32.5));
  // The identity placement is the plain fit.
  const Similarity2 plain = fitCageToPicture(cage, 100, 50);
  CHECK(fitCageToPicture(cage, 100, 50, Similarity2{}) == plain);
}

TEST_CASE("the advice of a cage in other units names both fits, and a placed picture fits it",
          "[scene][fit]") {
  Image picture(200, 100);
  for (std::size_t i = 0; i < picture.rgba.size(); ++i) picture.rgba[i] = 255;
  const Cage2 cage = loop({{-0.5, -0.1}, {0.5, -0.1}, {0.5, 0.1}, {-0.5, 0.1}});
  const std::string advice = pictureCageAdvice(picture, cage);
  CHECK(advice.find("mostly outside the picture") != std::string::npos);
  CHECK(advice.find("Cage > Fit cage to picture") != std::string::npos);
  CHECK(advice.find("Cage > Fit picture to cage") != std::string::npos);
  // Under the placed picture the cage fits: no advice.
  CHECK(pictureCageAdvice(picture, cage, fitPictureToCage(cage, 200, 100)).empty());
}
