// Pictures clipped to their cages: the clipped model covers exactly the picture inside the cage
// (holes and several loops included), its boundary lies on the cage's edges or the picture's
// border, and its texture coordinates are the picture's own at every vertex, also for a picture
// placed in other units than its pixels.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/geometry/winding_number.h"
#include "core/scene/picture_clip.h"
#include "core/scene/scene_models.h"
#include "core/util/errors.h"
#include "support/model_area.h"

using namespace gc;

namespace {

/// A picture of w x h pixels as a model (all opaque).
SceneModel picture(int w, int h) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.assign(std::size_t(w) * h * 4, 255);
  return makeImageModel(std::make_shared<const Image>(std::move(im)));
}

Cage2 loops(const std::vector<std::vector<glm::dvec2>>& rings) {
  Cage2 c;
  for (const auto& ring : rings) {
    const int base = int(c.vertices.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      c.vertices.push_back(ring[i]);
      c.faces.push_back({base + int(i), base + int((i + 1) % ring.size())});
    }
  }
  return c;
}

/// Whether p lies on one of the cage's edges or on the picture's border.
bool onBoundary(const glm::dvec2& p, const Cage2& cage, double w, double h) {
  const double eps = 1e-9 * std::max(w, h);
  if (std::abs(p.x) < eps || std::abs(p.y) < eps || std::abs(p.x - w) < eps ||
      std::abs(p.y - h) < eps)
    return true;
  for (const auto& f : cage.faces) {
    const glm::dvec2 a = cage.vertices[std::size_t(f[0])], b = cage.vertices[std::size_t(f[1])];
    const glm::dvec2 d = b - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    if (glm::length(a + t * d - p) < eps) return true;
  }
  return false;
}

void checkClip(const SceneModel& grid, const Cage2& cage, double expectedArea, int w, int h) {
  const SceneModel clipped = clipModelToCage(grid, cage);
  CHECK(clipped.clippedToCage);
  CHECK(clipped.texture == grid.texture);
  CHECK(test::modelArea(clipped) == Approx(expectedArea).epsilon(1e-12));
  REQUIRE(clipped.texcoords.size() == clipped.positions.size());
  for (std::size_t i = 0; i < clipped.positions.size(); ++i) {
    const glm::dvec3 p = clipped.positions[i];
    CHECK(clipped.texcoords[i].x == Approx(p.x / w).margin(1e-6));
    CHECK(clipped.texcoords[i].y == Approx(1.0 - p.y / h).margin(1e-6));
  }
  // Every triangle is counter-clockwise and inside the cage; every boundary edge lies on the cage
  // or on the picture's border.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : clipped.triangles) {
    const glm::dvec2 a(clipped.positions[std::size_t(t[0])]), b(clipped.positions[std::size_t(t[1])]),
        c(clipped.positions[std::size_t(t[2])]);
    CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0);
    CHECK(windingNumber(cage, (a + b + c) / 3.0) == Approx(1.0).margin(1e-9));
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3];
      ++uses[{std::min(i, j), std::max(i, j)}];
    }
  }
  for (const auto& [edge, n] : uses) {
    if (n != 1) continue;
    const glm::dvec2 a(clipped.positions[std::size_t(edge.first)]);
    const glm::dvec2 b(clipped.positions[std::size_t(edge.second)]);
    CHECK(onBoundary(a, cage, w, h));
    CHECK(onBoundary(b, cage, w, h));
    CHECK(onBoundary(0.5 * (a + b), cage, w, h));
  }
}

}  // namespace

TEST_CASE("a picture clipped to a cage inside it covers the cage's polygon exactly",
          "[scene][clip]") {
  const SceneModel grid = picture(200, 100);
  // An L wholly inside the picture: its foot 60 x 50 and its upright 30 x 30.
  const Cage2 l = loops({{{20, 10}, {80, 10}, {80, 60}, {50, 60}, {50, 90}, {20, 90}}});
  const double lArea = 60.0 * 50 + 30.0 * 30;
  checkClip(grid, l, lArea, 200, 100);
}

TEST_CASE("a cage reaching beyond the picture keeps only the picture inside it", "[scene][clip]") {
  const SceneModel grid = picture(200, 100);
  // A diamond centred on the picture's left edge: half of it (area 2 * 40 * 40 / 2) lies inside.
  const Cage2 diamond = loops({{{0, 10}, {40, 50}, {0, 90}, {-40, 50}}});
  checkClip(grid, diamond, 40.0 * 40.0, 200, 100);
}

TEST_CASE("holes and several loops are clipped out and kept apart", "[scene][clip]") {
  const SceneModel grid = picture(200, 100);
  // A square ring (outer counter-clockwise, hole clockwise) and a second square.
  const Cage2 cage = loops({{{10, 10}, {90, 10}, {90, 90}, {10, 90}},
                            {{30, 30}, {30, 70}, {70, 70}, {70, 30}},
                            {{120, 20}, {180, 20}, {180, 80}, {120, 80}}});
  checkClip(grid, cage, 80.0 * 80 - 40.0 * 40 + 60.0 * 60, 200, 100);
}

TEST_CASE("a cage that misses the picture is refused", "[scene][clip]") {
  const SceneModel grid = picture(200, 100);
  const Cage2 far = loops({{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}});
  // A cage in other units overlaps only a corner cell's quarter pixel: still a model.
  CHECK(test::modelArea(clipModelToCage(grid, far)) == Approx(0.25));
  const Cage2 away = loops({{{300, 300}, {310, 300}, {310, 310}}});
  CHECK_THROWS_AS(clipModelToCage(grid, away), InvalidInput);
}

TEST_CASE("a picture placed in a cage's units is clipped there, its texture still its pixels",
          "[scene][clip]") {
  Image im;
  im.width = 200;
  im.height = 100;
  im.rgba.assign(std::size_t(200) * 100 * 4, 255);
  const auto image = std::make_shared<const Image>(std::move(im));
  // The picture at 1/100 unit a pixel, its corner at (-1, -0.5): it covers [-1, 1] x [-0.5, 0.5].
  const Similarity2 placement{0.01, {-1.0, -0.5}};
  const SceneModel grid = makeImageModel(image, placement);
  CHECK(grid.placement == placement);
  CHECK(isImageGrid(grid));
  CHECK(isPictureModel(grid));
  CHECK(test::modelArea(grid) == Approx(2.0 * 1.0));
  // An L in those units, inside the picture, and a diamond over its left edge (half of it out).
  const Cage2 l =
      loops({{{-0.8, -0.4}, {-0.2, -0.4}, {-0.2, 0.1}, {-0.5, 0.1}, {-0.5, 0.4}, {-0.8, 0.4}}});
  const Cage2 diamond = loops({{{-1.0, -0.4}, {-0.6, 0.0}, {-1.0, 0.4}, {-1.4, 0.0}}});
  const std::vector<std::pair<Cage2, double>> cases = {{l, 0.6 * 0.5 + 0.3 * 0.3}, {diamond, 0.16}};
  for (const auto& c : cases) {
    const Cage2& cage = c.first;
    const double area = c.second;
    const SceneModel clipped = clipModelToCage(grid, cage);
    CHECK(clipped.clippedToCage);
    CHECK(clipped.placement == placement);
    CHECK(isPictureModel(clipped));
    CHECK(test::modelArea(clipped) == Approx(area).epsilon(1e-12));
    REQUIRE(clipped.texcoords.size() == clipped.positions.size());
    // The texture coordinates are those of the pixel under each vertex.
    for (std::size_t i = 0; i < clipped.positions.size(); ++i) {
      const glm::dvec2 pixel = placement.inverse().apply(glm::dvec2(clipped.positions[i]));
      CHECK(clipped.texcoords[i].x == Approx(pixel.x / 200.0).margin(1e-6));
      CHECK(clipped.texcoords[i].y == Approx(1.0 - pixel.y / 100.0).margin(1e-6));
    }
    // Every boundary edge lies on the cage or on the placed picture's border.
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : clipped.triangles) {
      const glm::dvec2 a(clipped.positions[std::size_t(t[0])]),
          b(clipped.positions[std::size_t(t[1])]), c(clipped.positions[std::size_t(t[2])]);
      CHECK(windingNumber(cage, (a + b + c) / 3.0) == Approx(1.0).margin(1e-9));
      for (int k = 0; k < 3; ++k)
        ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    }
    Cage2 inPixels = cage;
    for (auto& v : inPixels.vertices) v = placement.inverse().apply(v);
    auto onEdge = [&](const glm::dvec2& world) {
      return onBoundary(placement.inverse().apply(world), inPixels, 200, 100);
    };
    for (const auto& [edge, n] : uses) {
      if (n != 1) continue;
      const glm::dvec2 a(clipped.positions[std::size_t(edge.first)]);
      const glm::dvec2 b(clipped.positions[std::size_t(edge.second)]);
      CHECK(onEdge(a));
      CHECK(onEdge(b));
      CHECK(onEdge(0.5 * (a + b)));
    }
  }
  // The same clip as the picture in pixels with the cage brought there (Fit cage to picture's
  // overlap), scaled: the areas agree by the square of the scale.
  Cage2 lInPixels = l;
  for (auto& v : lInPixels.vertices) v = placement.inverse().apply(v);
  CHECK(test::modelArea(clipModelToCage(makeImageModel(image), lInPixels)) * 1e-4 ==
        Approx(test::modelArea(clipModelToCage(grid, l))).epsilon(1e-12));
}
