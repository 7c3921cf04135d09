// Wavefront OBJ reading and lossless rewriting (only `v` positions and `vn` normals change).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// An OBJ file as parsed: its elements, plus the original text so that a rewrite keeps every line
/// (comments, groups, materials, texture coordinates, unknown statements) byte for byte.
/// All indices are zero-based and already resolved (negative OBJ indices made absolute).
/// Statements: `v x y z [more numbers]`, `vn x y z`, `vt u [v [w]]`, `f` with corners v, v/vt,
/// v//vn or v/vt/vn (3 or more), `l` with v or v/vt (2 or more); '#' starts a comment anywhere.
struct ObjModel {
  std::string name;                     ///< the file name used in messages
  std::string text;                     ///< the file's bytes
  std::vector<glm::dvec3> positions;    ///< `v` x y z, in file order (a w or colours are kept in text)
  std::vector<glm::dvec3> normals;      ///< `vn`, in file order
  std::size_t numTexcoords = 0;         ///< number of `vt`
  /// Polygons (`f`): face i has corners faceStart[i] .. faceStart[i + 1] - 1.
  std::vector<std::size_t> faceStart{0};
  std::vector<int> cornerV;             ///< vertex index of each corner
  std::vector<int> cornerVt;            ///< `vt` index of each corner, -1 if none (empty: none at all)
  std::vector<int> cornerVn;            ///< `vn` index of each corner, -1 if none (empty: none at all)
  /// Polylines (`l`): polyline i has vertices lineStart[i] .. lineStart[i + 1] - 1 of lineV.
  std::vector<std::size_t> lineStart{0};
  std::vector<int> lineV;               ///< vertex indices of the polylines
  std::vector<int> lineLines;           ///< the source line of each polyline

  std::size_t numFaces() const { return faceStart.size() - 1; }
  std::size_t numPolylines() const { return lineStart.size() - 1; }
  /// Number of triangles after fan triangulation of every face (sum of corners - 2).
  std::size_t numTriangles() const { return cornerV.size() - 2 * numFaces(); }
};

/// The source line (1-based) of every `v` and/or every `f`, found by rescanning `model.text`
/// (kept out of ObjModel to save memory on big meshes).
void findObjLines(const ObjModel& model, std::vector<int>* vertexLines, std::vector<int>* faceLines);

/// Parses OBJ text. Throws InvalidInput "name:LINE: problem" for bad numbers, NaN/inf values, a
/// vertex with fewer than 3 coordinates, a face with fewer than 3 corners, a polyline with fewer
/// than 2 vertices, an index that is 0 or out of range, binary data; and "name: no vertices" for a
/// file without `v`.
ObjModel parseObj(std::string text, const std::string& name);

/// Reads and parses an OBJ file (IoError when it cannot be read).
ObjModel readObjFile(const std::string& path);

/// The faces fan-triangulated, (v0, vi, vi+1) for i = 1..k-2, in face order (vertex indices).
/// When `faceOfTriangle` is given it receives the face index of each triangle.
std::vector<std::array<int, 3>> triangulateObjFaces(const ObjModel& model,
                                                    std::vector<int>* faceOfTriangle = nullptr);

/// New `vn` values for `positions`: each `vn` index gets the normalised sum of the area-weighted
/// normals (cross products of the fan triangles) of the faces whose corners reference it; a `vn`
/// no face references, or whose sum is zero, keeps its old value.
std::vector<glm::dvec3> recomputeObjNormals(const ObjModel& model,
                                            const std::vector<glm::dvec3>& positions);

/// The OBJ text of `model` with every `v` position replaced by `positions` (%.17g, the text after
/// the coordinates kept) and, when faces reference `vn`, every `vn` recomputed from `positions`.
/// Every other byte is kept. `positions` must have one entry per `v` (std::invalid_argument).
std::string encodeObj(const ObjModel& model, const std::vector<glm::dvec3>& positions);

/// A plain OBJ of `positions` and `triangles` (zero-based), with one `vn` per vertex and
/// `f a//a b//b c//c` corners when `normals` is non-empty (one per position).
std::string encodePlainObj(const std::vector<glm::dvec3>& positions,
                           const std::vector<std::array<int, 3>>& triangles,
                           const std::vector<glm::dvec3>& normals = {});

}  // namespace gc
