// The frame layout without GL: 1-4 views in rows, columns or a grid, and the panels in margins
// that never cover a view.
#include <catch2/catch.hpp>

#include "render/frame_layout.h"

using namespace gc;

namespace {

bool overlaps(const Viewport& a, const Viewport& b) {
  if (a.width <= 0 || b.width <= 0) return false;
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool inside(const Viewport& v, int width, int height) {
  return v.x >= 0 && v.y >= 0 && v.x + v.width <= width && v.y + v.height <= height;
}

/// How large content of the given aspect (width / height) shows in a view: it is fitted.
std::function<double(const Viewport&)> fitting(double aspect) {
  return [aspect](const Viewport& v) { return std::min(v.width / aspect, double(v.height)); };
}

FramePanels panelsFor(int views, int width, int height, bool legend, bool histogram) {
  FramePanels p;
  p.width = width;
  p.height = height;
  p.views = views;
  p.gap = 6;
  for (int k = 0; k < views && views > 1; ++k) p.labels.push_back({60 + 10 * k, 22});
  p.legend = legend;
  p.legendVertical = {70, 200};
  p.legendHorizontal = {260, 50};
  p.histogram = histogram;
  p.histogramSize = {300, 150};
  return p;
}

}  // namespace

TEST_CASE("one view without panels takes the whole frame", "[layout]") {
  const FrameLayout l = arrangeFrame(panelsFor(1, 640, 480, false, false), fitting(1.0));
  REQUIRE(l.views.size() == 1);
  CHECK(l.views[0].viewport.x == 0);
  CHECK(l.views[0].viewport.y == 0);
  CHECK(l.views[0].viewport.width == 640);
  CHECK(l.views[0].viewport.height == 480);
  CHECK(l.labels.empty());
  CHECK_FALSE(l.overlapping);
}

TEST_CASE("two views go side by side for compact content and stacked for a long bar", "[layout]") {
  const FrameLayout compact = arrangeFrame(panelsFor(2, 1280, 720, false, false), fitting(1.0));
  CHECK(compact.columns == 2);
  CHECK(compact.rows == 1);
  CHECK_FALSE(compact.stacked);
  const FrameLayout bar = arrangeFrame(panelsFor(2, 1280, 720, false, false), fitting(6.0));
  CHECK(bar.columns == 1);
  CHECK(bar.rows == 2);
  CHECK(bar.stacked);
  REQUIRE(bar.views.size() == 2);
  CHECK(bar.views[0].viewport.y < bar.views[1].viewport.y);
}

TEST_CASE("four views of compact content take a 2 x 2 grid, three a row or a grid", "[layout]") {
  const FrameLayout four = arrangeFrame(panelsFor(4, 1280, 800, false, false), fitting(1.0));
  CHECK(four.columns == 2);
  CHECK(four.rows == 2);
  const FrameLayout threeWide = arrangeFrame(panelsFor(3, 1800, 500, false, false), fitting(1.0));
  CHECK(threeWide.columns == 3);
  const FrameLayout threeTall = arrangeFrame(panelsFor(3, 500, 1800, false, false), fitting(1.0));
  CHECK(threeTall.rows == 3);
}

TEST_CASE("views and panels never overlap and stay in the frame", "[layout]") {
  for (int views = 1; views <= 4; ++views)
    for (int width : {320, 640, 1280, 1920})
      for (int height : {240, 480, 800})
        for (double aspect : {0.3, 1.0, 4.0})
          for (bool legend : {false, true})
            for (bool histogram : {false, true}) {
              INFO(views << " views, " << width << "x" << height << ", aspect " << aspect
                         << ", legend " << legend << ", histogram " << histogram);
              const FrameLayout l =
                  arrangeFrame(panelsFor(views, width, height, legend, histogram), fitting(aspect));
              REQUIRE(int(l.views.size()) == views);
              CHECK(int(l.labels.size()) == (views > 1 ? views : 0));
              for (std::size_t a = 0; a < l.views.size(); ++a) {
                const Viewport& va = l.views[a].viewport;
                CHECK(inside(va, width, height));
                for (std::size_t b = a + 1; b < l.views.size(); ++b)
                  CHECK_FALSE(overlaps(va, l.views[b].viewport));
                if (l.overlapping) continue;
                CHECK(va.width >= 24);
                CHECK(va.height >= 24);
                CHECK_FALSE(overlaps(va, l.legend));
                CHECK_FALSE(overlaps(va, l.histogram));
                for (const Viewport& label : l.labels) CHECK_FALSE(overlaps(va, label));
              }
              if (!l.overlapping) {
                CHECK((l.legend.width > 0) == legend);
                CHECK((l.histogram.width > 0) == histogram);
                if (legend) CHECK(inside(l.legend, width, height));
                if (histogram) CHECK(inside(l.histogram, width, height));
                CHECK_FALSE(overlaps(l.legend, l.histogram));
              }
            }
}

TEST_CASE("a frame too small for margins puts the panels over column views", "[layout]") {
  const FrameLayout l = arrangeFrame(panelsFor(3, 90, 60, true, true), fitting(1.0));
  CHECK(l.overlapping);
  REQUIRE(l.views.size() == 3);
  CHECK(l.views[0].viewport.width + l.views[1].viewport.width + l.views[2].viewport.width == 90);
}
