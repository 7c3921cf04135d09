// TransformTool with real cameras: 2D orthographic and 3D perspective grab, rotate, scale, typing.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/constants.hpp>

#include "support/error_message.h"
#include "support/pick_views.h"
#include "ui/transform_tool.h"

namespace {

using gc::AxisConstraint;
using gc::PickView;
using gc::TransformMode;
using gc::TransformTool;

/// 2D: viewHeight 2 over 600 px, so 300 px per world unit; the origin at pixel (400, 300).
PickView view2d() {
  return gc::test::orthoPickView(gc::Viewport{0, 0, 800, 600});
}

PickView view3d(double yaw, double pitch, double distance = 5.0) {
  return gc::test::orbitPickView(yaw, pitch, distance, gc::Viewport{0, 0, 800, 600});
}

void checkNear(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-9) {
  INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z
           << ")");
  CHECK(glm::length(a - b) < tol);
}

const std::string kDeg = "\xC2\xB0";

}  // namespace

TEST_CASE("2D grab follows the mouse in world units, axes keep one component", "[ui][transform]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> start = {{0.5, 0.5, 0.0}, {-0.5, 0.25, 0.0}};
  TransformTool t(TransformMode::Grab, 2, v, start, glm::dvec2(420.0, 310.0));
  checkNear(t.pivot(), glm::dvec3(0.0, 0.375, 0.0));
  t.mouseMove(glm::dvec2(520.0, 310.0));  // 100 px right
  std::vector<glm::dvec3> p = t.positions();
  REQUIRE(p.size() == 2);
  checkNear(p[0], start[0] + glm::dvec3(100.0 * 2.0 / 600.0, 0.0, 0.0));
  checkNear(p[1], start[1] + glm::dvec3(100.0 * 2.0 / 600.0, 0.0, 0.0));
  t.mouseMove(glm::dvec2(520.0, 250.0));  // and 60 px up: +y
  const glm::dvec3 d(1.0 / 3.0, 0.2, 0.0);
  checkNear(t.positions()[0], start[0] + d);
  CHECK(t.positions()[0].z == 0.0);
  CHECK(t.describe() == "Grab: (0.333, 0.200)");
  CHECK(t.setAxis(AxisConstraint::X));
  checkNear(t.positions()[1], start[1] + glm::dvec3(d.x, 0.0, 0.0));
  CHECK(t.describe() == "Grab X: 0.333");
  CHECK(t.setAxis(AxisConstraint::Y));
  CHECK(t.axis() == AxisConstraint::Y);
  checkNear(t.positions()[1], start[1] + glm::dvec3(0.0, d.y, 0.0));
  CHECK_FALSE(t.setAxis(AxisConstraint::Z));  // would leave the plane
  CHECK(t.axis() == AxisConstraint::Y);
  CHECK(t.setAxis(AxisConstraint::Y));  // again: free
  CHECK(t.axis() == AxisConstraint::None);
  checkNear(t.positions()[1], start[1] + d);
}

TEST_CASE("typed grab values override the mouse and move along the axis", "[ui][transform]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> start = {{0.5, 0.5, 0.0}};
  TransformTool t(TransformMode::Grab, 2, v, start, glm::dvec2(400.0, 300.0));
  t.mouseMove(glm::dvec2(700.0, 100.0));
  CHECK_FALSE(t.hasTypedValue());
  for (char c : std::string("0.25")) CHECK(t.typeChar(c));
  CHECK(t.hasTypedValue());
  CHECK_FALSE(t.typeChar('.'));  // one decimal point
  CHECK_FALSE(t.typeChar('a'));
  checkNear(t.positions()[0], glm::dvec3(0.75, 0.5, 0.0));  // X when no axis
  CHECK(t.describe() == "Grab X: 0.25");
  CHECK(t.setAxis(AxisConstraint::Y));
  checkNear(t.positions()[0], glm::dvec3(0.5, 0.75, 0.0));
  CHECK(t.describe() == "Grab Y: 0.25");
  CHECK(t.typeChar('-'));  // the sign toggles wherever it is typed
  checkNear(t.positions()[0], glm::dvec3(0.5, 0.25, 0.0));
  CHECK(t.describe() == "Grab Y: -0.25");
  t.eraseChar();  // forgets the '-'
  checkNear(t.positions()[0], glm::dvec3(0.5, 0.75, 0.0));
  for (int i = 0; i < 4; ++i) t.eraseChar();
  CHECK_FALSE(t.hasTypedValue());
  // Back to the mouse: 300 px right, 200 px up, only y kept.
  checkNear(t.positions()[0], glm::dvec3(0.5, 0.5 + 200.0 / 300.0, 0.0));
  t.eraseChar();  // nothing left to erase
  CHECK_FALSE(t.hasTypedValue());
  // '-' alone negates the mouse's move.
  CHECK(t.typeChar('-'));
  CHECK_FALSE(t.hasTypedValue());
  checkNear(t.positions()[0], glm::dvec3(0.5, 0.5 - 200.0 / 300.0, 0.0));
}

TEST_CASE("3D grab moves the pivot under the mouse at its depth", "[ui][transform]") {
  // Looking down -z from (0, 0, 5): at depth 5, one pixel is 2 * 5 * tan(20 deg) / 600 units.
  const PickView front = view3d(0.0, 0.0);
  const double unit = 2.0 * 5.0 * std::tan(glm::radians(20.0)) / 600.0;
  const std::vector<glm::dvec3> start = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  TransformTool t(TransformMode::Grab, 3, front, start, glm::dvec2(400.0, 300.0));
  t.mouseMove(glm::dvec2(500.0, 250.0));
  checkNear(t.positions()[0], start[0] + glm::dvec3(100.0 * unit, 50.0 * unit, 0.0));
  CHECK(100.0 * unit == Approx(0.60662).margin(1e-5));
  CHECK(t.describe() == "Grab: (0.607, 0.303, 0.000)");
  CHECK(t.setAxis(AxisConstraint::Z));  // allowed in 3D; the mouse moved across z only
  checkNear(t.positions()[1], start[1]);
  CHECK(t.setAxis(AxisConstraint::Y));
  checkNear(t.positions()[1], start[1] + glm::dvec3(0.0, 50.0 * unit, 0.0));

  // A slanted camera: the moved pivot projects exactly to the mouse.
  const PickView slanted = view3d(0.6, 0.35);
  const std::vector<glm::dvec3> cube = {{0.2, 0.1, 0.4}, {-0.3, 0.5, 0.0}, {0.1, -0.6, 0.2}};
  const glm::dvec3 startPx =
      gc::projectToPixel(slanted.matrices, slanted.viewport, (cube[0] + cube[1] + cube[2]) / 3.0);
  TransformTool s(TransformMode::Grab, 3, slanted, cube, glm::dvec2(startPx));
  s.mouseMove(glm::dvec2(startPx) + glm::dvec2(-70.0, 45.0));
  const std::vector<glm::dvec3> moved = s.positions();
  const glm::dvec3 px = gc::projectToPixel(slanted.matrices, slanted.viewport,
                                           (moved[0] + moved[1] + moved[2]) / 3.0);
  CHECK(px.x == Approx(startPx.x - 70.0).margin(1e-6));
  CHECK(px.y == Approx(startPx.y + 45.0).margin(1e-6));
  CHECK(px.z == Approx(startPx.z).margin(1e-12));
  // Rigid: every point moved by the same vector.
  checkNear(moved[0] - cube[0], moved[2] - cube[2]);
}

TEST_CASE("2D rotate: typed degrees and counter-clockwise mouse turns", "[ui][transform]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> start = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  {
    TransformTool t(TransformMode::Rotate, 2, v, start, glm::dvec2(500.0, 300.0));
    for (char c : std::string("90")) CHECK(t.typeChar(c));
    checkNear(t.positions()[0], glm::dvec3(0.0, 1.0, 0.0));
    checkNear(t.positions()[1], glm::dvec3(0.0, -1.0, 0.0));
    CHECK(t.describe() == "Rotate: 90" + kDeg);
    CHECK_FALSE(t.setAxis(AxisConstraint::X));
    CHECK(t.setAxis(AxisConstraint::Z));  // the plane's own axis: the same turn
    checkNear(t.positions()[0], glm::dvec3(0.0, 1.0, 0.0));
    CHECK(t.describe() == "Rotate Z: 90" + kDeg);
  }
  {
    // Mouse from right of the pivot (400, 300) to above it: a quarter turn counter-clockwise.
    TransformTool t(TransformMode::Rotate, 2, v, start, glm::dvec2(500.0, 300.0));
    t.mouseMove(glm::dvec2(400.0, 200.0));
    checkNear(t.positions()[0], glm::dvec3(0.0, 1.0, 0.0));
    CHECK(t.describe() == "Rotate: 90.0" + kDeg);
    // Keep going round: the angle accumulates past 180 degrees.
    t.mouseMove(glm::dvec2(300.0, 300.0));
    t.mouseMove(glm::dvec2(400.0, 400.0));
    checkNear(t.positions()[0], glm::dvec3(0.0, -1.0, 0.0));
    CHECK(t.describe() == "Rotate: 270.0" + kDeg);
    t.mouseMove(glm::dvec2(400.0, 300.0));  // on the pivot: ignored for the angle
    t.mouseMove(glm::dvec2(500.0, 300.0));
    t.mouseMove(glm::dvec2(400.0, 250.0));
    CHECK(t.describe() == "Rotate: 450.0" + kDeg);
    checkNear(t.positions()[0], glm::dvec3(0.0, 1.0, 0.0));
  }
  {
    TransformTool t(TransformMode::Rotate, 2, v, start, glm::dvec2(500.0, 300.0));
    t.mouseMove(glm::dvec2(500.0, 400.0));  // down-right: 45 degrees clockwise
    const double h = std::sqrt(0.5);
    checkNear(t.positions()[0], glm::dvec3(h, -h, 0.0));
    CHECK(t.describe() == "Rotate: -45.0" + kDeg);
  }
}

TEST_CASE("3D rotate about an axis matches the screen motion from either side", "[ui][transform]") {
  const std::vector<glm::dvec3> start = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  {
    // From +z, Z points at the viewer: counter-clockwise on screen is +90 about Z.
    TransformTool t(TransformMode::Rotate, 3, view3d(0.0, 0.0), start, glm::dvec2(500.0, 300.0));
    CHECK(t.setAxis(AxisConstraint::Z));
    t.mouseMove(glm::dvec2(400.0, 200.0));
    checkNear(t.positions()[0], glm::dvec3(0.0, 1.0, 0.0));
    CHECK(t.describe() == "Rotate Z: 90.0" + kDeg);
  }
  {
    // From -z the screen's right is world -x; the same motion carries (-1, 0, 0) to the top,
    // which is -90 about Z.
    const PickView back = view3d(glm::pi<double>(), 0.0);
    TransformTool t(TransformMode::Rotate, 3, back, start, glm::dvec2(500.0, 300.0));
    CHECK(t.setAxis(AxisConstraint::Z));
    t.mouseMove(glm::dvec2(400.0, 200.0));
    checkNear(t.positions()[1], glm::dvec3(0.0, 1.0, 0.0));
    checkNear(t.positions()[0], glm::dvec3(0.0, -1.0, 0.0));
    CHECK(t.describe() == "Rotate Z: -90.0" + kDeg);
    // No axis: about the view axis toward the viewer (-z here), the same on screen.
    CHECK(t.setAxis(AxisConstraint::Z));
    checkNear(t.positions()[1], glm::dvec3(0.0, 1.0, 0.0));
    CHECK(t.describe() == "Rotate: 90.0" + kDeg);
    // Typed: right-hand about the view axis (-z): 90 carries (1, 0, 0) to (0, -1, 0).
    CHECK(t.typeChar('9'));
    CHECK(t.typeChar('0'));
    checkNear(t.positions()[0], glm::dvec3(0.0, -1.0, 0.0));
  }
  {
    // Typed about X: right-hand rule, (0, 1, 0) -> (0, 0, 1).
    const std::vector<glm::dvec3> ys = {{0.0, 1.0, 0.0}, {0.0, -1.0, 0.0}};
    TransformTool t(TransformMode::Rotate, 3, view3d(0.6, 0.35), ys, glm::dvec2(100.0, 100.0));
    CHECK(t.setAxis(AxisConstraint::X));
    for (char c : std::string("90")) t.typeChar(c);
    checkNear(t.positions()[0], glm::dvec3(0.0, 0.0, 1.0));
    checkNear(t.positions()[1], glm::dvec3(0.0, 0.0, -1.0));
    CHECK(t.describe() == "Rotate X: 90" + kDeg);
  }
}

TEST_CASE("scale by the mouse's distance ratio to the pivot, per axis, typed", "[ui][transform]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> start = {{1.0, 1.0, 0.0}, {-1.0, -1.0, 0.0}};
  TransformTool t(TransformMode::Scale, 2, v, start, glm::dvec2(500.0, 300.0));
  t.mouseMove(glm::dvec2(400.0, 150.0));  // 150 px from the pivot, started 100 px away
  checkNear(t.positions()[0], glm::dvec3(1.5, 1.5, 0.0));
  checkNear(t.positions()[1], glm::dvec3(-1.5, -1.5, 0.0));
  CHECK(t.describe() == "Scale: 1.500");
  CHECK_FALSE(t.setAxis(AxisConstraint::Z));
  CHECK(t.setAxis(AxisConstraint::X));
  checkNear(t.positions()[0], glm::dvec3(1.5, 1.0, 0.0));
  CHECK(t.describe() == "Scale X: 1.500");
  CHECK(t.typeChar('2'));
  checkNear(t.positions()[0], glm::dvec3(2.0, 1.0, 0.0));
  CHECK(t.setAxis(AxisConstraint::X));
  CHECK(t.typeChar('-'));
  checkNear(t.positions()[0], glm::dvec3(-2.0, -2.0, 0.0));
  CHECK(t.describe() == "Scale: -2");

  // Started on the pivot: distances are measured against 1 px.
  TransformTool near(TransformMode::Scale, 2, v, start, glm::dvec2(400.0, 300.0));
  near.mouseMove(glm::dvec2(403.0, 300.0));
  checkNear(near.positions()[0], glm::dvec3(3.0, 3.0, 0.0));

  // 3D: uniform in all three coordinates about the centroid.
  const std::vector<glm::dvec3> box = {{1.0, 2.0, 3.0}, {3.0, 2.0, 1.0}};
  TransformTool s(TransformMode::Scale, 3, view3d(0.6, 0.35), box, glm::dvec2(0.0));
  CHECK(s.typeChar('.'));
  CHECK(s.typeChar('5'));
  checkNear(s.pivot(), glm::dvec3(2.0, 2.0, 2.0));
  checkNear(s.positions()[0], glm::dvec3(1.5, 2.0, 2.5));
  CHECK(s.setAxis(AxisConstraint::Z));
  checkNear(s.positions()[0], glm::dvec3(1.0, 2.0, 2.5));
  CHECK(s.describe() == "Scale Z: .5");
}

TEST_CASE("transform tool refuses bad dimensions, positions and viewports", "[ui][transform]") {
  const PickView v = view2d();
  const std::vector<glm::dvec3> ok = {{0.0, 0.0, 0.0}};
  CHECK(gc::test::invalidInputMessage([&] {
          TransformTool(TransformMode::Grab, 4, v, ok, glm::dvec2(0.0));
        }) == "transform: dimension 4 is not 2 or 3");
  const std::vector<glm::dvec3> bad = {{0.0, 0.0, 0.0}, {NAN, 0.0, 0.0}};
  CHECK(gc::test::invalidInputMessage([&] {
          TransformTool(TransformMode::Rotate, 2, v, bad, glm::dvec2(0.0));
        }) == "transform: start position 1 is not finite");
  PickView empty = v;
  empty.viewport.height = 0;
  CHECK(gc::test::invalidInputMessage([&] {
          TransformTool(TransformMode::Scale, 2, empty, ok, glm::dvec2(0.0));
        }) == "transform: the viewport is empty");
  // Nothing selected: nothing moves, the pivot is the origin.
  TransformTool none(TransformMode::Grab, 3, view3d(0.6, 0.35), {}, glm::dvec2(10.0));
  none.mouseMove(glm::dvec2(200.0));
  CHECK(none.positions().empty());
  checkNear(none.pivot(), glm::dvec3(0.0));
}
