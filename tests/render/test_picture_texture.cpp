// A picture larger than GL_MAX_TEXTURE_SIZE is drawn box-filtered down, with a warning.
#include <catch2/catch.hpp>

#include "core/io/image.h"
#include "core/scene/scene_file.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"
#include "support/headless_gl.h"

using namespace gc;

TEST_CASE("A picture wider than GL_MAX_TEXTURE_SIZE is shown downscaled, with a warning",
          "[render][texture]") {
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip();
  if (!ctx) return;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  REQUIRE(maxSize >= 1024);
  // Left half red, right half blue; one column wider than the limit, 8 times wider than high.
  const int w = maxSize + 1, h = maxSize / 8;
  auto picture = std::make_shared<Image>(w, h);
  {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint8_t* p = picture->pixel(x, y);
        p[x < w / 2 ? 0 : 2] = 255;
        p[3] = 255;
      }
  }
  Scene scene;
  scene.dim = 2;
  scene.model = makeImageModel(picture);
  scene.camera.autoFrame = true;
  SceneRenderer renderer;
  Framebuffer fb(400, 200);
  FrameInput in;
  in.scene = &scene;
  renderer.render(in, fb);
  const Image shot = fb.read();
  CHECK(renderer.textureWarning() ==
        "the picture (" + std::to_string(w) + " x " + std::to_string(h) +
            " pixels) is larger than this OpenGL's " + std::to_string(maxSize) +
            "-pixel texture limit: it is shown at 1/2 resolution (" + std::to_string(w / 2 + 1) +
            " x " + std::to_string(h / 2) + ")");
  std::size_t red = 0, blue = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < shot.width; ++x) {
      const std::uint8_t* p = shot.pixel(x, y);
      red += p[0] > 200 && p[1] < 50 && p[2] < 50 ? 1 : 0;
      blue += p[2] > 200 && p[0] < 50 && p[1] < 50 ? 1 : 0;
    }
  // The picture fills about 400 x 50 pixels, half red, half blue.
  CHECK(red > 5000);
  CHECK(blue > 5000);
}
