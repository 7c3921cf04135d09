// The floor of drawing a mesh: what no renderer of it can beat in the same context and size.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.h"

namespace gc {

/// Median milliseconds, over `frames` frames, of drawing `triangles` of `positions` in one flat
/// colour (position only, depth-tested, no blending, no lines, no culling) into a width x height framebuffer
/// of the current context, with glFinish after each; the positions are uploaded once, before the
/// timed frames. Needs a current GL context with GL loaded.
double plainDrawMilliseconds(const std::vector<glm::dvec3>& positions,
                             const std::vector<std::array<int, 3>>& triangles,
                             const ViewMatrices& matrices, int width, int height, int frames);

}  // namespace gc
