// 3D cage edits: each keeps the cage closed, 2-manifold, oriented and free of new
// self-intersections, maps the deformed cage and the exit faces, and refuses what would break it.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/geometry/cage_3d_edits.h"
#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/cage_validation.h"
#include "core/geometry/closed_surface.h"
#include "core/geometry/procedural_shapes.h"
#include "support/cage_family.h"
#include "support/error_message.h"

using namespace gc;

namespace {

/// Closed, consistently and outward oriented, valid, and not intersecting itself.
void requireSoundCage(const Cage3& cage) {
  Cage3 copy = cage;
  std::vector<std::string> warnings;
  std::vector<int> flipped;
  REQUIRE_NOTHROW(flipped = validateCage(copy, "edited", warnings));
  CHECK(flipped.empty());
  CHECK(warnings.empty());
  CHECK(isClosedOrientedSurface(cage.faces, cage.numVertices()));
  CHECK(signedVolume(cage.vertices, cage.faces) > 0);
  CHECK(findSelfIntersections(cage).count == 0);
}

Cage3 scaled(Cage3 c, double s, const glm::dvec3& shift) {
  for (auto& v : c.vertices) v = s * v + shift;
  return c;
}

}  // namespace

TEST_CASE("splitting an edge adds a vertex at its midpoint in both cages",
          "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  // Edge 0-3 is the diagonal of the bottom, between faces 0 (0, 2, 3) and 1 (0, 3, 1).
  const Cage3Edit e = splitEdge(cube, 0, 3);
  requireSoundCage(e.cage);
  CHECK(e.cage.numVertices() == 9);
  CHECK(e.cage.numFaces() == 14);
  CHECK(e.cage.vertices[8] == glm::dvec3(0.5, 0.5, 0.0));
  CHECK(e.focus == std::vector<int>{8});
  CHECK(e.changedFaces == std::vector<int>{0, 1, 12, 13});
  CHECK(signedVolume(e.cage.vertices, e.cage.faces) == Approx(1.0));
  // The other faces keep their numbers and vertices.
  for (int j = 2; j < 12; ++j) CHECK(e.cage.faces[std::size_t(j)] == cube.faces[std::size_t(j)]);
  // The deformed cage: the midpoint of its own edge.
  const Cage3 deformed = scaled(cube, 2.0, {1, 0, 0});
  const Cage3 d = applyCage3Edit(e, deformed);
  CHECK(d.faces == e.cage.faces);
  CHECK(d.vertices[8] == glm::dvec3(2.0, 1.0, 0.0));
  for (int i = 0; i < 8; ++i)
    CHECK(d.vertices[std::size_t(i)] == deformed.vertices[std::size_t(i)]);
  // Exit faces: both halves of a split exit face.
  CHECK(mapExitFaces(e, {0, 5}) == std::vector<int>{0, 5, 13});  // face 0 is (0, 2, 3): 3 -> 0
  CHECK_THAT(e.description, Catch::Contains("split edge 0-3"));
}

TEST_CASE("splitting an edge at a given point keeps its offset in the deformed cage",
          "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  // Slightly outward below the bottom diagonal, a quarter along it.
  const Cage3Edit e = splitEdge(cube, 0, 3, glm::dvec3(0.25, 0.25, -0.1));
  requireSoundCage(e.cage);
  CHECK(e.cage.vertices[8] == glm::dvec3(0.25, 0.25, -0.1));
  const Cage3 deformed = scaled(cube, 2.0, {0, 0, 0});
  CHECK(applyCage3Edit(e, deformed).vertices[8].x == Approx(0.5));
  CHECK(applyCage3Edit(e, deformed).vertices[8].z == Approx(-0.1));
  // Pushed through the top: refused.
  CHECK_THAT(test::invalidInputMessage([&] { splitEdge(cube, 0, 3, glm::dvec3(0.5, 0.5, 1.5)); }),
             Catch::Contains("intersect itself"));
  // Beyond the edge's end, in the bottom's plane: the halves fold onto each other.
  CHECK_THAT(test::invalidInputMessage([&] { splitEdge(cube, 0, 3, glm::dvec3(1.5, 1.5, 0)); }),
             Catch::Contains("cannot be split"));
  // Not an edge, not a vertex, not finite.
  CHECK_THAT(test::invalidInputMessage([&] { splitEdge(cube, 0, 7); }),
             Catch::Contains("not joined by an edge"));
  CHECK_THAT(test::invalidInputMessage([&] { splitEdge(cube, 0, 99); }),
             Catch::Contains("no vertex 99"));
  CHECK_THAT(test::invalidInputMessage([&] { splitEdge(cube, 0, 3, glm::dvec3(std::nan(""))); }),
             Catch::Contains("not finite"));
}

TEST_CASE("splitting a face adds a vertex at its centroid", "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  const Cage3Edit e = splitFace(cube, 2);  // (4, 5, 7) on the top
  requireSoundCage(e.cage);
  CHECK(e.cage.numFaces() == 14);
  CHECK(e.cage.vertices[8].x == Approx(2.0 / 3.0));
  CHECK(e.cage.vertices[8].y == Approx(1.0 / 3.0));
  CHECK(e.cage.vertices[8].z == Approx(1.0));
  CHECK(e.changedFaces == std::vector<int>{2, 12, 13});
  CHECK(mapExitFaces(e, {2}) == std::vector<int>{2, 12, 13});
  const Cage3 deformed = scaled(cube, 3.0, {0, 0, 0});
  CHECK(applyCage3Edit(e, deformed).vertices[8].x == Approx(2.0));
  CHECK(applyCage3Edit(e, deformed).vertices[8].z == Approx(3.0));
  // At a point above the face: a small tent, the deformed vertex the same height above its face.
  const Cage3Edit tent = splitFace(cube, 2, glm::dvec3(0.6, 0.3, 1.2));
  requireSoundCage(tent.cage);
  const glm::dvec3 dv = applyCage3Edit(tent, deformed).vertices[8];
  CHECK(dv.x == Approx(1.8));
  CHECK(dv.y == Approx(0.9));
  CHECK(dv.z == Approx(3.2));
  // Through the bottom: refused; a face that does not exist too.
  CHECK_THAT(test::invalidInputMessage([&] { splitFace(cube, 2, glm::dvec3(0.6, 0.3, -0.5)); }),
             Catch::Contains("intersect itself"));
  CHECK_THAT(test::invalidInputMessage([&] { splitFace(cube, 12); }),
             Catch::Contains("no face 12"));
}

TEST_CASE("collapsing an edge joins its ends when the link condition holds",
          "[geometry][cage-edits-3d]") {
  const Cage3 sphere = makeUvSphereCage(4, 6, {1.0, 1.0, 1.0});
  // Vertices 1 and 2 are neighbours on the first ring.
  REQUIRE(hasCageEdge(sphere, 1, 2));
  const Cage3Edit e = collapseEdge(sphere, 2, 1);
  requireSoundCage(e.cage);
  CHECK(e.cage.numVertices() == sphere.numVertices() - 1);
  CHECK(e.cage.numFaces() == sphere.numFaces() - 2);
  CHECK(e.focus == std::vector<int>{1});
  const glm::dvec3 mid = 0.5 * (sphere.vertices[1] + sphere.vertices[2]);
  CHECK(glm::length(e.cage.vertices[1] - mid) < 1e-15);
  // Later vertices moved down by one.
  CHECK(e.cage.vertices[2] == sphere.vertices[3]);
  const Cage3 deformed = scaled(sphere, 2.0, {0, 0, 1});
  const Cage3 d = applyCage3Edit(e, deformed);
  CHECK(glm::length(d.vertices[1] - (2.0 * mid + glm::dvec3(0, 0, 1))) < 1e-14);
  CHECK(d.vertices.back() == deformed.vertices.back());
  // To a given point: one end.
  const Cage3Edit toEnd = collapseEdge(sphere, 1, 2, sphere.vertices[2]);
  requireSoundCage(toEnd.cage);
  CHECK(toEnd.cage.vertices[1] == sphere.vertices[2]);
}

TEST_CASE("collapses that would pinch, flatten or cross the cage are refused",
          "[geometry][cage-edits-3d]") {
  // A split face's corners a, b share its new vertex and the face's third corner.
  const Cage3 cube = test::cubeCage();
  const Cage3Edit split = splitFace(cube, 2);  // (4, 5, 7) with 8 in it
  CHECK_THAT(test::invalidInputMessage([&] { collapseEdge(split.cage, 4, 5); }),
             Catch::Contains("share the neighbour 7"));
  CHECK_THAT(test::invalidInputMessage([&] { collapseEdge(test::tetrahedronCage(), 0, 1); }),
             Catch::Contains("tetrahedron"));
  // Collapsed to a point above the top: its faces from the bottom corners cross the top.
  CHECK_THAT(
      test::invalidInputMessage([&] { collapseEdge(cube, 0, 3, glm::dvec3(0.5, 0.5, 1.2)); }),
      Catch::Contains("intersect itself"));
  CHECK_THAT(test::invalidInputMessage([&] { collapseEdge(cube, 0, 7); }),
             Catch::Contains("not joined"));
}

TEST_CASE("deleting a vertex fills its hole with the flattest triangles",
          "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  // The split face's new vertex: the hole is the face again.
  const Cage3Edit split = splitFace(cube, 2);
  const Cage3Edit back = deleteVertex(split.cage, 8);
  requireSoundCage(back.cage);
  CHECK(back.cage.numVertices() == 8);
  CHECK(back.cage.numFaces() == 12);
  CHECK(back.cage.vertices == cube.vertices);
  CHECK(findCageFace(back.cage, 4, 5, 7) >= 0);
  // A corner of the cube (6 neighbours): cut off by 4 faces.
  const Cage3Edit corner = deleteVertex(cube, 7);
  requireSoundCage(corner.cage);
  CHECK(corner.cage.numVertices() == 7);
  CHECK(corner.cage.numFaces() == 10);
  CHECK(corner.changedFaces.size() == 4);
  CHECK(signedVolume(corner.cage.vertices, corner.cage.faces) == Approx(5.0 / 6.0));
  const Cage3 d = applyCage3Edit(corner, scaled(cube, 2.0, {0, 0, 0}));
  CHECK(d.vertices.size() == 7);
  CHECK(d.vertices[6] == glm::dvec3(0, 2, 2));
  // The fill faces are exit faces only when every face of the fan was.
  std::vector<int> fan;
  for (std::size_t j = 0; j < cube.numFaces(); ++j)
    for (const int v : cube.faces[j])
      if (v == 7) fan.push_back(int(j));
  CHECK(mapExitFaces(corner, fan).size() == 4);
  CHECK(mapExitFaces(corner, {fan[0]}).empty());
  // A tetrahedron has no vertex to spare.
  CHECK_THAT(test::invalidInputMessage([&] { deleteVertex(test::tetrahedronCage(), 2); }),
             Catch::Contains("tetrahedron"));
  CHECK_THAT(test::invalidInputMessage([&] { deleteVertex(cube, 8); }),
             Catch::Contains("no vertex 8"));
}

TEST_CASE("flipping an edge swaps the diagonal of its two faces", "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  // The top's diagonal 4-7 between faces 2 (4, 5, 7) and 3 (4, 7, 6).
  const Cage3Edit e = flipEdge(cube, 4, 7);
  requireSoundCage(e.cage);
  CHECK(hasCageEdge(e.cage, 5, 6));
  CHECK_FALSE(hasCageEdge(e.cage, 4, 7));
  CHECK(e.changedFaces == std::vector<int>{2, 3});
  CHECK(e.cage.vertices == cube.vertices);
  CHECK(applyCage3Edit(e, scaled(cube, 2.0, {0, 0, 0})).vertices[5] == glm::dvec3(2, 0, 2));
  CHECK(mapExitFaces(e, {2}).empty());
  CHECK(mapExitFaces(e, {2, 3}) == std::vector<int>{2, 3});
  // Flipping back restores the edge.
  const Cage3Edit back = flipEdge(e.cage, 5, 6);
  CHECK(hasCageEdge(back.cage, 4, 7));
  // To an edge the cage has: refused.
  CHECK_THAT(test::invalidInputMessage([&] { flipEdge(test::tetrahedronCage(), 0, 1); }),
             Catch::Contains("already"));
  // A flip whose new edge 5-1 (on the L's bottom) runs through vertex 3: zero area.
  const Cage3 l = test::lPrismCage();
  CHECK_THAT(test::invalidInputMessage([&] { flipEdge(l, 3, 0); }), Catch::Contains("zero area"));
}

TEST_CASE("a flip across a reflex corner folds the faces and is refused",
          "[geometry][cage-edits-3d]") {
  // The cube with its top corner 4 pulled in to (0.7, 0.7, 1): the top quad 4, 5, 7, 6 is reflex
  // at 4, so its other diagonal 5-6 runs outside it.
  Cage3 dented = test::cubeCage();
  dented.vertices[4] = {0.7, 0.7, 1.0};
  REQUIRE(findSelfIntersections(dented).count == 0);
  CHECK_THAT(test::invalidInputMessage([&] { flipEdge(dented, 4, 7); }),
             Catch::Contains("intersect itself"));
}

TEST_CASE("intersections the cage had already do not refuse an edit", "[geometry][cage-edits-3d]") {
  // Two overlapping cubes; face 2 of the first (the top, (4, 5, 7)) crosses the second.
  Cage3 overlap = test::cubeCage();
  const Cage3 second = scaled(test::cubeCage(), 1.0, {0.5, 0.5, 0.5});
  for (const auto& v : second.vertices) overlap.vertices.push_back(v);
  for (const auto& f : second.faces) overlap.faces.push_back({f[0] + 8, f[1] + 8, f[2] + 8});
  const SelfIntersections before = findSelfIntersections(overlap);
  REQUIRE(before.any());
  // Splitting the crossing top face keeps its crossings: allowed.
  const Cage3Edit e = splitFace(overlap, 2);
  CHECK(findSelfIntersections(e.cage).any());
  // A new crossing is still refused: the first cube's bottom split at a point through its top.
  CHECK_THAT(test::invalidInputMessage([&] { splitFace(overlap, 0, glm::dvec3(0.3, 0.6, 1.2)); }),
             Catch::Contains("intersect itself"));
}

TEST_CASE("edits refuse a cage of the wrong size and find faces and edges",
          "[geometry][cage-edits-3d]") {
  const Cage3 cube = test::cubeCage();
  const Cage3Edit e = splitEdge(cube, 0, 3);
  CHECK_THAT(test::invalidInputMessage([&] { applyCage3Edit(e, test::tetrahedronCage()); }),
             Catch::Contains("8 vertices, not 4"));
  CHECK(findCageFace(cube, 7, 4, 5) == 2);
  CHECK(findCageFace(cube, 0, 1, 7) == -1);
  CHECK(hasCageEdge(cube, 3, 0));
  CHECK_FALSE(hasCageEdge(cube, 0, 7));
  CHECK_FALSE(hasCageEdge(cube, 2, 2));
}

// Not run by default: `core_tests "[.cage-edits-3d-bench]"` prints the time of each edit on a
// sphere of 10,224 faces (the checks of the result included).
TEST_CASE("3D cage edits: time", "[.cage-edits-3d-bench]") {
  const Cage3 sphere = makeUvSphereCage(71, 72, {1.0, 0.8, 1.2});
  const int a = 1 + 30 * 72, b = a + 1;  // neighbours on ring 31
  REQUIRE(hasCageEdge(sphere, a, b));
  const auto time = [](const char* name, const auto& edit) {
    const auto t0 = std::chrono::steady_clock::now();
    const Cage3Edit e = edit();
    const double ms =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3;
    std::printf("%s: %.2f ms (%zu faces)\n", name, ms, e.cage.numFaces());
  };
  time("split edge", [&] { return splitEdge(sphere, a, b); });
  time("split face", [&] { return splitFace(sphere, 5000); });
  time("collapse edge", [&] { return collapseEdge(sphere, a, b); });
  time("delete vertex", [&] { return deleteVertex(sphere, a); });
  time("flip edge", [&] { return flipEdge(sphere, a, b); });
}
