// The one distortion colour scale: the clamp of its top, positions, ticks and colour stops.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/deform/distortion_scale.h"

using namespace gc;

TEST_CASE("the distortion scale clamps its top one way for every user", "[distortion-scale]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(DistortionScale::clampTop(std::nan("")) == DistortionScale::kDefaultTop);
  CHECK(DistortionScale::clampTop(inf) == DistortionScale::kDefaultTop);
  CHECK(DistortionScale::clampTop(1.0) == DistortionScale::kDefaultTop);
  CHECK(DistortionScale::clampTop(-3.0) == DistortionScale::kDefaultTop);
  CHECK(DistortionScale::clampTop(1.001) == DistortionScale::kMinTop);
  CHECK(DistortionScale::clampTop(3.2) == 3.2);
  CHECK(DistortionScale(0.5).top() == DistortionScale::kDefaultTop);
  CHECK(DistortionScale(100.0).logTop() == std::log(100.0));
}

TEST_CASE("ratios map to log(ratio) / log(top); ticks are 1, 3, 10, ... and the top",
          "[distortion-scale]") {
  const DistortionScale scale(100.0);
  CHECK(scale.position(1.0) == 0.0);
  CHECK(scale.position(0.5) == 0.0);
  CHECK(scale.position(std::nan("")) == 0.0);
  CHECK(scale.position(10.0) == Approx(0.5).epsilon(1e-15));
  CHECK(scale.position(100.0) == Approx(1.0).epsilon(1e-15));
  CHECK(scale.position(1000.0) == Approx(1.5).epsilon(1e-15));  // not clamped
  CHECK(scale.ticks() == std::vector<double>{1, 3, 10, 30, 100});
  CHECK(DistortionScale(10.0).ticks() == std::vector<double>{1, 3, 10});
  CHECK(DistortionScale(3.2).ticks() == std::vector<double>{1, 3.2});  // 3 is too close to 3.2
}

TEST_CASE("the colour map is linear between its nine stops", "[distortion-scale]") {
  const auto& stops = distortionColourStops();
  for (int i = 0; i <= 8; ++i) CHECK(viridis(i / 8.0) == stops[std::size_t(i)]);
  const glm::vec3 mid = viridis(1.5 / 8.0);
  const glm::vec3 expected = 0.5f * (stops[1] + stops[2]);
  CHECK(glm::length(mid - expected) < 1e-6f);
  CHECK(viridis(-1.0) == stops[0]);
  CHECK(viridis(std::nan("")) == stops[0]);
  CHECK(viridis(7.0) == stops[8]);
  const DistortionScale scale(10.0);
  CHECK(scale.colour(std::numeric_limits<double>::infinity()) == stops[8]);
  CHECK(scale.colour(1.0) == stops[0]);
  CHECK(scale.colour(10.0) == stops[8]);
}
