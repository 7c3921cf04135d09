// Green and MVC renders of an edited scene differ; an unedited cage reproduces the model on screen.
#include <catch2/catch.hpp>

#include "core/scene/scene_file.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "render/offscreen_render.h"
#include "support/headless_gl.h"

using namespace gc;

TEST_CASE("Green and MVC renders differ; the rest cage reproduces the model", "[render][methods]") {
  std::string rendererString;
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip(&rendererString);
  if (!ctx) return;
  SceneRenderer renderer;
  const glm::ivec2 size(240, 180);
  for (const std::string name : {"demo:l-checkerboard", "demo:bar-twist"}) {
    INFO(name);
    Scene scene = loadScene(name);
    scene.display.distortion = false;
    scene.camera.autoFrame = true;
    scene.view = {"green"};
    const Image green = renderOffscreen(scene, renderer, rendererString, size, DeformOn::Cpu).image;
    scene.view = {"mvc"};
    const Image mvc = renderOffscreen(scene, renderer, rendererString, size, DeformOn::Cpu).image;
    CHECK(test::differingPixels(green, mvc, 8) > std::size_t(size.x * size.y / 100));

    // Unedited: the deformed model drawn by both methods equals the model itself.
    scene.deformedCage2 = scene.restCage2;
    scene.deformedCage3 = scene.restCage3;
    Framebuffer fb(size.x, size.y);
    FrameInput rest;
    rest.scene = &scene;
    for (const std::string m : {"green", "mvc"}) {
      scene.view = {m};
      renderer.render(rest, fb);
      const Image reference = fb.read();
      const Image deformed = renderOffscreen(scene, renderer, rendererString, size, DeformOn::Cpu).image;
      CHECK(test::differingPixels(reference, deformed, 8) <= std::size_t(size.x * size.y / 1000));
    }
  }
}
