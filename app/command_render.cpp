// `greencage render`: a scene drawn headless (OSMesa or EGL) into a PNG.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "app/image_size.h"
#include "core/deform/block_binding.h"
#include "core/deform/distortion_summary.h"
#include "core/io/image.h"
#include "core/io/output_files.h"
#include "core/scene/scene_deformation.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_from_files.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"
#include "core/util/memory_budget.h"
#include "render/gl_context.h"
#include "render/offscreen_render.h"
#include "render/scene_renderer.h"

namespace gc {
namespace {

struct RenderOptions {
  std::vector<std::string> scene;  ///< a scene file or demo:NAME, or a model and its cage
  std::string out, size = "960x720", view, deformOn = "auto", glBackend = "auto", maxMemory;
  bool distortion = false, histogram = false;
  std::optional<double> meshSize;
};

/// The coefficients per model point of `method` for the scene's rest cage.
std::size_t sceneCoefficients(const Scene& scene, const std::string& method) {
  const MethodOptions mopt = methodOptionsFor(scene, method);
  return scene.dim == 2
             ? coefficientCount(*makeDeformationMethod<2>(method, mopt), scene.restCage2)
             : coefficientCount(*makeDeformationMethod<3>(method, mopt), scene.restCage3);
}

/// Refuses a render whose bindings (double coordinates, and gradients for distortion, per method
/// shown) and images do not fit the memory budget.
void checkRenderMemory(const Scene& scene, glm::ivec2 size, const std::string& maxMemory) {
  const bool gradients = scene.display.distortion || scene.display.histogram;
  const std::size_t n = scene.model.positions.size();
  MemoryEstimate memory;
  for (const std::string& method : scene.view) {
    const std::size_t nc = sceneCoefficients(scene, method);
    memory.add(method + " coordinates" + (gradients ? " and gradients" : "") + " (" +
                   std::to_string(n) + " points x " + std::to_string(nc) + " coefficients)",
               boundBytes(n, nc, scene.dim, gradients) / 2);
    memory.add(method + " deformed model", double(n) * (sizeof(glm::dvec3) + 9 * 8.0));
  }
  memory.add("images", 3.0 * size.x * size.y * 4);
  checkMemory(memory, maxMemory, "render");
}

int runRender(const RenderOptions& opt) {
  parseDeformOn(opt.deformOn);  // refuse a bad value before any work
  const glm::ivec2 size = parseImageSize(opt.size);
  Scene scene = sceneFromFiles(opt.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "greencage: warning: %s\n", w.c_str());
  if (!sceneHasCage(scene))
    throw InvalidInput(opt.scene.front() + ": the scene has no cage to deform with (name its cage)");
  {
    // The rest cage, which the coordinates are bound to (a deformed cage may fold: the paper's
    // twisted bar does).
    const std::string cageName = !scene.cagePath.empty() ? scene.cagePath
                                 : opt.scene.size() > 1  ? opt.scene[1]
                                                         : scene.name + "'s rest cage";
    const std::string w = scene.dim == 2 ? selfIntersectionWarning(scene.restCage2, cageName)
                                         : selfIntersectionWarning(scene.restCage3, cageName);
    if (!w.empty()) std::fprintf(stderr, "greencage: warning: %s\n", w.c_str());
  }
  if (!opt.view.empty()) {
    scene.view = parseView(opt.view);
    checkView(scene.view, scene.dim);
  }
  if (opt.meshSize) scene.meshSize = opt.meshSize;
  if (opt.distortion) scene.display.distortion = true;
  if (opt.histogram) scene.display.histogram = true;
  checkRenderMemory(scene, size, opt.maxMemory);
  std::unique_ptr<GlContext> context = createHeadlessContext(opt.glBackend);
  const std::string renderer = loadGl(*context);
  SceneRenderer sceneRenderer;
  if (!sceneRenderer.hasText())
    std::fprintf(stderr, "greencage: warning: %s\n", sceneRenderer.textWarning().c_str());

  const OffscreenFrame result =
      renderOffscreen(scene, sceneRenderer, renderer, size, parseDeformOn(opt.deformOn));
  for (const std::string& warning : result.warnings)
    std::fprintf(stderr, "greencage: warning: %s\n", warning.c_str());
  if (!result.note.empty()) std::fprintf(stderr, "greencage: %s\n", result.note.c_str());
  if (!sceneRenderer.textureWarning().empty())
    std::fprintf(stderr, "greencage: warning: %s\n", sceneRenderer.textureWarning().c_str());
  // The distortion figures per shown method, on standard output (standard error when the PNG
  // goes there).
  for (const auto& [method, summary] : result.distortion)
    std::fprintf(opt.out == "-" ? stderr : stdout, "%s\n",
                 distortionSummaryLine(method, summary).c_str());
  OutputFiles outputs;
  const std::string png = encodePng(result.image);
  outputs.open(opt.out).write(png.data(), static_cast<std::streamsize>(png.size()));
  outputs.commit();
  std::fprintf(stderr, "greencage: rendered %s (%s, deformation on the %s) -> %s\n",
               scene.name.c_str(), renderer.c_str(), result.deformedOnGpu ? "GPU" : "CPU",
               outputName(opt.out).c_str());
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene (a .json scene file or demo:NAME) headless into a PNG.");
  cmd->add_option("scene", opt->scene,
                  "Scene file or demo:NAME, or a model and its cage (a picture is clipped to it)")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--out", opt->out, "Output PNG ('-': standard output)")->required();
  cmd->add_option("--size", opt->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--view", opt->view,
                  "A method (" + knownMethodNames() +
                      "), side-by-side, or 2-4 methods separated by commas (default: the scene's)");
  cmd->add_flag("--distortion", opt->distortion,
                "Colour the model by sigma_max/sigma_min (and print each shown method's max and "
                "median of it)");
  cmd->add_flag("--histogram", opt->histogram,
                "Draw the distortion histogram (and print the figures as --distortion does)");
  addMeshSizeOption(cmd, opt->meshSize);
  cmd->add_option("--deform-on", opt->deformOn, "auto (the faster path for this GL), cpu or gpu")
      ->capture_default_str();
  cmd->add_option("--gl-backend", opt->glBackend, "auto, osmesa or egl")->capture_default_str();
  addMaxMemoryOption(cmd, opt->maxMemory);
  return {cmd, [opt] { return runRender(*opt); }};
}

}  // namespace gc
