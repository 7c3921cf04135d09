// Headless GL: contexts open (or the test says why not), frames render into an FBO and read back.
#include <catch2/catch.hpp>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gl_context.h"

using namespace gc;

TEST_CASE("headless contexts clear and read back an offscreen frame", "[render][context]") {
  for (const std::string backend : {"osmesa", "egl"}) {
    std::unique_ptr<GlContext> ctx;
    try {
      ctx = createHeadlessContext(backend);
    } catch (const GlUnavailable& e) {
      WARN("skipped " << backend << ": " << e.what());
      continue;
    }
    const std::string renderer = loadGl(*ctx);
    INFO(backend << ": " << renderer);
    Framebuffer fb(7, 5);
    fb.bind();
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // Paint the top row green with a scissor to check the read-back is top-down.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 4, 7, 1);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const Image img = fb.read();
    REQUIRE(img.width == 7);
    REQUIRE(img.height == 5);
    CHECK(int(img.pixel(3, 0)[1]) == 255);
    CHECK(int(img.pixel(3, 0)[0]) == 0);
    CHECK(int(img.pixel(3, 4)[0]) == 255);
    CHECK(int(img.pixel(3, 4)[1]) == 0);
    CHECK_THROWS_AS(Framebuffer(0, 10), InvalidInput);
    CHECK_THROWS_AS(Framebuffer(1 << 20, 10), InvalidInput);
  }
  CHECK_THROWS_AS(createHeadlessContext("vulkan"), InvalidInput);
}
