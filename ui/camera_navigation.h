// The camera tool: orbit (3D), pan and zoom from mouse drags and the wheel, as pure functions of
// the camera at the start of the drag (no UI, tested in tests/ui/).
#pragma once

#include <glm/glm.hpp>

#include "render/camera.h"

namespace gc {

/// The camera after orbiting by a drag of `delta` window pixels from `start`: yaw follows x, pitch
/// follows y (0.008 radians a pixel), pitch kept within +-1.55 radians.
Camera orbitCamera(const Camera& start, glm::dvec2 delta);

/// The camera after panning by a drag of `delta` window pixels from `start` in a view of
/// `viewWidth` x `viewHeight` pixels: the content follows the mouse (2D: by the world size of a
/// pixel; 3D: in the view plane through the target).
Camera panCamera(const Camera& start, int dim, glm::dvec2 delta, int viewWidth, int viewHeight);

/// The camera after `wheel` notches (positive: in, by 0.88 a notch). 3D: the distance to the
/// target; 2D: the view height, keeping `anchor` (the world point under the cursor) in place.
Camera zoomCamera(const Camera& camera, int dim, double wheel, glm::dvec2 anchor);

}  // namespace gc
