// Cameras for picking and tool tests: a 2D orthographic view and a 3D orbit view as PickViews.
#pragma once

#include "render/camera.h"
#include "ui/picking.h"

namespace gc::test {

/// 2D: the origin at the viewport's centre, 2 world units over the viewport's height.
inline PickView orthoPickView(const Viewport& viewport) {
  Camera camera;
  camera.center = glm::dvec2(0.0);
  camera.viewHeight = 2.0;
  PickView v;
  v.viewport = viewport;
  v.matrices = viewMatrices(camera, 2, v.viewport.aspect());
  return v;
}

/// 3D: an orbit camera around the origin (40 degrees field of view).
inline PickView orbitPickView(double yaw, double pitch, double distance, const Viewport& viewport) {
  Camera camera;
  camera.target = glm::dvec3(0.0);
  camera.distance = distance;
  camera.yaw = yaw;
  camera.pitch = pitch;
  camera.fovY = 40.0;
  PickView v;
  v.viewport = viewport;
  v.matrices = viewMatrices(camera, 3, v.viewport.aspect());
  return v;
}

}  // namespace gc::test
