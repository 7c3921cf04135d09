// Looking up the embedded shader sources by file name.
#include "render/shader_sources.h"

#include "render/gl_context.h"

namespace gc {

std::string shaderSource(const std::string& name) {
  for (const EmbeddedShader& shader : embeddedShaders())
    if (name == shader.name) return shader.text;
  throw GlError("no shader named '" + name + "' is embedded (assets/shaders/)");
}

ShaderSources shaderFiles(const std::string& vertex, const std::string& geometry,
                          const std::string& fragment) {
  ShaderSources sources;
  auto load = [](const std::string& file, std::string& text, std::string& where) {
    if (file.empty()) return;
    text = shaderSource(file);
    where = "assets/shaders/" + file;
  };
  load(vertex, sources.vertex, sources.vertexFile);
  load(geometry, sources.geometry, sources.geometryFile);
  load(fragment, sources.fragment, sources.fragmentFile);
  return sources;
}

}  // namespace gc
