// `greencage render`: a scene drawn headless (OSMesa or EGL) into a PNG.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/image_size.h"
#include "core/errors.h"
#include "core/scene_deformation.h"
#include "core/scene_file.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "render/gpu_deformer.h"
#include "render/scene_renderer.h"

namespace gc {
namespace {

struct RenderOptions {
  std::string scene, out, size = "960x720", view, deformOn = "auto", glBackend = "auto";
  bool distortion = false, histogram = false;
};

/// Software GL (llvmpipe, softpipe) runs vertex shaders on one thread: there the CPU path plus an
/// upload is faster than the GPU deformation (DESIGN.md, measured on the reference machine).
bool isSoftwareRenderer(const std::string& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "Software", "swrast"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

int runRender(const RenderOptions& opt) {
  if (opt.deformOn != "auto" && opt.deformOn != "cpu" && opt.deformOn != "gpu")
    throw InvalidInput("--deform-on must be auto, cpu or gpu");
  const glm::ivec2 size = parseImageSize(opt.size);
  Scene scene = loadScene(opt.scene);
  if (!opt.view.empty()) scene.view = parseViewMode(opt.view);
  if (opt.distortion) scene.display.distortion = true;
  if (opt.histogram) scene.display.histogram = true;
  const bool withDistortion = scene.display.distortion || scene.display.histogram;

  std::unique_ptr<GlContext> context = createHeadlessContext(opt.glBackend);
  const std::string renderer = loadGl(*context);
  Framebuffer target(size.x, size.y);
  SceneRenderer sceneRenderer;
  if (!sceneRenderer.hasText())
    std::fprintf(stderr, "greencage: warning: %s\n", sceneRenderer.textWarning().c_str());

  std::vector<ViewMode> methods;
  if (scene.view != ViewMode::Mvc) methods.push_back(ViewMode::Green);
  if (scene.view != ViewMode::Green) methods.push_back(ViewMode::Mvc);
  bool useGpu = opt.deformOn == "gpu" || (opt.deformOn == "auto" && !isSoftwareRenderer(renderer));

  FrameInput frame;
  frame.scene = &scene;
  std::vector<std::unique_ptr<SceneDeformation>> deformations;
  std::vector<DeformedModel> models(methods.size());
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string name = methods[m] == ViewMode::Green ? "green" : "mvc";
    deformations.push_back(std::make_unique<SceneDeformation>(scene, name, withDistortion, BindOptions{}));
    const std::size_t coeffs = scene.dim == 2 ? deformations[m]->deformer2()->numCoefficients()
                                              : deformations[m]->deformer3()->numCoefficients();
    std::string why;
    if (useGpu && !GpuDeformer::fits(scene.model.positions.size(), coeffs, &why)) {
      std::fprintf(stderr, "greencage: %s; deforming on the CPU instead\n", why.c_str());
      useGpu = false;
    }
  }
  for (std::size_t m = 0; m < methods.size(); ++m) {
    if (!useGpu || withDistortion) models[m] = deformations[m]->evaluate(scene);
    ModelFrame& mf = methods[m] == ViewMode::Green ? frame.green : frame.mvc;
    if (!useGpu) mf.positions = &models[m].positions;
    if (withDistortion) mf.distortion = &models[m].distortion;
  }
  std::vector<std::unique_ptr<GpuDeformer>> gpu;
  if (useGpu) {
    sceneRenderer.prepare(scene);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const unsigned buffer = sceneRenderer.modelBuffers(methods[m]).positionBuffer();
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
  sceneRenderer.render(frame, target);
  writePngFile(opt.out, target.read());
  std::fprintf(stderr, "greencage: rendered %s (%s, deformation on the %s) -> %s\n",
               scene.name.c_str(), renderer.c_str(), useGpu ? "GPU" : "CPU", opt.out.c_str());
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene (a .json scene file or demo:NAME) headless into a PNG.");
  cmd->add_option("scene", opt->scene, "Scene file or demo:NAME")->required();
  cmd->add_option("--out", opt->out, "Output PNG")->required();
  cmd->add_option("--size", opt->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--view", opt->view, "green, mvc or side-by-side (default: the scene's)");
  cmd->add_flag("--distortion", opt->distortion, "Colour the model by sigma_max/sigma_min");
  cmd->add_flag("--histogram", opt->histogram, "Draw the distortion histogram");
  cmd->add_option("--deform-on", opt->deformOn,
                  "auto (the faster path for this GL), cpu or gpu")->capture_default_str();
  cmd->add_option("--gl-backend", opt->glBackend, "auto, osmesa or egl")->capture_default_str();
  return {cmd, [opt] { return runRender(*opt); }};
}

}  // namespace gc
