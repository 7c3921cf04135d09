// The model mesh a deformer moves: a flat list of points, its triangles, and a writer that keeps
// every element of the input file (OBJ or glTF) and replaces only the positions (and normals).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/io/gltf_io.h"
#include "core/io/obj_io.h"

namespace gc {

/// Mesh file formats, told apart by the file extension.
enum class MeshFileFormat { Obj, Gltf, Glb };

/// The format named by the extension of `path` (.obj, .gltf, .glb, any letter case); throws
/// InvalidInput "path: unsupported mesh format (use .obj, .gltf or .glb)" otherwise.
MeshFileFormat meshFileFormatOf(const std::string& path);

/// A model mesh read from a file. Cheap to copy (the source document is shared, immutable).
class Mesh {
 public:
  Mesh() = default;

  /// A mesh over a parsed OBJ: points are its `v` in file order (unreferenced ones included),
  /// triangles its faces fan-triangulated.
  static Mesh fromObj(ObjModel model);

  /// A mesh over a parsed glTF asset (points and triangles as in GltfMesh).
  static Mesh fromGltf(GltfMesh mesh);

  /// The points the deformer reads, in a fixed order; write() takes a list of the same size.
  const std::vector<glm::dvec3>& points() const { return obj_ ? obj_->positions : points_; }
  std::size_t numPoints() const { return points().size(); }

  /// Triangles over points(), counter-clockwise seen from the front (for display and normals).
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

  /// The format and path it was read from ("" and Obj for a default-constructed mesh).
  MeshFileFormat sourceFormat() const { return format_; }
  const std::string& sourcePath() const { return path_; }

  /// Whether the input had normals (OBJ `vn` referenced by faces, glTF NORMAL); a written mesh then
  /// gets normals recomputed from the new positions.
  bool hasNormals() const { return hasNormals_; }

  /// Whether every point has z == 0 (a 2D model in the x-y plane).
  bool isPlanar() const;

  /// Non-fatal remarks made while reading (e.g. a glTF image file that was missing).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The file bytes of this mesh with its points replaced by `newPoints` (one per point; else
  /// std::invalid_argument). Same format as the source: every element kept, only positions and
  /// normals change (see encodeObj, encodeGltf). Other format: a plain mesh of the points and
  /// triangles, with per-vertex area-weighted normals when the input had normals.
  std::string encode(MeshFileFormat format, const std::vector<glm::dvec3>& newPoints) const;

  /// encode() into `path` atomically, the format chosen by the extension of `path`.
  void write(const std::string& path, const std::vector<glm::dvec3>& newPoints) const;

 private:
  MeshFileFormat format_ = MeshFileFormat::Obj;
  std::string path_;
  std::vector<glm::dvec3> points_;  ///< glTF points (an OBJ's are its positions)
  std::vector<std::array<int, 3>> triangles_;
  bool hasNormals_ = false;
  std::vector<std::string> warnings_;
  std::shared_ptr<const ObjModel> obj_;
  std::shared_ptr<const GltfDocument> gltf_;
};

/// Reads a mesh file, the format chosen by its extension (IoError when unreadable, InvalidInput
/// "file[:line]: problem" when malformed).
Mesh readMesh(const std::string& path);

/// Per-point unit normals: the normalised sum of the cross products (area-weighted normals) of the
/// triangles around each point; the zero vector for a point on no (non-degenerate) triangle.
std::vector<glm::dvec3> computeVertexNormals(const std::vector<glm::dvec3>& points,
                                             const std::vector<std::array<int, 3>>& triangles);

}  // namespace gc
