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

ShaderSources withDefines(ShaderSources sources,
                          const std::vector<std::pair<std::string, int>>& defines) {
  std::string block;
  for (const auto& [name, value] : defines)
    block += "#define " + name + " " + std::to_string(value) + "\n";
  for (std::string* text : {&sources.vertex, &sources.geometry, &sources.fragment}) {
    const std::size_t end = text->find('\n');
    if (text->empty() || end == std::string::npos) continue;
    text->insert(end + 1, block + "#line 2\n");
  }
  return sources;
}

}  // namespace gc
