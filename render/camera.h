// View and projection matrices from a scene Camera: 2D orthographic, 3D orbit; framing a box.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/scene/scene.h"

namespace gc {

/// A rectangle of a frame in pixels, top-down like Image: (x, y) is its top-left pixel.
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  double aspect() const { return height > 0 ? double(width) / height : 1.0; }
  /// The bottom-left y that glViewport wants, in a frame `frameHeight` pixels high.
  int glY(int frameHeight) const { return frameHeight - y - height; }
};

/// World -> view -> clip transforms of one camera.
struct ViewMatrices {
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  glm::dvec3 eye{0.0};  ///< camera position (3D); (center, 1) in 2D
  bool orthographic = false;
};

/// The eye of the 3D orbit camera: target + distance * (cos p sin y, sin p, cos p cos y), y up,
/// with the pitch p clamped just inside +-90 degrees.
glm::dvec3 orbitEye(const Camera& camera);

/// Matrices for `dim` 2 (orthographic: camera.center, camera.viewHeight world units from bottom to
/// top, width = viewHeight * aspect; x right, y up) or 3 (perspective orbit camera looking at
/// camera.target, vertical field of view camera.fovY degrees, near/far 0.01/100 x distance).
/// `aspect` is the viewport's width / height. Throws InvalidInput for another dim.
ViewMatrices viewMatrices(const Camera& camera, int dim, double aspect);

/// A copy of `camera` framing the axis-aligned box [lo, hi] with `margin` (>= 1) around it:
/// 2D sets center and viewHeight so the box fits both ways; 3D sets target to the box centre and
/// the smallest distance at which all eight corners are inside the view (yaw, pitch, fovY kept).
/// An empty box (lo > hi in any axis) returns the camera unchanged; a flat one is padded.
Camera frameBounds(const Camera& camera, int dim, const glm::dvec3& lo, const glm::dvec3& hi,
                   double aspect, double margin = 1.1);

/// A copy of `camera` framing the points themselves (tighter than their box in 3D, whose corners
/// stick out beyond a rounded or bent shape). 2D: as frameBounds of their box. 3D: the target is
/// the box centre moved across the view direction to the middle of the points' extent along the
/// view's right and up axes (so a centrally symmetric set keeps its centre), and the distance the
/// smallest at which every point is inside the view with `margin` (yaw, pitch, fovY kept).
/// Non-finite points are skipped; none left returns the camera unchanged.
Camera framePoints(const Camera& camera, int dim, const std::vector<glm::dvec3>& points,
                   double aspect, double margin = 1.1);

/// Where world point `p` lands in `viewport`: (x, y) in top-down frame pixels (continuous; the
/// pixel is the floor) and z the window depth in [0, 1]. Points behind a 3D camera get z < 0.
glm::dvec3 projectToPixel(const ViewMatrices& matrices, const Viewport& viewport,
                          const glm::dvec3& p);

}  // namespace gc
