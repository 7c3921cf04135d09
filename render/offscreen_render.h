// One scene rendered offscreen the way `greencage render` does it: bind the methods the view shows,
// deform on the CPU or the GPU (MethodDeformation, as the editor does), draw, read the pixels back.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/deform/distortion_summary.h"
#include "core/io/image.h"
#include "core/scene/scene.h"
#include "render/method_deformation.h"
#include "render/scene_renderer.h"

namespace gc {

struct OffscreenFrame {
  Image image;
  bool deformedOnGpu = false;
  std::string note;  ///< why the GPU path was not taken, when it was asked for but not possible
  /// Warnings of the binds, one per shown method that misplaces model points outside the cage
  /// (outsideCageWarning).
  std::vector<std::string> warnings;
  /// With distortion or histogram on: each shown method's distortion figures over the model's
  /// points, in the view's order (the numbers the histogram bins).
  std::vector<std::pair<std::string, DistortionSummary>> distortion;
};

/// Renders `scene` at `size` with `renderer` (current context, GL loaded; `rendererString` as
/// loadGl returned it). Auto picks the GPU on hardware GL and the CPU on software GL; both fall back
/// to the CPU, with a note, when the coordinates do not fit the GPU's limits.
OffscreenFrame renderOffscreen(const Scene& scene, SceneRenderer& renderer,
                               const std::string& rendererString, glm::ivec2 size, DeformOn deformOn);

}  // namespace gc
