// Pixel regions under generated picture cages: growth by the margin against a brute-force
// distance, corner contacts, small holes, boundary loops and their orientation.
#include <catch2/catch.hpp>
#include <random>

#include "core/cagegen/pixel_region.h"

using namespace gc;

namespace {

PictureShape shapeOf(int w, int h, const std::vector<glm::ivec2>& pixels) {
  PictureShape s;
  s.width = w;
  s.height = h;
  s.mask.assign(std::size_t(w) * h, 0);
  for (const auto& p : pixels) s.mask[std::size_t(p.y) * w + p.x] = 1;
  s.pixelCount = pixels.size();
  return s;
}

double twiceSignedArea(const std::vector<glm::ivec2>& loop) {
  double a = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const glm::ivec2 p = loop[k], q = loop[(k + 1) % loop.size()];
    a += double(p.x) * q.y - double(q.x) * p.y;
  }
  return a;
}

}  // namespace

TEST_CASE("pixel region: growth matches brute-force centre distances", "[core][picture-cage]") {
  std::mt19937 rng(5);
  std::bernoulli_distribution on(0.03);
  for (double margin : {1.0, 1.4, 2.7, 5.0}) {
    const int w = 31, h = 23;
    std::vector<glm::ivec2> pixels;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (on(rng)) pixels.push_back({x, y});
    const PictureShape shape = shapeOf(w, h, pixels);
    const PixelRegion region = grownShape(shape, margin);
    INFO("margin " << margin);
    CHECK(region.pad == int(std::floor(margin + 0.5)) + 2);
    CHECK(region.width == w + 2 * region.pad);
    std::size_t wrong = 0;
    for (int r = 0; r < region.height; ++r)
      for (int i = 0; i < region.width; ++i) {
        bool expected = false;
        for (const auto& p : pixels) {
          const int ci = p.x + region.pad, cr = region.pad + h - 1 - p.y;
          const double d2 = double(i - ci) * (i - ci) + double(r - cr) * (r - cr);
          if (d2 <= (margin + 0.5) * (margin + 0.5)) expected = true;
        }
        if (region.at(i, r) != expected) ++wrong;
        // The outermost ring stays empty.
        if (i == 0 || r == 0 || i == region.width - 1 || r == region.height - 1)
          CHECK_FALSE(region.at(i, r));
      }
    CHECK(wrong == 0);
  }
}

TEST_CASE("pixel region: one pixel grown by 2 is the disc of 21 cells", "[core][picture-cage]") {
  const PixelRegion region = grownShape(shapeOf(1, 1, {{0, 0}}), 2.0);
  CHECK(region.count() == 21);
  const PixelRegion one = grownShape(shapeOf(1, 1, {{0, 0}}), 1.0);
  CHECK(one.count() == 9);  // the pixel and its 8 neighbours
}

TEST_CASE("pixel region: corner contacts are resolved, loops are oriented", "[core][picture-cage]") {
  // Two pixels touching at a corner, on a grid padded by 1.
  PixelRegion region = shapeRegion(shapeOf(2, 2, {{0, 0}, {1, 1}}), 1);
  CHECK_THROWS_AS(regionBoundaryLoops(region), std::logic_error);
  CHECK(resolveCornerContacts(region) == 1);
  CHECK(region.count() == 3);
  const auto loops = regionBoundaryLoops(region);
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].size() == 6);  // an L of three cells
  CHECK(twiceSignedArea(loops[0]) == 2.0 * 3);

  // A ring of 8 pixels around a hole of one: outer counter-clockwise, hole clockwise.
  std::vector<glm::ivec2> ring;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (x != 1 || y != 1) ring.push_back({x, y});
  PixelRegion r2 = shapeRegion(shapeOf(3, 3, ring), 1);
  auto loops2 = regionBoundaryLoops(r2);
  REQUIRE(loops2.size() == 2);
  CHECK(twiceSignedArea(loops2[0]) == 2.0 * 9);
  CHECK(twiceSignedArea(loops2[1]) == -2.0 * 1);
  CHECK(loops2[0].size() == 4);
  CHECK(loops2[1].size() == 4);
  // The hole of one pixel is filled below 2 pixels, kept otherwise.
  CHECK(fillSmallHoles(r2, 1) == 0);
  CHECK(fillSmallHoles(r2, 2) == 1);
  CHECK(regionBoundaryLoops(r2).size() == 1);
}

TEST_CASE("pixel region: shape topology counts components and holes", "[core][picture-cage]") {
  // Two diagonal pixels are one 8-connected component; a ring has one hole; an open C none.
  const PictureShape diagonal = shapeOf(3, 3, {{0, 0}, {1, 1}});
  CHECK(shapeTopology(diagonal).components == 1);
  std::vector<glm::ivec2> ring, cee;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      if (x != 1 || y != 1) ring.push_back({x, y});
      if ((x != 1 || y != 1) && (x != 2 || y != 1)) cee.push_back({x, y});
    }
  CHECK(shapeTopology(shapeOf(5, 5, ring)).holes == 1);
  CHECK(shapeTopology(shapeOf(5, 5, cee)).holes == 0);
  CHECK(shapeTopology(shapeOf(5, 5, cee)).components == 1);
}
