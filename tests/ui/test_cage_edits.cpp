// Cage editing: loops oriented by nesting whatever the click order, crossing loops refused with the
// cage unchanged, edge splits keeping the shape, vertex deletion renumbering and exit faces.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/geometry/cage_validation.h"
#include "core/geometry/winding_number.h"
#include "support/error_message.h"
#include "ui/cage_edits.h"

using namespace gc;
using test::invalidInputMessage;

namespace {

using Points = std::vector<glm::dvec2>;

const Points kSquareCcw = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};

Points reversed(Points p) {
  return Points(p.rbegin(), p.rend());
}

/// Whether validateCage accepts a copy of the cage with nothing to flip and nothing to warn about.
bool validUnflipped(const Cage2& cage) {
  Cage2 copy = cage;
  std::vector<std::string> warnings;
  return validateCage(copy, "test", warnings).empty() && warnings.empty();
}

std::vector<int> range(int first, int count) {
  std::vector<int> r;
  for (int i = 0; i < count; ++i) r.push_back(first + i);
  return r;
}

CagePair2 squarePair() {
  CagePair2 c;
  addLoop(c, kSquareCcw);
  return c;
}

}  // namespace

TEST_CASE("a loop is counter-clockwise whatever the click order", "[ui][cage-edits]") {
  for (const Points& clicks : {kSquareCcw, reversed(kSquareCcw)}) {
    CagePair2 c;
    addLoop(c, clicks);
    CHECK(c.rest.vertices == clicks);  // vertices in click order
    CHECK(c.deformed.vertices == clicks);
    CHECK(c.deformed.faces == c.rest.faces);
    CHECK(c.rest.numFaces() == 4);
    CHECK(signedMeasure(c.rest) == Approx(16.0).epsilon(1e-12));
    CHECK(windingNumber(c.rest, glm::dvec2(1, 3)) == Approx(1.0).epsilon(1e-12));
    CHECK(validUnflipped(c.rest));
    REQUIRE(cageLoops(c.rest).size() == 1);
    CHECK(cageLoops(c.rest)[0][0] == 0);  // the loop starts at its first point
    CHECK(c.exitFaces.empty());
  }
  CagePair2 ccw, cw;
  addLoop(ccw, kSquareCcw);
  addLoop(cw, reversed(kSquareCcw));
  CHECK(cageLoops(ccw.rest) == std::vector<std::vector<int>>{{0, 1, 2, 3}});
  // Clicked clockwise: the loop runs from the first point to the last click, round to the second.
  CHECK(cageLoops(cw.rest) == std::vector<std::vector<int>>{{0, 3, 2, 1}});
  CHECK(cw.rest.vertices[0] == glm::dvec2(0, 4));  // counter-clockwise: (0, 4) on to (0, 0)
  CHECK(cw.rest.vertices[3] == glm::dvec2(0, 0));
}

TEST_CASE("holes are clockwise and islands counter-clockwise by nesting", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  c.exitFaces = {2};
  const auto outerEdges = c.rest.faces;
  const Points hole = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};  // clicked counter-clockwise
  addLoop(c, hole);
  CHECK(std::vector<Cage2::Face>(c.rest.faces.begin(), c.rest.faces.begin() + 4) == outerEdges);
  CHECK(Points(c.rest.vertices.begin() + 4, c.rest.vertices.end()) == hole);
  CHECK(signedMeasure(c.rest, range(4, 4)) == Approx(-4.0).epsilon(1e-12));
  CHECK(signedMeasure(c.rest) == Approx(12.0).epsilon(1e-12));
  CHECK(windingNumber(c.rest, glm::dvec2(2, 2)) == Approx(0.0).margin(1e-12));
  CHECK(windingNumber(c.rest, glm::dvec2(0.5, 2)) == Approx(1.0).epsilon(1e-12));
  CHECK(validUnflipped(c.rest));
  CHECK(c.exitFaces == std::vector<int>{2});
  // An island in the hole, clicked clockwise, turns counter-clockwise.
  addLoop(c, reversed({{1.5, 1.5}, {2.5, 1.5}, {2, 2.5}}));
  CHECK(signedMeasure(c.rest, range(8, 3)) == Approx(0.5).epsilon(1e-12));
  CHECK(windingNumber(c.rest, glm::dvec2(2, 1.8)) == Approx(1.0).epsilon(1e-12));
  CHECK(validUnflipped(c.rest));
  CHECK(c.deformed.faces == c.rest.faces);
  CHECK(cageLoops(c.rest).size() == 3);
}

TEST_CASE("a loop drawn around existing loops turns them into holes", "[ui][cage-edits]") {
  CagePair2 c;
  addLoop(c, {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  c.exitFaces = {0};
  addLoop(c, reversed(kSquareCcw));
  CHECK(signedMeasure(c.rest, range(0, 4)) == Approx(-4.0).epsilon(1e-12));  // now a hole
  CHECK(signedMeasure(c.rest, range(4, 4)) == Approx(16.0).epsilon(1e-12));
  CHECK(c.rest.faces[0] == Cage2::Face{1, 0});  // edge 0 keeps its number, runs the other way
  CHECK(c.deformed.faces == c.rest.faces);
  CHECK(c.exitFaces == std::vector<int>{0});
  CHECK(validUnflipped(c.rest));
}

TEST_CASE("bad loops are refused and leave the cage unchanged", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  c.deformed.vertices[2] = {5, 6};
  c.exitFaces = {1, 3};
  const CagePair2 before = c;
  auto refuse = [&](const Points& clicks) {
    const std::string message = invalidInputMessage([&] { addLoop(c, clicks); });
    CHECK(c == before);
    return message;
  };
  CHECK(refuse({{1, 1}, {2, 1}}) == "a cage loop needs at least 3 points, got 2");
  CHECK(refuse({}) == "a cage loop needs at least 3 points, got 0");
  CHECK(refuse({{1, 1}, {2, 1}, {2, 1}, {1, 2}}) == "loop points 1 and 2 are at the same place");
  CHECK(refuse({{1, 1}, {2, 1}, {1, 2}, {1, 1}}) == "loop points 3 and 0 are at the same place");
  CHECK(refuse({{1, 1}, {3, 3}, {3, 1}, {1, 3}}) == "the loop crosses itself");  // bow-tie
  CHECK(refuse({{1, 1}, {2, 2}, {3, 3}}) == "the loop crosses itself");  // collinear: folds back
  CHECK(refuse({{1, 1}, {2, 1}, {1, std::nan("")}}) == "loop point 2 has a non-finite coordinate");
  // Crossing the square, and touching it (a point on its edge, an edge through its corner).
  CHECK(refuse({{1, 1}, {6, 1}, {6, 2}, {1, 2}}) ==
        "the loop crosses the cage: its segment from point 0 meets edge 1");
  CHECK(refuse({{1, 1}, {4, 2}, {1, 3}}) ==
        "the loop crosses the cage: its segment from point 0 meets edge 1");
  CHECK(refuse({{3, 5}, {5, 3}, {6, 6}}) ==
        "the loop crosses the cage: its segment from point 0 meets edge 1");
  // A loop around the square's edge from outside, touching nothing, is accepted.
  addLoop(c, {{5, 0}, {6, 0}, {6, 1}});
  CHECK(c.rest.numVertices() == 7);
}

TEST_CASE("self-intersection and crossing tests for live feedback", "[ui][cage-edits]") {
  CHECK_FALSE(loopSelfIntersects(kSquareCcw));
  CHECK_FALSE(loopSelfIntersects({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));  // concave L
  CHECK(loopSelfIntersects({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));                        // bow-tie
  CHECK(loopSelfIntersects({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}));        // pinched
  CHECK(loopSelfIntersects({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));                        // folds back
  CHECK(loopSelfIntersects({{0, 0}, {1, 0}}));
  CHECK_FALSE(loopSelfIntersects({{0, 0}}));
  const Cage2 square = squarePair().rest;
  CHECK(segmentCrossesCage(square, {2, 2}, {5, 2}));
  CHECK(segmentCrossesCage(square, {2, 2}, {4, 2}));    // ends on an edge
  CHECK(segmentCrossesCage(square, {-1, 5}, {5, -1}));  // through no corner but crosses
  CHECK(segmentCrossesCage(square, {-1, 1}, {1, -1}));  // cuts a corner
  CHECK(segmentCrossesCage(square, {4, 4}, {5, 5}));    // starts at a corner
  CHECK_FALSE(segmentCrossesCage(square, {1, 1}, {3, 2}));
  CHECK_FALSE(segmentCrossesCage(square, {5, 0}, {5, 4}));
  CHECK_FALSE(segmentCrossesCage(Cage2{}, {0, 0}, {1, 1}));
}

TEST_CASE("inserting a vertex keeps the shape and the exit faces", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  c.deformed.vertices[1] = {6, -2};
  c.deformed.vertices[2] = {6, 6};
  c.exitFaces = {1, 3};
  const int v = insertVertexOnEdge(c, 1, 0.25);
  CHECK(v == 4);
  CHECK(c.rest.vertices[4].x == Approx(4.0).epsilon(1e-15));
  CHECK(c.rest.vertices[4].y == Approx(1.0).epsilon(1e-15));
  CHECK(c.deformed.vertices[4].x == Approx(6.0).epsilon(1e-15));
  CHECK(c.deformed.vertices[4].y == Approx(0.0).margin(1e-15));
  CHECK(c.rest.faces[1] == Cage2::Face{1, 4});
  CHECK(c.rest.faces[4] == Cage2::Face{4, 2});
  CHECK(c.deformed.faces == c.rest.faces);
  CHECK(c.exitFaces == std::vector<int>{1, 3, 4});
  CHECK(signedMeasure(c.rest) == Approx(16.0).epsilon(1e-12));
  CHECK(validUnflipped(c.rest));
  CHECK(cageLoops(c.rest) == std::vector<std::vector<int>>{{0, 1, 4, 2, 3}});
  // A split off the exit faces adds none; t is clamped to [0.01, 0.99].
  CHECK(insertVertexOnEdge(c, 0, -5.0) == 5);
  CHECK(c.rest.vertices[5].x == Approx(0.04).epsilon(1e-12));
  CHECK(insertVertexOnEdge(c, 2, 7.0) == 6);
  CHECK(c.rest.vertices[6].x == Approx(4 - 0.99 * 4).epsilon(1e-12));
  CHECK(c.rest.vertices[6].y == Approx(4.0).epsilon(1e-15));
  CHECK(c.exitFaces == std::vector<int>{1, 3, 4});
  const CagePair2 before = c;
  CHECK(invalidInputMessage([&] { insertVertexOnEdge(c, 7, 0.5); }) ==
        "edge 7 is not an edge of the cage (it has 7)");
  CHECK(invalidInputMessage([&] { insertVertexOnEdge(c, -1, 0.5); }) ==
        "edge -1 is not an edge of the cage (it has 7)");
  CHECK(invalidInputMessage([&] { insertVertexOnEdge(c, 0, std::nan("")); }) ==
        "the split parameter is not a finite number");
  CHECK(c == before);
}

TEST_CASE("deleting a vertex of a square leaves a triangle", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  c.deformed.vertices[3] = {-1, 5};
  SECTION("joined edge is an exit face when both were") {
    c.exitFaces = {1, 2, 3};
    const auto newIndex = deleteVertices(c, {2});
    CHECK(newIndex == std::vector<int>{0, 1, -1, 2});
    CHECK(c.rest.vertices == Points{{0, 0}, {4, 0}, {0, 4}});
    CHECK(c.deformed.vertices == Points{{0, 0}, {4, 0}, {-1, 5}});
    CHECK(c.rest.faces == std::vector<Cage2::Face>{{0, 1}, {1, 2}, {2, 0}});
    CHECK(c.deformed.faces == c.rest.faces);
    CHECK(c.exitFaces == std::vector<int>{1, 2});
    CHECK(signedMeasure(c.rest) == Approx(8.0).epsilon(1e-12));
    CHECK(validUnflipped(c.rest));
  }
  SECTION("joined edge is not an exit face when only one was") {
    c.exitFaces = {2, 3};
    deleteVertices(c, {2, 2});  // a repeated vertex counts once
    CHECK(c.exitFaces == std::vector<int>{2});
  }
  SECTION("deleting two of four leaves too few: the loop goes") {
    c.exitFaces = {0};
    CHECK(deleteVertices(c, {0, 2}) == std::vector<int>{-1, -1, -1, -1});
    CHECK(c.rest.vertices.empty());
    CHECK(c.rest.faces.empty());
    CHECK(c.deformed.vertices.empty());
    CHECK(c.exitFaces.empty());
  }
}

TEST_CASE("deleting two vertices of a triangle removes its loop", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  addLoop(c, {{1, 1}, {3, 1}, {2, 3}});  // a hole, vertices 4..6, edges 4..6
  addLoop(c, {{5, 0}, {7, 0}, {7, 2}});  // another outer loop, vertices 7..9, edges 7..9
  c.deformed.vertices[8] = {8, -1};
  c.exitFaces = {1, 5, 8};
  const auto newIndex = deleteVertices(c, {4, 6});
  CHECK(newIndex == std::vector<int>{0, 1, 2, 3, -1, -1, -1, 4, 5, 6});
  CHECK(c.rest.numVertices() == 7);
  CHECK(c.rest.vertices[5] == glm::dvec2(7, 0));
  CHECK(c.deformed.vertices[5] == glm::dvec2(8, -1));
  CHECK(c.rest.faces ==
        std::vector<Cage2::Face>{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 4}});
  CHECK(c.exitFaces == std::vector<int>{1, 5});
  CHECK(cageLoops(c.rest) == std::vector<std::vector<int>>{{0, 1, 2, 3}, {4, 5, 6}});
  CHECK(validUnflipped(c.rest));
  const CagePair2 before = c;
  CHECK(invalidInputMessage([&] {
          deleteVertices(c, {1, 7});
        }) == "vertex 7 is not a vertex of the cage (it has 7)");
  CHECK(c == before);
}

TEST_CASE("deletion keeps loops oriented by nesting and refuses crossings", "[ui][cage-edits]") {
  // An arrow-head outline with a notch down to the reflex vertex 3 at (2, 1).
  const Points arrow = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
  SECTION("removing the reflex vertex closes the notch over an island, which becomes a hole") {
    CagePair2 c;
    addLoop(c, arrow);
    addLoop(c, {{1.8, 3}, {2.2, 3}, {2, 3.5}});
    CHECK(signedMeasure(c.rest, range(5, 3)) > 0);
    deleteVertices(c, {3});
    CHECK(signedMeasure(c.rest, range(4, 3)) == Approx(-0.1).epsilon(1e-9));
    CHECK(c.deformed.faces == c.rest.faces);
    CHECK(validUnflipped(c.rest));
  }
  SECTION("a joined edge through another loop is refused") {
    CagePair2 c;
    addLoop(c, arrow);
    addLoop(c, {{1.5, 3.5}, {2.5, 3.5}, {2, 4.5}});
    const CagePair2 before = c;
    CHECK(invalidInputMessage([&] { deleteVertices(c, {3}); }) ==
          "cannot delete the vertices: the edge that would join vertices 2 and 4 crosses the "
          "cage");
    CHECK(c == before);
  }
  SECTION("removing a hole makes the island inside it a hole of the outer loop") {
    CagePair2 c = squarePair();
    addLoop(c, {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
    addLoop(c, {{1.5, 1.5}, {2.5, 1.5}, {2, 2.5}});
    deleteVertices(c, {4, 5, 6});
    CHECK(signedMeasure(c.rest, range(4, 3)) == Approx(-0.5).epsilon(1e-12));
    CHECK(validUnflipped(c.rest));
  }
}

TEST_CASE("cage loops start at their lowest vertex and are checked", "[ui][cage-edits]") {
  Cage2 c;
  c.vertices = Points(8, glm::dvec2(0));
  c.faces = {{5, 2}, {7, 1}, {2, 6}, {1, 3}, {6, 5}, {3, 7}};  // vertices 0 and 4 unused
  CHECK(cageLoops(c) == std::vector<std::vector<int>>{{1, 3, 7}, {2, 6, 5}});
  CHECK(cageLoops(Cage2{}).empty());
  c.faces.push_back({0, 4});
  CHECK(invalidInputMessage([&] { cageLoops(c); }) == "the cage is open at vertex 0");
  c.faces.back() = {5, 4};
  CHECK(invalidInputMessage([&] { cageLoops(c); }) ==
        "the cage: vertex 5 starts two edges (0 and 6)");
  c.faces.back() = {4, 6};
  CHECK(invalidInputMessage([&] { cageLoops(c); }) ==
        "the cage: vertex 6 ends two edges (2 and 6)");
  c.faces.back() = {4, 8};
  CHECK(invalidInputMessage([&] { cageLoops(c); }) == "the cage: face 6 refers to vertex 8 of 8");
}

TEST_CASE("exit faces toggle in sorted order in 2D and 3D", "[ui][cage-edits]") {
  CagePair2 c = squarePair();
  toggleExitFace(c, 3);
  toggleExitFace(c, 0);
  toggleExitFace(c, 2);
  CHECK(c.exitFaces == std::vector<int>{0, 2, 3});
  toggleExitFace(c, 2);
  CHECK(c.exitFaces == std::vector<int>{0, 3});
  CHECK(invalidInputMessage([&] { toggleExitFace(c, 4); }) ==
        "face 4 is not a face of the cage (it has 4)");
  CHECK(c.exitFaces == std::vector<int>{0, 3});
  CagePair3 box;
  box.rest.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  box.rest.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  box.deformed = box.rest;
  toggleExitFace(box, 3);
  toggleExitFace(box, 1);
  CHECK(box.exitFaces == std::vector<int>{1, 3});
  toggleExitFace(box, 3);
  CHECK(box.exitFaces == std::vector<int>{1});
  CHECK(invalidInputMessage([&] { toggleExitFace(box, -1); }) ==
        "face -1 is not a face of the cage (it has 4)");
  CagePair3 other = box;
  CHECK(other == box);
  other.deformed.vertices[0].z = 0.5;
  CHECK(other != box);
}

TEST_CASE("a 3D topology edit is taken by the rest and deformed cages and the exit faces",
          "[ui][cage-edits]") {
  CagePair3 pair;
  pair.rest.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                        {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  pair.rest.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                     {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  pair.deformed = pair.rest;
  pair.deformed.vertices[7] = {2, 1, 1};
  pair.exitFaces = {2, 5};
  // The top's diagonal 4-7 between faces 2 (4, 5, 7) and 3 (4, 7, 6).
  const Cage3Edit split = splitEdge(pair.rest, 4, 7);
  CagePair3 edited = pair;
  applyTopologyEdit(edited, split);
  CHECK(edited.rest.vertices == split.cage.vertices);
  CHECK(edited.rest.faces == split.cage.faces);
  CHECK(edited.deformed.faces == split.cage.faces);
  CHECK(edited.deformed.vertices[8] == glm::dvec3(1.0, 0.5, 1.0));  // the deformed edge's middle
  CHECK(edited.deformed.vertices[7] == glm::dvec3(2, 1, 1));
  // Face 2 runs 7 -> 4: its other half is appended after face 3's (4 -> 7).
  CHECK(edited.exitFaces == std::vector<int>{2, 5, 13});
  // A deformed cage of another size: refused, nothing changed.
  CagePair3 wrong = pair;
  wrong.deformed.vertices.pop_back();
  const CagePair3 before = wrong;
  CHECK(invalidInputMessage([&] { applyTopologyEdit(wrong, split); }).find("8 vertices, not 7") !=
        std::string::npos);
  CHECK(wrong == before);
}
