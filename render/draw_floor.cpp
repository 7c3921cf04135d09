// The plain flat-coloured draw that editor frame times are measured against.
#include "render/draw_floor.h"

#include <algorithm>
#include <chrono>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/shader_program.h"
#include "render/shader_sources.h"

namespace gc {

double plainDrawMilliseconds(const std::vector<glm::dvec3>& positions,
                             const std::vector<std::array<int, 3>>& triangles,
                             const ViewMatrices& matrices, int width, int height, int frames) {
  std::vector<float> xyz;
  xyz.reserve(positions.size() * 3);
  for (const glm::dvec3& p : positions)
    for (int k = 0; k < 3; ++k) xyz.push_back(float(p[k]));
  std::vector<unsigned> indices;
  indices.reserve(triangles.size() * 3);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(unsigned(t[k]));

  const Framebuffer target(width, height);
  // Position only: any other attribute, even a constant one, slows llvmpipe's vertex fetch (a
  // constant colour attribute doubled this draw of 173K vertices).
  const ShaderProgram program("plain", shaderFiles("plain.vert", "", "plain.frag"));
  unsigned vao = 0, vbo = 0, ibo = 0;
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &ibo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned)), indices.data(),
               GL_STATIC_DRAW);
  program.use();
  program.setMat4("uMatrix", glm::mat4(matrices.projection * matrices.view));
  program.setVec4("uColour", glm::vec4(0.7f, 0.72f, 0.78f, 1.0f));
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  std::vector<double> times;
  for (int f = 0; f < std::max(1, frames); ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    target.clear(0.1f, 0.1f, 0.12f, 1.0f);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  glBindVertexArray(0);
  glDeleteBuffers(1, &ibo);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glUseProgram(0);
  std::nth_element(times.begin(), times.begin() + std::ptrdiff_t(times.size() / 2), times.end());
  return times[times.size() / 2];
}

}  // namespace gc
