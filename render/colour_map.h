// Perceptual colour map for distortion values (viridis control points, linear in between).
#pragma once

#include <glm/glm.hpp>

namespace gc {

/// Colour of t in [0, 1] (clamped) on the viridis map, RGB in [0, 1].
glm::vec3 viridis(double t);

/// Colour of a distortion ratio sigma_max/sigma_min on a log scale from 1 to maxRatio (default 10).
glm::vec3 distortionColour(double ratio, double maxRatio = 10.0);

}  // namespace gc
