// Orbit, pan and zoom.
#include "ui/camera_navigation.h"

#include <algorithm>
#include <cmath>

namespace gc {

Camera orbitCamera(const Camera& start, glm::dvec2 delta) {
  Camera c = start;
  c.yaw = start.yaw - delta.x * 0.008;
  c.pitch = std::clamp(start.pitch + delta.y * 0.008, -1.55, 1.55);
  return c;
}

Camera panCamera(const Camera& start, int dim, glm::dvec2 delta, int viewWidth, int viewHeight) {
  Camera c = start;
  const double h = std::max(1, viewHeight);
  if (dim == 2) {
    const double perPixel = start.viewHeight / h;
    c.center = start.center + glm::dvec2(-delta.x, delta.y) * perPixel;
  } else {
    const ViewMatrices m = viewMatrices(start, 3, double(viewWidth) / h);
    const glm::dvec3 right(m.view[0][0], m.view[1][0], m.view[2][0]);
    const glm::dvec3 up(m.view[0][1], m.view[1][1], m.view[2][1]);
    const double perPixel = 2.0 * start.distance * std::tan(glm::radians(start.fovY) / 2.0) / h;
    c.target = start.target + (-delta.x * right + delta.y * up) * perPixel;
  }
  return c;
}

Camera zoomCamera(const Camera& camera, int dim, double wheel, glm::dvec2 anchor) {
  Camera c = camera;
  const double factor = std::pow(0.88, wheel);
  if (dim == 3) {
    c.distance = std::clamp(camera.distance * factor, 1e-6, 1e9);
    return c;
  }
  c.viewHeight = std::clamp(camera.viewHeight * factor, 1e-9, 1e12);
  c.center = anchor + (camera.center - anchor) * factor;
  return c;
}

}  // namespace gc
