// The same frame headless (OSMesa) and in a real GLFW window (under Xvfb in CI): same pixels.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "app/glfw_context.h"
#include "core/scene/scene_deformation.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_view.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/scene_renderer.h"

using namespace gc;

namespace {

/// Draws `frame` into framebuffer `fbo` (0: the window's) and reads it back top-down, opaque.
Image drawAndRead(GlContext& context, const FrameInput& frame, glm::ivec2 size, bool window) {
  loadGl(context);
  SceneRenderer renderer;
  std::unique_ptr<Framebuffer> fb;
  if (!window) fb = std::make_unique<Framebuffer>(size.x, size.y);
  renderer.render(frame, fb ? fb->handle() : 0, size.x, size.y);
  glFinish();
  Image image(size.x, size.y);
  std::vector<std::uint8_t> bottomUp(image.rgba.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb ? fb->handle() : 0);
  if (window) glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  const std::size_t row = std::size_t(size.x) * 4;
  for (int y = 0; y < size.y; ++y)
    std::copy_n(&bottomUp[(size.y - 1 - y) * row], row, &image.rgba[y * row]);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace

TEST_CASE("a windowed frame equals the headless one", "[window]") {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    WARN("skipped: no DISPLAY (ctest runs this test under xvfb-run)");
    return;
  }
  Scene scene = loadScene("demo:l-checkerboard");
  scene.view = sideBySideMethods();
  SceneDeformation green(scene, "green", false, {}), mvc(scene, "mvc", false, {});
  const DeformedModel g = green.evaluate(scene), m = mvc.evaluate(scene);
  FrameInput frame;
  frame.scene = &scene;
  frame.of("green").positions = &g.positions;
  frame.of("mvc").positions = &m.positions;
  const glm::ivec2 size(320, 240);
  Image headless, windowed;
  {
    std::unique_ptr<GlContext> osmesa = createHeadlessContext("osmesa");
    headless = drawAndRead(*osmesa, frame, size, false);
  }
  {
    GlfwContext window(size.x, size.y, "GreenCage window test", true);
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    REQUIRE(w == size.x);
    REQUIRE(h == size.y);
    windowed = drawAndRead(window, frame, size, true);
  }
  std::size_t differing = 0;
  int worst = 0;
  for (std::size_t i = 0; i < windowed.rgba.size(); ++i) {
    const int d = std::abs(int(windowed.rgba[i]) - int(headless.rgba[i]));
    worst = std::max(worst, d);
    if (d > 8) ++differing;
  }
  INFO(differing << " channel values differ by more than 8 (worst " << worst << ")");
  CHECK(double(differing) <= 0.002 * double(windowed.rgba.size()));
  // The frame shows something: not a flat background.
  std::size_t dark = 0;
  for (std::size_t i = 0; i < headless.rgba.size(); i += 4) dark += headless.rgba[i] < 60 ? 1 : 0;
  CHECK(dark > 1000);
}
