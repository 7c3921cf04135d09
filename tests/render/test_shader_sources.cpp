// The shaders embedded from assets/shaders: every file is there and compiles, and a compile error
// names the file and the line.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "render/gl_context.h"
#include "render/shader_program.h"
#include "render/shader_sources.h"
#include "support/headless_gl.h"

using namespace gc;

TEST_CASE("every shader file of assets/shaders is embedded", "[render][shaders]") {
  std::set<std::string> names;
  for (const EmbeddedShader& shader : embeddedShaders()) {
    names.insert(shader.name);
    CHECK(std::string(shader.text).rfind("#version 330 core\n", 0) == 0);
  }
  for (const char* name :
       {"model.vert", "model.frag", "flat.vert", "flat.frag", "line.vert", "line.geom", "line.frag",
        "point.vert", "point.frag", "gpu_deform.vert", "text.vert", "text.frag", "plain.vert",
        "plain.frag"})
    CHECK(names.count(name) == 1);
  CHECK_THROWS_AS(shaderSource("missing.frag"), GlError);
}

TEST_CASE("a shader that fails to compile is reported with its file and line",
          "[render][shaders]") {
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip();
  if (!ctx) return;
  ShaderSources sources = shaderFiles("flat.vert", "", "flat.frag");
  sources.fragment += "this is not GLSL;\n";
  const int lines = int(std::count(sources.fragment.begin(), sources.fragment.end(), '\n'));
  try {
    ShaderProgram program("flat", sources);
    FAIL("the broken shader compiled");
  } catch (const GlError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find("assets/shaders/flat.frag") != std::string::npos);
    CHECK(message.find("0:" + std::to_string(lines)) != std::string::npos);
  }
}

TEST_CASE("defines go after the version line and keep the file's line numbers in errors",
          "[render][shaders]") {
  const ShaderSources plain = shaderFiles("model.vert", "", "model.frag");
  const ShaderSources defined = withDefines(plain, {{"COLOUR_MODE", 3}, {"LIT", 0}});
  CHECK(defined.fragment.rfind("#version 330 core\n#define COLOUR_MODE 3\n#define LIT 0\n#line 2\n", 0) == 0);
  CHECK(defined.fragment.substr(defined.fragment.find("#line 2\n") + 8) ==
        plain.fragment.substr(plain.fragment.find('\n') + 1));
  CHECK(defined.vertex.find("#define COLOUR_MODE 3\n") != std::string::npos);
  CHECK(defined.geometry.empty());
  const std::unique_ptr<GlContext> ctx = test::headlessContextOrSkip();
  if (!ctx) return;
  ShaderSources broken = withDefines(shaderFiles("flat.vert", "", "flat.frag"), {{"UNUSED", 1}});
  broken.fragment += "this is not GLSL;\n";
  const std::string original = shaderFiles("flat.vert", "", "flat.frag").fragment;
  const int lines = int(std::count(original.begin(), original.end(), '\n')) + 1;
  try {
    ShaderProgram program("flat", broken);
    FAIL("the broken shader compiled");
  } catch (const GlError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find("0:" + std::to_string(lines)) != std::string::npos);
  }
}
