// GLSL compilation and linking with the info log reported in a GlError.
#include "render/shader_program.h"

#include <glm/gtc/type_ptr.hpp>
#include <utility>

#include "render/gl.h"
#include "render/gl_context.h"

namespace gc {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(length > 0 ? std::size_t(length) : 0, '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, &log[0]);
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(length > 0 ? std::size_t(length) : 0, '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, &log[0]);
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compileStage(const std::string& name, GLenum stage, const char* stageName,
                    const std::string& source, const std::string& file) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shaderLog(shader);
    glDeleteShader(shader);
    // The log's "0:LINE(COLUMN)" positions count lines of the file named here.
    throw GlError("shader '" + name + "' (" + stageName + (file.empty() ? "" : ", " + file) +
                  "): " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const ShaderSources& sources) : name_(name) {
  std::vector<GLuint> shaders;
  try {
    shaders.push_back(
        compileStage(name, GL_VERTEX_SHADER, "vertex", sources.vertex, sources.vertexFile));
    if (!sources.geometry.empty())
      shaders.push_back(compileStage(name, GL_GEOMETRY_SHADER, "geometry", sources.geometry,
                                     sources.geometryFile));
    if (!sources.fragment.empty())
      shaders.push_back(compileStage(name, GL_FRAGMENT_SHADER, "fragment", sources.fragment,
                                     sources.fragmentFile));
  } catch (...) {
    for (GLuint s : shaders) glDeleteShader(s);
    throw;
  }
  program_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program_, s);
  if (!sources.feedbackVaryings.empty()) {
    std::vector<const char*> names;
    for (const std::string& v : sources.feedbackVaryings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(program_, GLsizei(names.size()), names.data(),
                                GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program_);
  for (GLuint s : shaders) {
    glDetachShader(program_, s);
    glDeleteShader(s);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = programLog(program_);
    glDeleteProgram(program_);
    program_ = 0;
    throw GlError("shader '" + name + "' (link): " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : name_(std::move(other.name_)),
      program_(std::exchange(other.program_, 0u)),
      locations_(std::move(other.locations_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_) glDeleteProgram(program_);
    name_ = std::move(other.name_);
    program_ = std::exchange(other.program_, 0u);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

void ShaderProgram::use() const {
  glUseProgram(program_);
}

int ShaderProgram::uniformLocation(const std::string& uniform) const {
  const auto found = locations_.find(uniform);
  if (found != locations_.end()) return found->second;
  const int location = glGetUniformLocation(program_, uniform.c_str());
  locations_.emplace(uniform, location);
  return location;
}

void ShaderProgram::setInt(const std::string& uniform, int value) const {
  glUniform1i(uniformLocation(uniform), value);
}

void ShaderProgram::setFloat(const std::string& uniform, float value) const {
  glUniform1f(uniformLocation(uniform), value);
}

void ShaderProgram::setVec2(const std::string& uniform, const glm::vec2& value) const {
  glUniform2fv(uniformLocation(uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::setVec3(const std::string& uniform, const glm::vec3& value) const {
  glUniform3fv(uniformLocation(uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::setVec4(const std::string& uniform, const glm::vec4& value) const {
  glUniform4fv(uniformLocation(uniform), 1, glm::value_ptr(value));
}

void ShaderProgram::setMat3(const std::string& uniform, const glm::mat3& value) const {
  glUniformMatrix3fv(uniformLocation(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::setMat4(const std::string& uniform, const glm::mat4& value) const {
  glUniformMatrix4fv(uniformLocation(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::setVec3Array(const std::string& uniform, const glm::vec3* values,
                                 int count) const {
  glUniform3fv(uniformLocation(uniform), count, glm::value_ptr(values[0]));
}

}  // namespace gc
