// A linked GLSL program (vertex, optional geometry, fragment) with cached uniform setters.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace gc {

/// The GLSL sources of one program. `geometry` may be empty; `fragment` may be empty only for a
/// transform-feedback program that runs with GL_RASTERIZER_DISCARD.
struct ShaderSources {
  std::string vertex;
  std::string geometry;
  std::string fragment;
  /// Varyings captured by transform feedback (interleaved into one buffer), set before linking.
  std::vector<std::string> feedbackVaryings;
  /// Where each stage comes from (e.g. "assets/shaders/model.frag"), named in compile errors.
  std::string vertexFile, geometryFile, fragmentFile;
};

/// An OpenGL program object. Needs a current context with GL loaded; not copyable, movable.
class ShaderProgram {
 public:
  /// Compiles and links the stages; throws GlError "shader 'name' (stage): <info log>" when a
  /// stage fails to compile or the program fails to link.
  ShaderProgram(const std::string& name, const ShaderSources& sources);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;

  /// Makes this the current program (setters below act on the current program).
  void use() const;
  unsigned handle() const { return program_; }
  const std::string& name() const { return name_; }

  /// Location of a uniform, -1 when the program has none by that name (or the linker removed it).
  int uniformLocation(const std::string& uniform) const;

  /// Uniform setters for the program in use(); a missing uniform is ignored, as GL does for -1.
  void setInt(const std::string& uniform, int value) const;
  void setFloat(const std::string& uniform, float value) const;
  void setVec2(const std::string& uniform, const glm::vec2& value) const;
  void setVec3(const std::string& uniform, const glm::vec3& value) const;
  void setVec4(const std::string& uniform, const glm::vec4& value) const;
  void setMat3(const std::string& uniform, const glm::mat3& value) const;
  void setMat4(const std::string& uniform, const glm::mat4& value) const;
  /// `count` vec3 values into the uniform array `uniform` (declared `uniform vec3 name[N]`).
  void setVec3Array(const std::string& uniform, const glm::vec3* values, int count) const;

 private:
  std::string name_;
  unsigned program_ = 0;
  mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace gc
