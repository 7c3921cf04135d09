// The view's highlight of intersecting cage faces: the same faces as a whole check after every
// drag step, found again only for the faces at the moved vertices.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <random>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/procedural_shapes.h"
#include "ui/cage_intersection_highlight.h"

using namespace gc;
using Update = CageIntersectionHighlight::Update;

namespace {

Cage3 cube() {
  Cage3 c;
  c.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  c.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return c;
}

/// The faces in the pairs of a whole check.
template <int D>
std::vector<int> facesOfWholeCheck(const Cage<D>& cage) {
  std::vector<int> out;
  for (const auto& [a, b] : findSelfIntersections(cage, 1u << 20).pairs) {
    out.push_back(a);
    out.push_back(b);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

TEST_CASE("the highlight follows a vertex pushed through the cage and back", "[ui][highlight]") {
  CageIntersectionHighlight h;
  Cage3 c = cube();
  CHECK(h.update(c).empty());
  CHECK(h.lastUpdate() == Update::Full);
  CHECK(h.update(c).empty());
  CHECK(h.lastUpdate() == Update::Unchanged);
  // Vertex 7 through the bottom.
  c.vertices[7] = {0.3, 0.4, -0.5};
  const std::vector<int> through = h.update(c);
  CHECK(h.lastUpdate() == Update::Moved);
  CHECK_FALSE(through.empty());
  CHECK(through == facesOfWholeCheck(c));
  CHECK(std::binary_search(through.begin(), through.end(), 0));  // the bottom is crossed
  // Back: nothing.
  c.vertices[7] = {1, 1, 1};
  CHECK(h.update(c).empty());
  CHECK(h.lastUpdate() == Update::Moved);
  // Other faces: a whole check.
  std::swap(c.faces[0], c.faces[1]);
  CHECK(h.update(c).empty());
  CHECK(h.lastUpdate() == Update::Full);
  // Every vertex moved: a whole check.
  for (auto& v : c.vertices) v *= 2.0;
  h.update(c);
  CHECK(h.lastUpdate() == Update::Full);
}

TEST_CASE("the highlight equals a whole check at every step of random drags", "[ui][highlight]") {
  Cage3 sphere = makeUvSphereCage(8, 12, {1.0, 0.8, 1.2});
  CageIntersectionHighlight h;
  std::mt19937 random(12);
  std::uniform_int_distribution<int> vertex(0, int(sphere.numVertices()) - 1);
  std::uniform_real_distribution<double> step(-0.6, 0.6);
  int moved = 0, nonEmpty = 0;
  for (int k = 0; k < 60; ++k) {
    const int v = vertex(random);
    for (int d = 0; d < 3; ++d) sphere.vertices[std::size_t(v)][d] += step(random);
    const std::vector<int> faces = h.update(sphere);
    INFO("step " << k);
    CHECK(faces == facesOfWholeCheck(sphere));
    moved += h.lastUpdate() == Update::Moved ? 1 : 0;
    nonEmpty += faces.empty() ? 0 : 1;
  }
  CHECK(moved == 59);    // all but the first
  CHECK(nonEmpty > 10);  // the drags do fold the sphere
}

TEST_CASE("the 2D highlight: a hole vertex pulled out through the outer loop", "[ui][highlight]") {
  Cage2 c;
  c.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
  c.faces = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  CageIntersectionHighlight h;
  CHECK(h.update(c).empty());
  c.vertices[6] = {5, 3};
  CHECK(h.update(c) == std::vector<int>{1, 5, 6});
  CHECK(h.lastUpdate() == Update::Moved);
  // A cage that cannot be checked has none, and the next one is checked whole.
  c.faces[0][1] = 9;
  CHECK(h.update(c).empty());
  c.faces[0][1] = 1;
  CHECK(h.update(c) == std::vector<int>{1, 5, 6});
  CHECK(h.lastUpdate() == Update::Full);
}

// Not run by default: `ui_tests "[.highlight-bench]"` prints the time of a whole check and of a
// drag step (one vertex moved) on spheres of about 5K and 10K faces.
TEST_CASE("the highlight: time of a whole check and of a drag step", "[.highlight-bench]") {
  for (const int n : {50, 72}) {
    Cage3 sphere = makeUvSphereCage(n - 1, n, {1.0, 0.8, 1.2});
    CageIntersectionHighlight h;
    auto t0 = std::chrono::steady_clock::now();
    h.update(sphere);
    const double whole =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double step = 1e9;
    for (int k = 0; k < 20; ++k) {
      sphere.vertices[std::size_t(n * n / 2)].x += 0.001;
      t0 = std::chrono::steady_clock::now();
      h.update(sphere);
      step = std::min(step,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      REQUIRE(h.lastUpdate() == Update::Moved);
    }
    std::printf("sphere of %zu faces: whole check %.2f ms, drag step %.2f ms (best of 20)\n",
                sphere.numFaces(), whole * 1e3, step * 1e3);
  }
}
