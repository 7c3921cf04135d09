// One scene rendered offscreen the way `greencage render` does it: bind the methods the view needs,
// deform on the CPU or the GPU, draw, read the pixels back.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "core/io/image.h"
#include "core/scene/scene.h"
#include "render/scene_renderer.h"

namespace gc {

enum class DeformOn { Auto, Cpu, Gpu };

/// "auto", "cpu", "gpu" -> DeformOn (InvalidInput otherwise).
DeformOn parseDeformOn(const std::string& name);

/// Software GL (llvmpipe, softpipe) runs vertex shaders on one thread: there the CPU deformation
/// plus an upload is faster than the GPU path (measured on the reference machine: about 100-130
/// ms for the vertex stage of 173K points against about 20 ms on the CPU with two threads).
bool isSoftwareRenderer(const std::string& rendererString);

struct OffscreenFrame {
  Image image;
  bool deformedOnGpu = false;
  std::string note;  ///< why the GPU path was not taken, when it was asked for but not possible
};

/// Renders `scene` at `size` with `renderer` (current context, GL loaded; `rendererString` as
/// loadGl returned it). Auto picks the GPU on hardware GL and the CPU on software GL; both fall back
/// to the CPU, with a note, when the coordinates do not fit the GPU's limits.
OffscreenFrame renderOffscreen(const Scene& scene, SceneRenderer& renderer,
                               const std::string& rendererString, glm::ivec2 size, DeformOn deformOn);

}  // namespace gc
