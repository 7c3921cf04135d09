// Model vertex/index buffers: creation from a SceneModel, per-frame position/normal/distortion
// upload.
#include "render/model_buffers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/geometry/closed_surface.h"
#include "core/util/errors.h"
#include "render/gl.h"

namespace gc {

ModelBuffers::ModelBuffers() = default;

ModelBuffers::~ModelBuffers() {
  release();
}

void ModelBuffers::release() {
  const GLuint buffers[] = {positions_,  normals_,         colours_,    texcoords_,
                            distortion_, triangleIndices_, edgeIndices_};
  for (GLuint b : buffers)
    if (b) glDeleteBuffers(1, &b);
  if (triangleVao_) glDeleteVertexArrays(1, &triangleVao_);
  if (edgeVao_) glDeleteVertexArrays(1, &edgeVao_);
  triangleVao_ = edgeVao_ = 0;
  positions_ = normals_ = colours_ = texcoords_ = distortion_ = 0;
  triangleIndices_ = edgeIndices_ = 0;
  numVertices_ = numTriangles_ = numEdges_ = 0;
  edgesMade_ = false;
  hasColours_ = hasTexcoords_ = hasDistortion_ = false;
}

void ModelBuffers::setModel(const SceneModel& model, bool withNormals) {
  const std::size_t n = model.positions.size();
  if (n > std::size_t(std::numeric_limits<int>::max() / 3))
    throw InvalidInput("render: the model has too many vertices");
  if (!model.colours.empty() && model.colours.size() != n)
    throw InvalidInput("render: the model has " + std::to_string(model.colours.size()) +
                       " colours for " + std::to_string(n) + " vertices");
  if (!model.texcoords.empty() && model.texcoords.size() != n)
    throw InvalidInput("render: the model has " + std::to_string(model.texcoords.size()) +
                       " texture coordinates for " + std::to_string(n) + " vertices");
  for (std::size_t t = 0; t < model.triangles.size(); ++t)
    for (int v : model.triangles[t])
      if (v < 0 || std::size_t(v) >= n)
        throw InvalidInput("render: model triangle " + std::to_string(t) + " has vertex " +
                           std::to_string(v) + " (the model has " + std::to_string(n) + ")");
  release();
  numVertices_ = int(n);
  numTriangles_ = int(model.triangles.size());
  vertexNormals_ = VertexNormals(model.triangles, n);
  closedSurface_ = withNormals && isClosedOrientedSurface(model.triangles, vertexNormals_.incidence());
  outwardCcw_ = !closedSurface_ || signedVolume(model.positions, model.triangles) >= 0.0;

  glGenVertexArrays(1, &triangleVao_);
  GLuint* buffers[] = {&positions_, &normals_, &colours_, &texcoords_, &distortion_, &triangleIndices_};
  for (GLuint* b : buffers) glGenBuffers(1, b);

  const GLsizeiptr vec3Bytes = GLsizeiptr(n * 3 * sizeof(float));
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferData(GL_ARRAY_BUFFER, vec3Bytes, nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, normals_);
  glBufferData(GL_ARRAY_BUFFER, vec3Bytes, nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, distortion_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
  hasColours_ = !model.colours.empty();
  if (hasColours_) {
    glBindBuffer(GL_ARRAY_BUFFER, colours_);
    glBufferData(GL_ARRAY_BUFFER, vec3Bytes, model.colours.data(), GL_STATIC_DRAW);
  }
  hasTexcoords_ = !model.texcoords.empty();
  if (hasTexcoords_) {
    glBindBuffer(GL_ARRAY_BUFFER, texcoords_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * 2 * sizeof(float)), model.texcoords.data(),
                 GL_STATIC_DRAW);
  }

  glBindVertexArray(triangleVao_);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glEnableVertexAttribArray(kPositionAttribute);
  glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, normals_);
  glEnableVertexAttribArray(kNormalAttribute);
  glVertexAttribPointer(kNormalAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  if (hasColours_) {
    glBindBuffer(GL_ARRAY_BUFFER, colours_);
    glEnableVertexAttribArray(kColourAttribute);
    glVertexAttribPointer(kColourAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  if (hasTexcoords_) {
    glBindBuffer(GL_ARRAY_BUFFER, texcoords_);
    glEnableVertexAttribArray(kTexcoordAttribute);
    glVertexAttribPointer(kTexcoordAttribute, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glBindBuffer(GL_ARRAY_BUFFER, distortion_);
  glVertexAttribPointer(kDistortionAttribute, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  std::vector<unsigned> indices;
  indices.reserve(model.triangles.size() * 3);
  for (const auto& t : model.triangles)
    for (int v : t) indices.push_back(unsigned(v));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleIndices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned)),
               indices.data(), GL_STATIC_DRAW);

  glBindVertexArray(0);

  uploadPositions(model.positions, withNormals);
}

void ModelBuffers::makeEdges() {
  if (edgesMade_) return;
  edgesMade_ = true;
  // Unique edges for the wireframe, each (min, max) once.
  const std::vector<std::array<int, 3>>& triangles = vertexNormals_.triangles();
  std::vector<std::pair<unsigned, unsigned>> edges;
  edges.reserve(triangles.size() * 3);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const unsigned a = unsigned(t[k]), b = unsigned(t[(k + 1) % 3]);
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  numEdges_ = int(edges.size());
  std::vector<unsigned> indices;
  indices.reserve(edges.size() * 2);
  for (const auto& e : edges) {
    indices.push_back(e.first);
    indices.push_back(e.second);
  }
  glGenVertexArrays(1, &edgeVao_);
  glGenBuffers(1, &edgeIndices_);
  glBindVertexArray(edgeVao_);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glEnableVertexAttribArray(kPositionAttribute);
  glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIndices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

void ModelBuffers::uploadPositions(const std::vector<glm::dvec3>& positions, bool withNormals) {
  if (positions.size() != std::size_t(numVertices_))
    throw InvalidInput("render: " + std::to_string(positions.size()) +
                       " model positions for a model of " + std::to_string(numVertices_) +
                       " vertices");
  if (positions.empty()) return;
  scratch_.resize(positions.size() * 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int k = 0; k < 3; ++k) scratch_[3 * i + k] = float(positions[i][k]);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(scratch_.size() * sizeof(float)), scratch_.data());
  if (closedSurface_) outwardCcw_ = signedVolume(positions, vertexNormals_.triangles()) >= 0.0;
  if (!withNormals) return;
  vertexNormals_.compute(positions, scratch_.data(), 0);
  glBindBuffer(GL_ARRAY_BUFFER, normals_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(scratch_.size() * sizeof(float)), scratch_.data());
}

std::vector<glm::vec3> ModelBuffers::downloadPositions() const {
  std::vector<glm::vec3> out(static_cast<std::size_t>(numVertices_));
  if (out.empty()) return out;
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(out.size() * sizeof(glm::vec3)), out.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return out;
}

void ModelBuffers::uploadDistortion(const std::vector<float>* distortion) {
  if (distortion && distortion->size() != std::size_t(numVertices_))
    throw InvalidInput("render: " + std::to_string(distortion->size()) +
                       " distortion values for a model of " + std::to_string(numVertices_) +
                       " vertices");
  hasDistortion_ = distortion != nullptr;
  if (triangleVao_) {
    glBindVertexArray(triangleVao_);
    if (hasDistortion_)
      glEnableVertexAttribArray(kDistortionAttribute);
    else
      glDisableVertexAttribArray(kDistortionAttribute);
    glBindVertexArray(0);
  }
  if (!hasDistortion_) return;
  if (distortion->empty()) return;
  scratch_.resize(distortion->size());
  for (std::size_t i = 0; i < distortion->size(); ++i) {
    const float d = (*distortion)[i];
    scratch_[i] = std::isnan(d) ? -1.0f : std::min(d, 1e30f);
  }
  glBindBuffer(GL_ARRAY_BUFFER, distortion_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(scratch_.size() * sizeof(float)), scratch_.data());
}

}  // namespace gc
