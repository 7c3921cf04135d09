// Picking against real cameras: pixel rays, occluded cube vertices, box selection, triangles,
// edges.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/constants.hpp>

#include "support/error_message.h"
#include "support/pick_views.h"
#include "ui/picking.h"

namespace {

using gc::PickView;

/// 2D: 2 world units over 600 px high (300 px per unit), the origin at the viewport's centre,
/// the viewport at (10, 20) in the window: the origin is window pixel (410, 320).
PickView view2d() {
  return gc::test::orthoPickView(gc::Viewport{10, 20, 800, 600});
}

/// 3D orbit camera around the origin.
PickView view3d(double yaw, double pitch, double distance = 6.0) {
  return gc::test::orbitPickView(yaw, pitch, distance, gc::Viewport{0, 0, 800, 600});
}

glm::dvec2 pixelOf(const PickView& v, const glm::dvec3& p) {
  return glm::dvec2(gc::projectToPixel(v.matrices, v.viewport, p));
}

/// The cube [-1, 1]^3: vertex i has x = +1 when bit 0 is set, y bit 1, z bit 2; 12 triangles.
std::vector<glm::dvec3> cubeVertices() {
  std::vector<glm::dvec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  return v;
}

std::vector<std::array<int, 3>> cubeTriangles() {
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  std::vector<std::array<int, 3>> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

double distanceToLine(const gc::Ray& r, const glm::dvec3& p) {
  const glm::dvec3 d = p - r.origin;
  return glm::length(d - glm::dot(d, r.direction) * r.direction);
}

}  // namespace

TEST_CASE("pixel rays start at the eye (perspective) or the near plane (orthographic)",
          "[ui][picking]") {
  const PickView v3 = view3d(0.6, 0.35);
  const glm::dvec3 p(0.3, -0.2, 0.5);
  const gc::Ray r = gc::pixelRay(v3, pixelOf(v3, p));
  CHECK(glm::length(r.origin - v3.matrices.eye) < 1e-9);
  CHECK(glm::length(r.direction) == Approx(1.0).margin(1e-12));
  CHECK(distanceToLine(r, p) < 1e-9);
  CHECK(glm::dot(p - r.origin, r.direction) > 0.0);

  const PickView v2 = view2d();
  // 100 px right of and 30 px above the viewport's centre (410, 320).
  const gc::Ray o = gc::pixelRay(v2, glm::dvec2(510.0, 290.0));
  CHECK(o.direction.x == Approx(0.0).margin(1e-12));
  CHECK(o.direction.y == Approx(0.0).margin(1e-12));
  CHECK(o.direction.z == Approx(-1.0).margin(1e-12));
  CHECK(o.origin.x == Approx(100.0 * 2.0 / 600.0).margin(1e-9));
  CHECK(o.origin.y == Approx(30.0 * 2.0 / 600.0).margin(1e-9));
  CHECK(o.origin.z > 1.0);  // in front of the plane z = 0
}

TEST_CASE("unprojectAtDepthOf lands under the mouse at the point's depth", "[ui][picking]") {
  const PickView v3 = view3d(0.6, 0.35);
  const glm::dvec3 point(0.4, 0.1, -0.3);
  const glm::dvec2 mouse(123.0, 456.0);
  const glm::dvec3 q = gc::unprojectAtDepthOf(v3, mouse, point);
  const glm::dvec2 back = pixelOf(v3, q);
  CHECK(back.x == Approx(mouse.x).margin(1e-6));
  CHECK(back.y == Approx(mouse.y).margin(1e-6));
  CHECK(glm::dot(q - point, gc::viewDirection(v3)) == Approx(0.0).margin(1e-9));

  const PickView v2 = view2d();
  const glm::dvec3 w = gc::unprojectAtDepthOf(v2, glm::dvec2(410.0 - 60.0, 320.0 + 150.0),
                                              glm::dvec3(5.0, 5.0, 0.0));
  CHECK(w.x == Approx(-60.0 * 2.0 / 600.0).margin(1e-9));
  CHECK(w.y == Approx(-150.0 * 2.0 / 600.0).margin(1e-9));
  CHECK(w.z == Approx(0.0).margin(1e-9));
}

TEST_CASE("a cube's back vertex is hidden by its faces, the front one is picked", "[ui][picking]") {
  const PickView v = view3d(0.6, 0.35);  // looking from +x +y +z: corner 7 near, corner 0 far
  const auto cube = cubeVertices();
  const auto tris = cubeTriangles();
  CHECK(gc::pickVertex(cube, &tris, v, pixelOf(v, cube[7]), 6.0) == 7);
  CHECK(gc::pickVertex(cube, &tris, v, pixelOf(v, cube[7]) + glm::dvec2(3.0, -2.0), 6.0) == 7);
  // Corner 0 lies behind the cube: nothing visible within the radius there.
  CHECK(gc::pickVertex(cube, &tris, v, pixelOf(v, cube[0]), 6.0) == -1);
  // Without occluders it is pickable.
  CHECK(gc::pickVertex(cube, nullptr, v, pixelOf(v, cube[0]), 6.0) == 0);
  // The silhouette corners are visible, e.g. 1 (+x, -y, -z) and 6 (-x, +y, +z).
  CHECK(gc::pickVertex(cube, &tris, v, pixelOf(v, cube[1]), 6.0) == 1);
  CHECK(gc::pickVertex(cube, &tris, v, pixelOf(v, cube[6]), 6.0) == 6);
}

TEST_CASE("pickVertex: radius, nearest, ties by depth then index, viewport and eye",
          "[ui][picking]") {
  const PickView v2 = view2d();
  const double px = 600.0 / 2.0;  // pixels per world unit
  // Vertices 10 px and 4 px right of the mouse at the centre.
  const std::vector<glm::dvec3> pts = {{10.0 / px, 0.0, 0.0}, {4.0 / px, 0.0, 0.0}};
  const glm::dvec2 centre(410.0, 320.0);
  CHECK(gc::pickVertex(pts, nullptr, v2, centre, 3.0) == -1);
  CHECK(gc::pickVertex(pts, nullptr, v2, centre, 5.0) == 1);
  CHECK(gc::pickVertex(pts, nullptr, v2, centre, 20.0) == 1);
  CHECK(gc::pickVertex(pts, nullptr, v2, centre + glm::dvec2(8.0, 0.0), 20.0) == 0);
  // Same pixel in 2D (same depth): the lower index.
  const std::vector<glm::dvec3> same = {{0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}};
  CHECK(gc::pickVertex(same, nullptr, v2, pixelOf(v2, same[0]), 2.0) == 0);

  // 3D, looking down -z: the far vertex first in the list, the near one 0.3 px off.
  const PickView v3 = view3d(0.0, 0.0);
  std::vector<glm::dvec3> stack = {{0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}};
  CHECK(gc::pickVertex(stack, nullptr, v3, pixelOf(v3, stack[0]), 3.0) == 1);
  const glm::dvec3 nearOff = gc::unprojectAtDepthOf(
      v3, pixelOf(v3, stack[0]) + glm::dvec2(0.3, 0.0), glm::dvec3(0.0, 0.0, 1.0));
  stack[1] = nearOff;
  CHECK(gc::pickVertex(stack, nullptr, v3, pixelOf(v3, stack[0]), 3.0) == 1);
  // 0.8 px off is no tie any more: the nearer pixel wins.
  stack[1] = gc::unprojectAtDepthOf(v3, pixelOf(v3, stack[0]) + glm::dvec2(0.8, 0.0),
                                    glm::dvec3(0.0, 0.0, 1.0));
  CHECK(gc::pickVertex(stack, nullptr, v3, pixelOf(v3, stack[0]), 3.0) == 0);

  // Behind the eye (z = 7 > 6) and outside the viewport: never picked.
  const std::vector<glm::dvec3> hidden = {{0.0, 0.0, 7.0}};
  CHECK(gc::projectToPixel(v3.matrices, v3.viewport, hidden[0]).z < 0.0);
  CHECK(gc::pickVertex(hidden, nullptr, v3, glm::dvec2(0.0, 0.0), 1e9) == -1);
  const std::vector<glm::dvec3> outside = {{(400.0 + 2.0) / px, 0.0, 0.0}};  // 2 px right of it
  CHECK(gc::pickVertex(outside, nullptr, v2, glm::dvec2(809.0, 320.0), 5.0) == -1);
  const std::vector<glm::dvec3> bad = {{NAN, 0.0, 0.0}};
  CHECK(gc::pickVertex(bad, nullptr, v2, centre, 1e9) == -1);
}

TEST_CASE("box selection of a cube from the front gets only the front corners", "[ui][picking]") {
  const PickView v = view3d(0.0, 0.0);
  const auto cube = cubeVertices();
  const auto tris = cubeTriangles();
  const std::vector<int> front = {4, 5, 6, 7};
  CHECK(gc::verticesInRect(cube, &tris, v, glm::dvec2(0.0), glm::dvec2(800.0, 600.0)) == front);
  CHECK(gc::verticesInRect(cube, &tris, v, glm::dvec2(800.0, 0.0), glm::dvec2(0.0, 600.0)) ==
        front);
  CHECK(gc::verticesInRect(cube, nullptr, v, glm::dvec2(0.0), glm::dvec2(800.0, 600.0)).size() ==
        8);
  // The right half of the screen: +x corners 5 and 7 (window y grows down, so 7 is on top).
  const std::vector<int> right = {5, 7};
  CHECK(gc::verticesInRect(cube, &tris, v, glm::dvec2(401.0, 0.0), glm::dvec2(800.0, 600.0)) ==
        right);
  CHECK(gc::verticesInRect(cube, &tris, v, glm::dvec2(10.0), glm::dvec2(20.0)).empty());
}

TEST_CASE("pickTriangle returns the first triangle along the ray", "[ui][picking]") {
  const PickView v = view3d(0.0, 0.0);
  const auto cube = cubeVertices();
  const auto tris = cubeTriangles();
  // Front face z = +1 is quad (4, 6, 7, 5): triangles 10 = (4, 6, 7) above y = x, 11 = (4, 7, 5).
  CHECK(gc::pickTriangle(cube, tris, v, pixelOf(v, glm::dvec3(0.5, -0.3, 1.0))) == 11);
  CHECK(gc::pickTriangle(cube, tris, v, pixelOf(v, glm::dvec3(-0.5, 0.3, 1.0))) == 10);
  CHECK(gc::pickTriangle(cube, tris, v, glm::dvec2(2.0, 2.0)) == -1);
  CHECK(gc::pickTriangle(cube, tris, v, glm::dvec2(-50.0, 300.0)) == -1);
  // From behind (yaw pi) the back face z = -1 (quad 0, 1, 3, 2: triangles 8, 9) comes first.
  const PickView back = view3d(glm::pi<double>(), 0.0);
  const int hit = gc::pickTriangle(cube, tris, back, pixelOf(back, glm::dvec3(0.5, -0.3, -1.0)));
  CHECK(hit == 8);  // (0, 1, 3) holds the points below y = x
}

TEST_CASE("pickEdge finds the nearest 2D edge and its parameter", "[ui][picking]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> square = {
      {-0.9, -0.9, 0}, {0.9, -0.9, 0}, {0.9, 0.9, 0}, {-0.9, 0.9, 0}};
  const std::vector<std::array<int, 2>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  gc::EdgePick e = gc::pickEdge(square, edges, v, pixelOf(v, glm::dvec3(0.225, -0.92, 0.0)), 10.0);
  CHECK(e.edge == 0);
  CHECK(e.t == Approx(0.625).margin(1e-9));
  CHECK(e.distancePx == Approx(0.02 * 300.0).margin(1e-6));
  CHECK(gc::pickEdge(square, edges, v, pixelOf(v, glm::dvec3(0.225, -0.92, 0.0)), 5.0).edge == -1);
  e = gc::pickEdge(square, edges, v, pixelOf(v, glm::dvec3(-0.88, 0.45, 0.0)), 10.0);
  CHECK(e.edge == 3);  // 3 -> 0 runs down from y = 0.9: y = 0.45 is a quarter of the way
  CHECK(e.t == Approx(0.25).margin(1e-9));
  // Beyond the corner (0.9, -0.9): edges 0 and 1 are equally near; the lower index, t clamped to 1.
  e = gc::pickEdge(square, edges, v, pixelOf(v, glm::dvec3(0.91, -0.91, 0.0)), 10.0);
  CHECK(e.edge == 0);
  CHECK(e.t == Approx(1.0).margin(1e-12));
  CHECK(e.distancePx == Approx(std::sqrt(2.0) * 0.01 * 300.0).margin(1e-6));

  // Perspective: t is the world parameter, not the on-screen one.
  const PickView v3 = view3d(0.0, 0.3);
  const std::vector<glm::dvec3> deep = {{0.0, -0.5, 2.0}, {0.0, -0.5, -2.0}};
  const std::vector<std::array<int, 2>> one = {{0, 1}};
  e = gc::pickEdge(deep, one, v3, pixelOf(v3, glm::dvec3(0.0, -0.5, 1.0)), 2.0);
  CHECK(e.edge == 0);
  CHECK(e.t == Approx(0.25).margin(1e-9));
}

TEST_CASE("picking refuses indices out of range and empty viewports", "[ui][picking]") {
  const PickView v = view3d(0.6, 0.35);
  const auto cube = cubeVertices();
  std::vector<std::array<int, 3>> tris = cubeTriangles();
  tris[3][1] = 8;
  CHECK(gc::test::invalidInputMessage([&] {
          gc::pickVertex(cube, &tris, v, glm::dvec2(400.0, 300.0), 5.0);
        }) == "picking: occluder triangle 3 has vertex index 8, outside 0..7");
  CHECK(gc::test::invalidInputMessage([&] {
          gc::pickTriangle(cube, tris, v, glm::dvec2(400.0, 300.0));
        }) == "picking: triangle 3 has vertex index 8, outside 0..7");
  const std::vector<std::array<int, 2>> edges = {{0, 1}, {-1, 2}};
  CHECK(gc::test::invalidInputMessage([&] {
          gc::pickEdge(cube, edges, v, glm::dvec2(400.0, 300.0), 5.0);
        }) == "picking: edge 1 has vertex index -1, outside 0..7");
  PickView empty = v;
  empty.viewport.width = 0;
  CHECK(gc::test::invalidInputMessage([&] { gc::pixelRay(empty, glm::dvec2(0.0)); }) ==
        "picking: the viewport is empty (0 x 600 pixels)");
  CHECK(gc::pickVertex(cube, nullptr, empty, glm::dvec2(0.0), 1e9) == -1);
  CHECK(gc::verticesInRect(cube, nullptr, empty, glm::dvec2(-1e9), glm::dvec2(1e9)).empty());
}

TEST_CASE("an extra seen test (e.g. the drawn depth) hides vertices from picks and boxes",
          "[ui][picking]") {
  const PickView v = view3d(0.0, 0.0);
  const auto cube = cubeVertices();
  // Hide the vertices whose window depth is beyond the cube's centre, as a depth buffer of a
  // model filling the cube would.
  const double centreDepth = gc::projectToPixel(v.matrices, v.viewport, glm::dvec3(0.0)).z;
  const gc::SeenTest inFront = [&](int, const glm::dvec3& pixel) { return pixel.z < centreDepth; };
  const std::vector<int> front = {4, 5, 6, 7};
  CHECK(gc::verticesInRect(cube, nullptr, v, glm::dvec2(0.0), glm::dvec2(800.0, 600.0), inFront) ==
        front);
  // Back corner 0 and front corner 4 share a direction from the centre; at corner 0's pixel only
  // corner 0 is near, and it is hidden; near corner 4 it is picked.
  CHECK(gc::pickVertex(cube, nullptr, v, pixelOf(v, cube[0]), 3.0, inFront) == -1);
  CHECK(gc::pickVertex(cube, nullptr, v, pixelOf(v, cube[0]), 3.0) == 0);
  CHECK(gc::pickVertex(cube, nullptr, v, pixelOf(v, cube[4]), 3.0, inFront) == 4);
  // The test sees the vertex index too.
  const gc::SeenTest notFive = [](int i, const glm::dvec3&) { return i != 5; };
  CHECK(gc::pickVertex(cube, nullptr, v, pixelOf(v, cube[5]), 3.0, notFive) == -1);
}
