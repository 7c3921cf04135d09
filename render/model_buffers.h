// The GPU copy of a scene model for one deformation method: vertex buffers and index buffers.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "core/geometry/vertex_normals.h"
#include "core/scene/scene.h"

namespace gc {

/// Vertex attribute locations shared by the model shaders (and any GPU deformation pass).
enum ModelAttribute : unsigned {
  kPositionAttribute = 0,   ///< vec3 float, positionBuffer()
  kNormalAttribute = 1,     ///< vec3 float (3D, recomputed on each CPU upload)
  kColourAttribute = 2,     ///< vec3 float, SceneModel::colours (constant 1 when absent)
  kTexcoordAttribute = 3,   ///< vec2 float, SceneModel::texcoords (constant 0 when absent)
  kDistortionAttribute = 4  ///< float sigma_max/sigma_min (constant 1 when absent)
};

/// One deformed copy of the model on the GPU. The position buffer is the hand-over point for a GPU
/// deformation pass: numVertices() tightly packed vec3 floats (12 bytes each, vertex order of
/// SceneModel::positions), GL_DYNAMIC_DRAW, which may be written by transform feedback
/// (glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, positionBuffer())) or glBufferSubData, as
/// long as its size is kept. Needs a current context with GL loaded; not copyable.
class ModelBuffers {
 public:
  ModelBuffers();
  ~ModelBuffers();
  ModelBuffers(const ModelBuffers&) = delete;
  ModelBuffers& operator=(const ModelBuffers&) = delete;

  /// (Re)creates every buffer for `model`: triangles, colours, texcoords,
  /// and positions (plus normals when `withNormals`, for 3D) from its rest positions; for 3D also
  /// whether it is a closed oriented surface. Throws InvalidInput
  /// when colours or texcoords are neither empty nor one per vertex, or a triangle index is out of
  /// range.
  void setModel(const SceneModel& model, bool withNormals);

  /// Uploads deformed positions (#V, else InvalidInput) as floats; with `withNormals` also the
  /// per-vertex area-weighted normals recomputed from them (computeVertexNormals).
  void uploadPositions(const std::vector<glm::dvec3>& positions, bool withNormals);

  /// Per-vertex sigma_max/sigma_min (#V, else InvalidInput), or null for none. NaN is stored as -1
  /// (drawn grey), +inf as a huge ratio (the top colour).
  void uploadDistortion(const std::vector<float>* distortion);

  /// The position buffer read back (numVertices() points; a GPU-to-CPU copy that waits for the GPU).
  std::vector<glm::vec3> downloadPositions() const;

  /// GL name of the position buffer (see the class comment).
  unsigned positionBuffer() const { return positions_; }
  int numVertices() const { return numVertices_; }
  int numTriangles() const { return numTriangles_; }
  /// Makes the wireframe's unique edges (sorting ~3 per triangle), once per model: only a
  /// wireframe needs them, and a large model's first frame is drawn while it binds.
  void makeEdges();
  /// After makeEdges().
  int numEdges() const { return numEdges_; }
  /// A closed, consistently oriented 3D surface (isClosedOrientedSurface), found in setModel:
  /// its back faces are hidden wherever it is seen from outside, so they may be culled.
  bool closedSurface() const { return closedSurface_; }
  /// For a closed surface: whether its triangles wind counter-clockwise seen from outside (a
  /// positive enclosed volume), from the last positions uploaded from the CPU, else the rest ones.
  bool outwardCounterClockwise() const { return outwardCcw_; }
  bool hasColours() const { return hasColours_; }
  bool hasTexcoords() const { return hasTexcoords_; }
  bool hasDistortion() const { return hasDistortion_; }

  /// Vertex array with every attribute and the triangle index buffer (GL_TRIANGLES, uint).
  unsigned triangleArray() const { return triangleVao_; }
  /// Vertex array with positions and the unique-edge index buffer (GL_LINES, uint).
  unsigned edgeArray() const { return edgeVao_; }

 private:
  void release();

  unsigned triangleVao_ = 0, edgeVao_ = 0;
  unsigned positions_ = 0, normals_ = 0, colours_ = 0, texcoords_ = 0, distortion_ = 0;
  unsigned triangleIndices_ = 0, edgeIndices_ = 0;
  int numVertices_ = 0, numTriangles_ = 0, numEdges_ = 0;
  bool edgesMade_ = false;
  bool closedSurface_ = false, outwardCcw_ = true;
  bool hasColours_ = false, hasTexcoords_ = false, hasDistortion_ = false;
  VertexNormals vertexNormals_;  ///< the model's triangles, for the normals of each upload
  std::vector<float> scratch_;
};

}  // namespace gc
