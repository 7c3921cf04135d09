// Closed oriented surfaces (the renderer culls their back faces) and their signed volume.
#include <catch2/catch.hpp>

#include "core/geometry/closed_surface.h"
#include "core/geometry/procedural_shapes.h"

using namespace gc;

namespace {

using Triangles = std::vector<std::array<int, 3>>;

// A unit cube's corners and its twelve triangles, counter-clockwise seen from outside.
const std::vector<glm::dvec3> kCorners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const Triangles kCube = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                         {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};

}  // namespace

TEST_CASE("a closed oriented cube is recognised and encloses volume 1", "[geometry][closed]") {
  CHECK(isClosedOrientedSurface(kCube, kCorners.size()));
  CHECK(signedVolume(kCorners, kCube) == Approx(1.0).margin(1e-15));
}

TEST_CASE("the cube turned inside out is closed and oriented with a negative volume",
          "[geometry][closed]") {
  Triangles inverted = kCube;
  for (auto& t : inverted) std::swap(t[1], t[2]);
  CHECK(isClosedOrientedSurface(inverted, kCorners.size()));
  CHECK(signedVolume(kCorners, inverted) == Approx(-1.0).margin(1e-15));
}

TEST_CASE("open, inconsistently wound, non-manifold and degenerate meshes are not closed surfaces",
          "[geometry][closed]") {
  SECTION("a missing triangle leaves a hole") {
    Triangles open(kCube.begin(), kCube.end() - 1);
    CHECK_FALSE(isClosedOrientedSurface(open, kCorners.size()));
  }
  SECTION("one triangle wound the other way") {
    Triangles flipped = kCube;
    std::swap(flipped[3][1], flipped[3][2]);
    CHECK_FALSE(isClosedOrientedSurface(flipped, kCorners.size()));
  }
  SECTION("a triangle twice: an edge with three faces") {
    Triangles doubled = kCube;
    doubled.push_back(kCube[0]);
    CHECK_FALSE(isClosedOrientedSurface(doubled, kCorners.size()));
  }
  SECTION("a degenerate triangle") {
    Triangles degenerate = kCube;
    degenerate.push_back({1, 1, 2});
    CHECK_FALSE(isClosedOrientedSurface(degenerate, kCorners.size()));
  }
  SECTION("no triangles") {
    CHECK_FALSE(isClosedOrientedSurface({}, 0));
  }
}

TEST_CASE("a UV sphere cage is a closed oriented surface facing out", "[geometry][closed]") {
  const Cage3 sphere = makeUvSphereCage(12, 24, {1.0, 1.0, 1.0});
  Triangles faces(sphere.faces.begin(), sphere.faces.end());
  CHECK(isClosedOrientedSurface(faces, sphere.numVertices()));
  // Inscribed polyhedron: a little under 4/3 pi.
  const double v = signedVolume(sphere.vertices, faces);
  CHECK(v > 0.9 * 4.18879);
  CHECK(v < 4.18879);
}
