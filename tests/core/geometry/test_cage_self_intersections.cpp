// Self-intersections of 2D and 3D cages: pairs known by construction, clean cages, the shared
// real cages known to intersect themselves.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/procedural_shapes.h"
#include "core/io/cage_loading.h"
#include "core/util/errors.h"
#include "support/cage_family.h"
#include "support/error_message.h"

using namespace gc;

namespace {

using Pairs = std::vector<std::pair<int, int>>;

Cage3 merged(const Cage3& a, const Cage3& b) {
  Cage3 out = a;
  const int n = int(a.numVertices());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) out.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  return out;
}

Cage3 translated(Cage3 c, const glm::dvec3& by) {
  for (auto& v : c.vertices) v += by;
  return c;
}

/// Two loose triangles (faces 0 and 1, vertices 0-2 and 3-5).
Cage3 twoTriangles(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  Cage3 c;
  c.vertices = {a[0], a[1], a[2], b[0], b[1], b[2]};
  c.faces = {{0, 1, 2}, {3, 4, 5}};
  return c;
}

/// Triangles (0, 1, 2) and (0, 3, 4), sharing vertex 0.
Cage3 sharingVertex(const std::vector<glm::dvec3>& v) {
  Cage3 c;
  c.vertices = v;
  c.faces = {{0, 1, 2}, {0, 3, 4}};
  return c;
}

/// Triangles (0, 1, 2) and (1, 0, 3), sharing edge 01 (consistently oriented).
Cage3 sharingEdge(const glm::dvec3& third) {
  Cage3 c;
  c.vertices = {{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, third};
  c.faces = {{0, 1, 2}, {1, 0, 3}};
  return c;
}

Cage2 loops(const std::vector<glm::dvec2>& vertices, const std::vector<int>& sizes) {
  Cage2 c;
  c.vertices = vertices;
  test::closeLoops(c, sizes);
  return c;
}

}  // namespace

TEST_CASE("clean closed 3D cages have no self-intersections", "[geometry][self-intersections]") {
  for (const Cage3& cage : {test::tetrahedronCage(), test::cubeCage(), test::lPrismCage(),
                            test::torusCage(), makeUvSphereCage(9, 12, {1.0, 0.7, 1.6})}) {
    const SelfIntersections found = findSelfIntersections(cage);
    CHECK(found.count == 0);
    CHECK(found.pairs.empty());
    CHECK_FALSE(found.any());
  }
  // Two separate cubes, the second touching nothing.
  CHECK(findSelfIntersections(merged(test::cubeCage(), translated(test::cubeCage(), {1.5, 0, 0})))
            .count == 0);
}

TEST_CASE("3D faces without a common vertex: crossing, touching, apart",
          "[geometry][self-intersections]") {
  const std::vector<glm::dvec3> base = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  // Piercing the base triangle.
  CHECK(findSelfIntersections(twoTriangles(base, {{0.5, 0.5, -1}, {0.5, 0.5, 1}, {1.5, 0.2, 0.3}}))
            .pairs == Pairs{{0, 1}});
  // A vertex touching the inside of the base triangle from above.
  CHECK(findSelfIntersections(twoTriangles(base, {{0.5, 0.5, 0}, {0.5, 0.5, 1}, {1, 0.2, 1}}))
            .count == 1);
  // A vertex at the same place as a base vertex (another index).
  CHECK(findSelfIntersections(twoTriangles(base, {{2, 0, 0}, {3, 0, 1}, {3, 1, 1}})).count == 1);
  // Coplanar, overlapping.
  CHECK(
      findSelfIntersections(twoTriangles(base, {{0.5, 0.5, 0}, {3, 0.5, 0}, {0.5, 3, 0}})).count ==
      1);
  // Just above the base triangle: apart.
  CHECK(findSelfIntersections(twoTriangles(base, {{0.5, 0.5, 1e-9}, {0.5, 0.5, 1}, {1, 0.2, 1}}))
            .count == 0);
  // Coplanar and beside it.
  CHECK(findSelfIntersections(twoTriangles(base, {{1.01, 1.01, 0}, {3, 1, 0}, {1, 3, 0}})).count ==
        0);
}

TEST_CASE("3D faces sharing a vertex meet elsewhere only when one reaches into the other",
          "[geometry][self-intersections]") {
  const glm::dvec3 s(0, 0, 0), a(2, 0, 0), b(0, 2, 0);
  // In another plane: only the shared vertex.
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {0, 0, 2}, {-1, -1, 1}})).count == 0);
  // The other face's opposite edge pierces the first.
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {0.5, 0.5, -1}, {0.5, 0.5, 1}})).pairs ==
        Pairs{{0, 1}});
  // The other face passes through the first from s out beyond its opposite edge, which meets it
  // (the other's own opposite edge passes beside the first face, at (2, 2, 0)).
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {3, 1, -1}, {1, 3, 1}})).count == 1);
  // Coplanar wedges overlapping (the second smaller, inside the first's angle).
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {0.5, 0.2, 0}, {0.2, 0.5, 0}})).count == 1);
  // Coplanar wedges overlapping, the second larger and rotated.
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {3, 1, 0}, {1, 3, 0}})).count == 1);
  // Coplanar wedges on opposite sides of s.
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {-2, 0, 0}, {0, -2, 0}})).count == 0);
  // Coplanar, sharing the direction of an edge from s: they overlap along it.
  CHECK(findSelfIntersections(sharingVertex({s, a, b, {1, 0, 0}, {0, -2, 0}})).count == 1);
}

TEST_CASE("3D faces sharing an edge meet elsewhere only when folded flat",
          "[geometry][self-intersections]") {
  // Bent (non-coplanar) neighbours.
  CHECK(findSelfIntersections(sharingEdge({0.5, -1, 0.5})).count == 0);
  // Coplanar on the other side of the edge: a flat quad.
  CHECK(findSelfIntersections(sharingEdge({0.5, -1, 0})).count == 0);
  // Coplanar on the same side: folded flat onto each other.
  CHECK(findSelfIntersections(sharingEdge({0.7, 0.5, 0})).pairs == Pairs{{0, 1}});
  // Nearly folded, but not flat.
  CHECK(findSelfIntersections(sharingEdge({0.7, 0.5, 1e-12})).count == 0);
  // The same triangle twice (back to back).
  Cage3 twice;
  twice.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  twice.faces = {{0, 1, 2}, {0, 2, 1}};
  CHECK(findSelfIntersections(twice).count == 1);
}

TEST_CASE("self-intersecting closed 3D cages report their crossing faces",
          "[geometry][self-intersections]") {
  // Two overlapping cubes: every pair is a face of the first with one of the second.
  const Cage3 overlap = merged(test::cubeCage(), translated(test::cubeCage(), {0.5, 0.5, 0.5}));
  const SelfIntersections all = findSelfIntersections(overlap, 1000);
  REQUIRE(all.count > 0);
  CHECK(all.pairs.size() == all.count);
  CHECK(std::is_sorted(all.pairs.begin(), all.pairs.end()));
  for (const auto& [a, b] : all.pairs) {
    CHECK(a < 12);
    CHECK(b >= 12);
  }
  // The first two of them, and the count of all.
  const SelfIntersections two = findSelfIntersections(overlap, 2);
  CHECK(two.count == all.count);
  CHECK(two.pairs == Pairs(all.pairs.begin(), all.pairs.begin() + 2));
  const SelfIntersections none = findSelfIntersections(overlap, 0);
  CHECK(none.count == all.count);
  CHECK(none.pairs.empty());

  // A vertex of the cube pushed through the opposite face: its faces cross the bottom.
  Cage3 folded = test::cubeCage();
  folded.vertices[7] = {0.3, 0.4, -0.5};
  const SelfIntersections f = findSelfIntersections(folded);
  REQUIRE(f.any());
  // The bottom faces 0 and 1 are crossed; every pair holds one face at vertex 7.
  bool bottom = false;
  for (const auto& [a, b] : f.pairs) {
    bottom = bottom || a <= 1;
    const auto at7 = [&](int j) {
      const auto& t = folded.faces[std::size_t(j)];
      return t[0] == 7 || t[1] == 7 || t[2] == 7;
    };
    CHECK((at7(a) || at7(b)));
  }
  CHECK(bottom);
}

TEST_CASE("degenerate 3D faces are taken as the segments they are",
          "[geometry][self-intersections]") {
  // A zero-area face along the x axis crossing a vertical triangle.
  const SelfIntersections crossing = findSelfIntersections(
      twoTriangles({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{1.5, -1, -1}, {1.5, 1, -1}, {1.5, 0, 1}}));
  CHECK(crossing.count == 1);
  const SelfIntersections apart = findSelfIntersections(
      twoTriangles({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{2.5, -1, -1}, {2.5, 1, -1}, {2.5, 0, 1}}));
  CHECK(apart.count == 0);
  // Sharing vertex 0 (s in the middle of the segment): the segment's far end pierces the other.
  Cage3 c;
  c.vertices = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0.5, -1, -1}, {0.5, 1, -1}, {0.5, 0, 1}};
  c.faces = {{0, 1, 2}, {3, 4, 5}};
  CHECK(findSelfIntersections(c).count == 1);
  c.faces = {{0, 1, 2}, {0, 3, 4}};  // shares 0; (1, 0, 0) and the plane of (0, 3, 4)
  c.vertices[3] = {0.5, -1, 0};
  c.vertices[4] = {0.5, 1, 0};
  CHECK(findSelfIntersections(c).count == 1);  // the segment runs along face (0, 3, 4)
  c.vertices[3] = {0.5, -1, 1};
  c.vertices[4] = {0.5, 1, 1};
  CHECK(findSelfIntersections(c).count == 0);
}

TEST_CASE("bad cages are refused with a message", "[geometry][self-intersections]") {
  Cage3 c = test::cubeCage();
  c.vertices[3].y = std::nan("");
  CHECK(test::invalidInputMessage([&] { findSelfIntersections(c); }).find("vertex 3") !=
        std::string::npos);
  c = test::cubeCage();
  c.faces[5][1] = 8;
  CHECK(test::invalidInputMessage([&] { findSelfIntersections(c); }).find("face 5") !=
        std::string::npos);
  Cage2 d = loops({{0, 0}, {1, 0}, {0, 1}}, {3});
  d.faces[2][0] = -1;
  CHECK(test::invalidInputMessage([&] { findSelfIntersections(d); }).find("edge 2") !=
        std::string::npos);
}

TEST_CASE("2D cages: crossing, touching and overlapping edges", "[geometry][self-intersections]") {
  // Clean: a star polygon, a square with a hole, a straight run through a vertex.
  CHECK(findSelfIntersections(test::starPolygonCage(7, 40)).count == 0);
  CHECK(findSelfIntersections(test::squareWithHoleCage()).count == 0);
  CHECK(findSelfIntersections(loops({{0, 0}, {1, 0}, {2, 0}, {2, 1}}, {4})).count == 0);
  // A bowtie: edges 0 and 2 cross.
  CHECK(findSelfIntersections(loops({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {4})).pairs == Pairs{{0, 2}});
  // Vertex 3 on edge 0 (touching), and edge 3 running back along edge 0 (overlap at vertex 0).
  const SelfIntersections t = findSelfIntersections(loops({{0, 0}, {4, 0}, {4, 4}, {2, 0}}, {4}));
  CHECK(t.pairs == Pairs{{0, 2}, {0, 3}});
  CHECK(t.count == 2);
  // A spike folding back onto its own edge: neighbours 0 and 1 overlap.
  CHECK(findSelfIntersections(loops({{0, 0}, {2, 0}, {1, 0}, {1, 1}}, {4})).pairs ==
        Pairs{{0, 1}, {0, 2}});
  // Two squares sharing a corner point (other indices).
  CHECK(findSelfIntersections(
            loops({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 1}, {2, 1}, {2, 2}, {1, 2}}, {4, 4}))
            .count == 4);
  // A hole poking through its outer loop.
  Cage2 poking = test::squareWithHoleCage();
  poking.vertices[6] = {5, 3};
  CHECK(findSelfIntersections(poking).count == 2);
}

TEST_CASE("describeSelfIntersections names the first pair and the count",
          "[geometry][self-intersections]") {
  SelfIntersections s;
  CHECK(describeSelfIntersections(s, 3) == "no faces intersect");
  s.count = 21;
  s.pairs = {{189, 465}, {189, 470}};
  CHECK(describeSelfIntersections(s, 3) == "faces 189 and 465 intersect (21 intersecting pairs)");
  s.count = 1;
  s.pairs = {{3, 9}};
  CHECK(describeSelfIntersections(s, 2) == "edges 3 and 9 intersect");
  s.count = 5;
  s.pairs.clear();
  CHECK(describeSelfIntersections(s, 2) == "5 intersecting pairs of edges");
}

TEST_CASE("a 10K-face sphere is checked quickly and found clean",
          "[geometry][self-intersections]") {
  const Cage3 sphere = makeUvSphereCage(71, 72, {1.0, 0.8, 1.2});
  REQUIRE(sphere.numFaces() >= 10000);
  CHECK(findSelfIntersections(sphere).count == 0);
  // One vertex pulled through the far side.
  Cage3 poked = sphere;
  poked.vertices[sphere.numVertices() / 2] *= -1.5;
  CHECK(findSelfIntersections(poked).any());
}

// Not run by default: `core_tests "[.self-intersections-bench]"` prints the time of the check on
// spheres of 10K and 40K faces.
TEST_CASE("self-intersection check: time", "[.self-intersections-bench]") {
  for (const int n : {72, 144}) {
    const Cage3 sphere = makeUvSphereCage(n - 1, n, {1.0, 0.8, 1.2});
    double best = 1e9;
    for (int run = 0; run < 5; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const SelfIntersections found = findSelfIntersections(sphere);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      REQUIRE(found.count == 0);
    }
    std::printf("sphere of %zu faces: %.2f ms (best of 5)\n", sphere.numFaces(), best * 1e3);
  }
}

TEST_CASE("the shared cages known to self-intersect are reported",
          "[geometry][self-intersections]") {
  const std::filesystem::path root = std::filesystem::path(GREENCAGE_SHARED_DATA) / "cages";
  if (!std::filesystem::exists(root / "bunny_junyu_cage.obj") ||
      !std::filesystem::exists(root / "armadillo_junyu_cage52.obj")) {
    WARN("skipped: " << root.string() << " is absent");
    return;
  }
  for (const char* name : {"bunny_junyu_cage.obj", "armadillo_junyu_cage52.obj"}) {
    std::vector<std::string> warnings;
    const LoadedCage cage = loadCage((root / name).string(), warnings);
    REQUIRE(cage.dim == 3);
    const SelfIntersections found = findSelfIntersections(cage.cage3);
    INFO(name << ": " << describeSelfIntersections(found, 3));
    CHECK(found.any());
  }
  // A clean one beside them.
  std::vector<std::string> warnings;
  CHECK(findSelfIntersections(loadCage((root / "armadilloman_cage.obj").string(), warnings).cage3)
            .count == 0);
}

TEST_CASE("the pairs of some faces are those of the whole check that hold them",
          "[geometry][self-intersections]") {
  const Cage3 overlap = merged(test::cubeCage(), translated(test::cubeCage(), {0.5, 0.5, 0.5}));
  const SelfIntersections all = findSelfIntersections(overlap, 1000);
  for (const std::vector<int>& faces :
       {std::vector<int>{2}, std::vector<int>{0, 13, 2, 2}, std::vector<int>{5, 20, 23}}) {
    Pairs expected;
    for (const auto& p : all.pairs)
      if (std::find(faces.begin(), faces.end(), p.first) != faces.end() ||
          std::find(faces.begin(), faces.end(), p.second) != faces.end())
        expected.push_back(p);
    const SelfIntersections some = findSelfIntersectionsOf(overlap, faces, 1000);
    CHECK(some.pairs == expected);
    CHECK(some.count == expected.size());
  }
  CHECK(findSelfIntersectionsOf(overlap, {}).count == 0);
  CHECK(test::invalidInputMessage([&] {
          findSelfIntersectionsOf(overlap, {24});
        }).find("no face 24") != std::string::npos);
  // 2D: the touching and overlapping loop, from edge 2 and from edge 3.
  const Cage2 t = loops({{0, 0}, {4, 0}, {4, 4}, {2, 0}}, {4});
  CHECK(findSelfIntersectionsOf(t, {2}).pairs == Pairs{{0, 2}});
  CHECK(findSelfIntersectionsOf(t, {3, 1}).pairs == Pairs{{0, 3}});
}
