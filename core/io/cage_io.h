// Cage files (.cage2, OBJ, glTF) read into an unvalidated raw form, and cage writing.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/cage.h"
#include "core/io/gltf_io.h"
#include "core/io/obj_io.h"
#include "core/util/file_extension.h"

namespace gc {

/// A cage as read from a file: syntax, index ranges and NaN/inf are checked; closedness,
/// manifoldness, orientation and degeneracy are not (validation builds a Cage on top of this).
/// Vertices keep their file numbering, unreferenced ones included.
struct CageFile {
  std::string name;                            ///< the file name used in messages
  int dim = 3;                                 ///< 2 or 3
  std::vector<glm::dvec3> vertices;            ///< z = 0 when dim == 2
  std::vector<int> vertexLines;                ///< source line of each vertex (0: none, e.g. glTF)
  /// dim 3: triangles, each polygon (v0 .. vk-1) split into (v0, vi, vi+1), i = 1..k-2, in its place.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleLines;              ///< source line of each triangle's face (0: none)
  /// dim 2: closed loops of vertex indices; edge k of a loop joins its vertex k to vertex k+1
  /// (mod its length). Loops in file order.
  std::vector<std::vector<int>> loops;
  std::vector<int> loopLines;                  ///< source line where each loop starts
  std::vector<std::string> warnings;           ///< non-fatal remarks ("name: ...")
};

/// Reads a cage file: `.cage2`, `.obj`, `.gltf` or `.glb` (any letter case). IoError when it
/// cannot be read; InvalidInput "file[:line]: problem" when malformed or of another extension.
CageFile readCageFile(const std::string& path);

/// Parses .cage2 text: one `x y` per line (whitespace or comma separated), `#` comments, a blank
/// line between loops, a last vertex equal to its loop's first dropped.
CageFile parseCage2(std::string_view text, const std::string& name);

/// The cage in a parsed OBJ. Every z = 0: a 2D cage whose loops are its closed `l` polylines
/// (open ones chained end to end; one left open is an error), or, with faces and no `l`, the
/// boundary edges of the faces, each directed as in its face and followed into loops. Otherwise
/// 3D: the faces triangulated (`l` ignored with a warning).
CageFile cageFromObj(const ObjModel& model);

/// A 3D cage from a glTF asset: all primitives merged in world space, exactly equal positions
/// welded into one vertex (with a warning), so that seams do not open the cage.
CageFile cageFromGltf(const GltfMesh& mesh);

/// The file text of `cage` in .cage2 (`asCage2`, dim 2 only, loops must list the vertices
/// 0, 1, 2, ... in order, as .cage2 numbers them) or OBJ (dim 3: `v` + `f`; dim 2: `v x y 0` +
/// one closed `l` per loop). Throws InvalidInput "name: problem" when it cannot be represented.
std::string encodeCage(const CageFile& cage, bool asCage2);

/// Writes `cage` atomically as .cage2 or .obj by the extension of `path`.
void writeCageFile(const std::string& path, const CageFile& cage);

/// Writes a 3D cage as OBJ (`v`, `f`, 1-based, same numbering) atomically.
void writeCageFile(const std::string& path, const Cage3& cage);

/// Writes a 2D cage as .cage2 or OBJ polylines by the extension of `path`, atomically; its edges
/// must form closed loops (followed from the first edge in face order).
void writeCageFile(const std::string& path, const Cage2& cage);

/// The raw form of a 2D cage: loops chained from its directed edges (InvalidInput when the edges
/// do not form closed loops).
CageFile cageFileFrom(const Cage2& cage);

/// The raw form of a 3D cage.
CageFile cageFileFrom(const Cage3& cage);

}  // namespace gc
