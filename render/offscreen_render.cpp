// Offscreen rendering of a scene with CPU or GPU deformation.
#include "render/offscreen_render.h"

#include <memory>
#include <vector>

#include "core/scene/bind_job.h"
#include "render/framebuffer.h"

namespace gc {

OffscreenFrame renderOffscreen(const Scene& scene, SceneRenderer& renderer,
                               const std::string& rendererString, glm::ivec2 size,
                               DeformOn deformOn) {
  Framebuffer target(size.x, size.y);
  OffscreenFrame result;
  const bool withDistortion = scene.display.distortion || scene.display.histogram;
  bool useGpu = wantsGpu(deformOn, rendererString);

  // Bind every shown method (each bind uses every core), then pose.
  std::vector<std::unique_ptr<MethodDeformation>> deformations;
  for (const std::string& method : scene.view) {
    BindJob job(scene, method, withDistortion, 0, Precision::Double);
    job.wait();
    job.rethrowError();
    if (job.outsidePoints() > 0)
      result.warnings.push_back(
          outsideCageWarning(method, job.outsidePoints(), scene.model.positions.size()) +
          (methodInfo(method).supportsExitFaces ? " (set \"exit_faces\" in the scene)" : ""));
    std::string note;
    deformations.push_back(std::make_unique<MethodDeformation>(job.take(), scene, useGpu, &note));
    if (!note.empty()) result.note = note;
  }
  // One path for all shown methods: the CPU when any of them does not fit the GPU.
  if (useGpu)
    for (const auto& d : deformations) useGpu = useGpu && d->onGpu();
  if (!useGpu)
    for (auto& d : deformations) d->deformOnCpu();
  FrameInput frame;
  frame.scene = &scene;
  for (auto& d : deformations) {
    d->evaluate(scene, &renderer, false, withDistortion);
    frame.gpuPositions =
        d->fill(frame.of(d->method()), scene.model.positions.size(), withDistortion) ||
        frame.gpuPositions;
    if (withDistortion)
      if (const std::vector<float>* values = frame.of(d->method()).distortion)
        result.distortion.emplace_back(d->method(), summarizeDistortion(*values));
  }
  renderer.render(frame, target);
  result.image = target.read();
  result.deformedOnGpu = useGpu;
  return result;
}

}  // namespace gc
