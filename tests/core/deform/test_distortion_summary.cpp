// summarizeDistortion and its line: count, largest and median, NaN left out, inf kept.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/deform/distortion_summary.h"

using namespace gc;

TEST_CASE("distortion summary: count, max and median", "[distortion]") {
  const DistortionSummary odd = summarizeDistortion({3.0f, 1.0f, 2.0f, 1.5f, 9.0f});
  CHECK(odd.points == 5);
  CHECK(odd.max == 9.0);
  CHECK(odd.median == 2.0);
  // An even count takes the upper middle value.
  const DistortionSummary even = summarizeDistortion({4.0f, 1.0f, 2.0f, 3.0f});
  CHECK(even.points == 4);
  CHECK(even.median == 3.0);
  CHECK(even.max == 4.0);
}

TEST_CASE("distortion summary: NaN is left out, inf is the largest, empty is zero",
          "[distortion]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const DistortionSummary s = summarizeDistortion({nan, 1.25f, inf, 1.0f, nan});
  CHECK(s.points == 3);
  CHECK(std::isinf(s.max));
  CHECK(s.median == 1.25);
  const DistortionSummary none = summarizeDistortion({nan});
  CHECK(none.points == 0);
  CHECK(none.max == 0.0);
  CHECK(none.median == 0.0);
}

TEST_CASE("distortion summary line", "[distortion]") {
  CHECK(distortionSummaryLine("mvc", summarizeDistortion({850.123f, 1.1f, 1.0f})) ==
        "distortion mvc: max 850.1, median 1.1 (3 points)");
  CHECK(distortionSummaryLine(
            "green", summarizeDistortion({std::numeric_limits<float>::infinity(), 2.0f})) ==
        "distortion green: max inf, median inf (2 points)");
}
