// Offscreen rendering of a scene with CPU or GPU deformation.
#include "render/offscreen_render.h"

#include <memory>
#include <vector>

#include "core/util/errors.h"
#include "core/scene/scene_deformation.h"
#include "render/framebuffer.h"
#include "render/gpu_deformer.h"

namespace gc {

DeformOn parseDeformOn(const std::string& name) {
  if (name == "auto") return DeformOn::Auto;
  if (name == "cpu") return DeformOn::Cpu;
  if (name == "gpu") return DeformOn::Gpu;
  throw InvalidInput("--deform-on must be auto, cpu or gpu (not '" + name + "')");
}

bool isSoftwareRenderer(const std::string& rendererString) {
  for (const char* name : {"llvmpipe", "softpipe", "Software", "swrast"})
    if (rendererString.find(name) != std::string::npos) return true;
  return false;
}

OffscreenFrame renderOffscreen(const Scene& scene, SceneRenderer& renderer,
                               const std::string& rendererString, glm::ivec2 size,
                               DeformOn deformOn) {
  Framebuffer target(size.x, size.y);
  OffscreenFrame result;
  const bool withDistortion = scene.display.distortion || scene.display.histogram;
  std::vector<ViewMode> methods;
  if (scene.view != ViewMode::Mvc) methods.push_back(ViewMode::Green);
  if (scene.view != ViewMode::Green) methods.push_back(ViewMode::Mvc);
  bool useGpu = deformOn == DeformOn::Gpu ||
                (deformOn == DeformOn::Auto && !isSoftwareRenderer(rendererString));

  std::vector<std::unique_ptr<SceneDeformation>> deformations;
  for (ViewMode m : methods) {
    deformations.push_back(std::make_unique<SceneDeformation>(
        scene, viewModeName(m), withDistortion, BindOptions{}));
    const std::size_t coeffs = scene.dim == 2 ? deformations.back()->deformer2()->numCoefficients()
                                              : deformations.back()->deformer3()->numCoefficients();
    std::string why;
    if (useGpu && !GpuDeformer::fits(scene.model.positions.size(), coeffs, &why)) {
      result.note = why + "; deforming on the CPU instead";
      useGpu = false;
    }
  }
  FrameInput frame;
  frame.scene = &scene;
  std::vector<DeformedModel> models(methods.size());
  for (std::size_t m = 0; m < methods.size(); ++m) {
    if (!useGpu || withDistortion) models[m] = deformations[m]->evaluate(scene);
    ModelFrame& mf = methods[m] == ViewMode::Green ? frame.green : frame.mvc;
    if (!useGpu) mf.positions = &models[m].positions;
    if (withDistortion) mf.distortion = &models[m].distortion;
  }
  std::vector<std::unique_ptr<GpuDeformer>> gpu;
  if (useGpu) {
    renderer.prepare(scene);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const unsigned buffer = renderer.modelBuffers(methods[m]).positionBuffer();
      if (scene.dim == 2) {
        gpu.push_back(std::make_unique<GpuDeformer>(*deformations[m]->deformer2()));
        gpu.back()->deform(*deformations[m]->deformer2(), scene.deformedCage2, buffer);
      } else {
        gpu.push_back(std::make_unique<GpuDeformer>(*deformations[m]->deformer3()));
        gpu.back()->deform(*deformations[m]->deformer3(), scene.deformedCage3, buffer);
      }
    }
    frame.gpuPositions = true;
  }
  renderer.render(frame, target);
  result.image = target.read();
  result.deformedOnGpu = useGpu;
  return result;
}

}  // namespace gc
