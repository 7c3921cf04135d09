// Golden images: every built-in scene x {green, mvc, side-by-side with distortion} rendered
// headless at 320x240, and the paper's three-way comparisons (Green, MVC, Harmonic) at 480x240,
// compared per pixel. On failure the actual frame and a diff image are written to
// golden-failures/ in the build folder. Refresh: GREENCAGE_UPDATE_GOLDEN=1 ctest -R golden
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "core/scene/demo_scenes.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_view.h"
#include "render/gl_context.h"
#include "render/offscreen_render.h"
#include "support/headless_gl.h"

using namespace gc;
namespace fs = std::filesystem;

namespace {

constexpr int kTolerance = 8;                    ///< per channel, 0..255
constexpr double kMaxDifferingFraction = 0.002;  ///< pixels beyond the tolerance (edge rasterisation)

struct Comparison {
  std::size_t differing = 0;
  int worst = 0;
  Image diff;
};

Comparison compare(const Image& a, const Image& b) {
  Comparison c;
  c.diff = Image(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int d = test::pixelDifference(a, b, x, y);
      c.worst = std::max(c.worst, d);
      if (d > kTolerance) ++c.differing;
      std::uint8_t* p = c.diff.pixel(x, y);
      p[0] = std::uint8_t(std::min(255, d * 4));
      p[1] = p[2] = std::uint8_t(d > kTolerance ? 0 : 255 - std::min(255, d * 4));
      p[3] = 255;
    }
  return c;
}

}  // namespace

TEST_CASE("golden images of every built-in scene", "[render][golden]") {
  std::string rendererString;
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip(&rendererString);
  if (!ctx) return;
  SceneRenderer renderer;
  const bool update = std::getenv("GREENCAGE_UPDATE_GOLDEN") != nullptr;
  const fs::path goldenDir = GREENCAGE_GOLDEN_DIR;
  const fs::path failDir = fs::current_path() / "golden-failures";
  // Every scene x {green, mvc, side-by-side with distortion}, and the paper's three-way
  // comparisons (figures 1, 6 and 13, whose two rows are planes-circles and planes-circles-2:
  // Green, MVC, Harmonic, the deformed pictures and circles with the distortion histogram).
  std::vector<std::pair<std::string, std::string>> cases;
  for (const std::string& name : demoSceneNames())
    for (const std::string view : {"green", "mvc", "side-by-side"}) cases.emplace_back(name, view);
  for (const std::string name : {"image", "text", "planes-circles", "planes-circles-2"})
    cases.emplace_back(name, "green,mvc,harmonic");
  for (const auto& [name, view] : cases) {
    Scene scene = loadScene("demo:" + name);
    scene.view = parseView(view);
    if (view == "side-by-side") scene.display.distortion = true;
    const bool threeWay = scene.view.size() == 3;
    if (threeWay) scene.display.histogram = true;
    const Image actual =
        renderOffscreen(scene, renderer, rendererString, {threeWay ? 480 : 320, 240}, DeformOn::Cpu)
            .image;
    const std::string file = name + "-" + (threeWay ? std::string("three-way") : view) + ".png";
    INFO(file << " (" << rendererString << ")");
    if (update) {
      writePngFile((goldenDir / file).string(), actual);
      continue;
    }
    REQUIRE(fs::exists(goldenDir / file));
    const Image golden = readImageFile((goldenDir / file).string());
    REQUIRE(golden.width == actual.width);
    REQUIRE(golden.height == actual.height);
    const Comparison c = compare(golden, actual);
    const bool ok = double(c.differing) <= kMaxDifferingFraction * actual.width * actual.height;
    if (!ok) {
      fs::create_directories(failDir);
      writePngFile((failDir / (file + "-actual.png")).string(), actual);
      writePngFile((failDir / (file + "-diff.png")).string(), c.diff);
    }
    INFO(c.differing << " pixels differ by more than " << kTolerance << " (worst " << c.worst
                     << "); actual and diff in " << failDir.string());
    CHECK(ok);
  }
}
