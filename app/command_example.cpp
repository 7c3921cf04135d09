// `greencage example`: the paper's twisted bar (figure 8) as a batch job, Green beside MVC, with
// distortion statistics and every input and output written as files.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "core/deform/cage_deformer.h"
#include "core/deform/distortion.h"
#include "core/geometry/procedural_shapes.h"
#include "core/io/image.h"
#include "core/io/obj_io.h"
#include "core/io/output_files.h"
#include "core/io/points_io.h"
#include "core/scene/scene.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"
#include "render/gl_context.h"
#include "render/offscreen_render.h"

namespace gc {
namespace {

struct ExampleOptions {
  std::string out = "greencage-example";
  int threads = 0;
};

void writeBytes(OutputFiles& outputs, const std::string& path, const std::string& bytes) {
  outputs.openFile(path).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void writeObj(OutputFiles& outputs, const std::string& path, const Cage3& mesh,
              const std::vector<glm::dvec3>& positions) {
  writeBytes(outputs, path, encodePlainObj(positions, mesh.faces));
}

/// Creates `folder` and the missing folders above it; remove() takes back the ones it created
/// (when they are still empty), so that a failed job leaves no new folder.
class CreatedFolders {
 public:
  explicit CreatedFolders(const std::string& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (fs::path p = fs::path(folder).lexically_normal(); !p.empty() && !fs::exists(p, ec);
         p = p.parent_path()) {
      created_.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(folder, ec);
    if (ec) {
      remove();
      throw IoError(folder + ": cannot create the folder: " + ec.message());
    }
  }
  void keep() { created_.clear(); }
  void remove() {
    std::error_code ec;
    for (const auto& p : created_) std::filesystem::remove(p, ec);  // deepest first; empty only
    created_.clear();
  }
  ~CreatedFolders() { remove(); }

 private:
  std::vector<std::filesystem::path> created_;
};

int runExample(const ExampleOptions& opt) {
  namespace fs = std::filesystem;
  CreatedFolders folders(opt.out);
  OutputFiles outputs;
  const double length = 8.0;
  const Cage3 bar = makeBoxCage({0, -0.5, -0.5}, {length, 0.5, 0.5}, {64, 8, 8});
  const Cage3 cage = makeBoxCage({-0.1, -0.6, -0.6}, {length + 0.1, 0.6, 0.6}, {4, 1, 1});
  Cage3 twisted = cage;
  twistAboutX(twisted.vertices, -0.1, length + 0.1, 1.0);  // 2 pi in four quarter turns
  const std::string dir = fs::path(opt.out).string() + "/";
  writeObj(outputs, dir + "bar.obj", bar, bar.vertices);
  writeObj(outputs, dir + "cage.obj", cage, cage.vertices);
  writeObj(outputs, dir + "cage_twisted.obj", twisted, twisted.vertices);
  std::printf(
      "The twisted bar of Lipman et al. 2008, figure 8: a %zu-vertex bar in a %zu-vertex "
      "cage, twisted by 2 pi in four quarter turns.\n",
      bar.numVertices(), cage.numVertices());
  for (const std::string& method : sideBySideMethods()) {
    CageDeformer<3> deformer(makeDeformationMethod<3>(method, {}));
    BindOptions bind;
    bind.threads = opt.threads;
    bind.gradients = true;
    deformer.bind(cage, bar.vertices, bind);
    std::vector<glm::dvec3> out(bar.numVertices());
    std::vector<glm::dmat3> J(bar.numVertices());
    deformer.deform(twisted, out.data());
    deformer.jacobians(twisted, J.data());
    std::vector<double> ratios(J.size());
    for (std::size_t i = 0; i < J.size(); ++i) ratios[i] = distortionRatio(J[i]);
    writeObj(outputs, dir + "bar_" + method + ".obj", bar, out);
    writeTable(outputs.openFile(dir + "distortion_" + method + ".txt"), ratios.data(),
               ratios.size(), 1, ' ');
    std::vector<double> sorted = ratios;
    std::sort(sorted.begin(), sorted.end());
    std::printf("  %-5s bind %.3f s, sigma_max/sigma_min median %.3f, max %.3f -> %sbar_%s.obj\n",
                method.c_str(),
                deformer.stats().seconds,
                sorted[sorted.size() / 2], sorted.back(), dir.c_str(), method.c_str());
  }
  // A picture of both results, when a headless GL context can be opened.
  try {
    Scene scene;
    scene.dim = 3;
    scene.name = "twisted bar";
    scene.model.positions = bar.vertices;
    scene.model.triangles = bar.faces;
    scene.restCage3 = cage;
    scene.deformedCage3 = twisted;
    scene.view = sideBySideMethods();
    scene.display.distortion = true;
    scene.camera.yaw = 0.25;
    scene.camera.pitch = 0.35;
    scene.camera.fovY = 28.0;
    std::unique_ptr<GlContext> context = createHeadlessContext("auto");
    const std::string rendererString = loadGl(*context);
    SceneRenderer renderer;
    writeBytes(
        outputs, dir + "bar_side_by_side.png",
        encodePng(
            renderOffscreen(scene, renderer, rendererString, {1280, 720}, DeformOn::Auto).image));
    std::printf("  picture: %sbar_side_by_side.png (Green above MVC, coloured by distortion)\n",
                dir.c_str());
  } catch (const GlUnavailable& e) {
    std::printf("  (no picture: %s)\n", e.what());
  }
  std::printf(
      "Inputs: %sbar.obj, %scage.obj, %scage_twisted.obj; distortion per vertex in "
      "%sdistortion_{green,mvc}.txt.\nThe same job by hand:\n  greencage deform --cage "
      "%scage.obj --deformed-cage %scage_twisted.obj --mesh %sbar.obj --method green "
      "--distortion-out d.txt --out bar_green.obj\n",
      dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str());
  checkStandardOutput();
  outputs.commit();
  folders.keep();
  return 0;
}

}  // namespace

Command addExampleCommand(CLI::App& app) {
  auto opt = std::make_shared<ExampleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "example",
      "Run a built-in batch job (the paper's twisted bar, figure 8) with both methods and write "
      "every input and output to a folder.");
  cmd->add_option("--out", opt->out, "Output folder")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  return {cmd, [opt] { return runExample(*opt); }};
}

}  // namespace gc
