// The camera tool: orbit turns and clamps, pan makes the content follow the mouse, zoom keeps the
// point under the cursor.
#include <catch2/catch.hpp>

#include "ui/camera_navigation.h"

using namespace gc;

namespace {

glm::dvec2 pixelOf(const Camera& c, int dim, const Viewport& v, const glm::dvec3& p) {
  return glm::dvec2(projectToPixel(viewMatrices(c, dim, v.aspect()), v, p));
}

}  // namespace

TEST_CASE("orbiting turns with the drag and keeps the pitch short of the poles", "[ui][camera]") {
  Camera start;
  start.yaw = 0.2;
  start.pitch = 0.1;
  const Camera turned = orbitCamera(start, {10.0, -5.0});
  CHECK(turned.yaw == Approx(0.2 - 0.08));
  CHECK(turned.pitch == Approx(0.1 - 0.04));
  CHECK(orbitCamera(start, {0.0, 1e4}).pitch == Approx(1.55));
  CHECK(orbitCamera(start, {0.0, -1e4}).pitch == Approx(-1.55));
  CHECK(turned.distance == start.distance);
}

TEST_CASE("panning moves the content with the mouse, 2D and 3D", "[ui][camera]") {
  const Viewport view{0, 0, 400, 300};
  const glm::dvec2 drag(25.0, -40.0);
  {
    Camera start;
    start.center = {3.0, 4.0};
    start.viewHeight = 6.0;
    const glm::dvec3 p(3.5, 4.5, 0.0);
    const glm::dvec2 before = pixelOf(start, 2, view, p);
    const glm::dvec2 after = pixelOf(panCamera(start, 2, drag, view.width, view.height), 2, view, p);
    CHECK(after.x == Approx(before.x + drag.x));
    CHECK(after.y == Approx(before.y + drag.y));
  }
  {
    Camera start;
    start.target = {1.0, 2.0, -1.0};
    start.distance = 5.0;
    start.yaw = 0.4;
    start.pitch = 0.3;
    const glm::dvec2 before = pixelOf(start, 3, view, start.target);
    const Camera panned = panCamera(start, 3, drag, view.width, view.height);
    const glm::dvec2 after = pixelOf(panned, 3, view, start.target);
    CHECK(after.x == Approx(before.x + drag.x));
    CHECK(after.y == Approx(before.y + drag.y));
    CHECK(panned.distance == start.distance);
  }
}

TEST_CASE("zooming scales the view and keeps the anchor in place", "[ui][camera]") {
  const Viewport view{0, 0, 400, 300};
  Camera start;
  start.center = {0.0, 0.0};
  start.viewHeight = 10.0;
  const glm::dvec2 anchor(2.0, -1.0);
  const Camera in = zoomCamera(start, 2, 2.0, anchor);
  CHECK(in.viewHeight == Approx(10.0 * 0.88 * 0.88));
  const glm::dvec3 a(anchor, 0.0);
  const glm::dvec2 before = pixelOf(start, 2, view, a), after = pixelOf(in, 2, view, a);
  CHECK(after.x == Approx(before.x));
  CHECK(after.y == Approx(before.y));
  Camera orbit;
  orbit.distance = 4.0;
  CHECK(zoomCamera(orbit, 3, -1.0, {}).distance == Approx(4.0 / 0.88));
  CHECK(zoomCamera(orbit, 3, 1e6, {}).distance == Approx(1e-6));
}
