// glTF 2.0 (.gltf / .glb) mesh reading and deformed writing through tinygltf.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace gc {

/// The parsed glTF asset and where each point came from (opaque; defined in gltf_io.cpp).
struct GltfDocument;

/// The geometry of a glTF asset in world space, plus the document needed to write it back.
/// Points: for every node instance of the default scene (scene 0 when none is marked default, or
/// every root node when the asset has no scene; every mesh untransformed when it has no node), in
/// traversal order, and every distinct POSITION accessor of its mesh's primitives, in primitive
/// order, the accessor's elements transformed by the node's world matrix (matrix or T*R*S, applied
/// down the hierarchy). A mesh instanced by n nodes gives n copies of its points.
struct GltfMesh {
  std::string name;  ///< the file name used in messages
  std::shared_ptr<const GltfDocument> document;
  std::vector<glm::dvec3> points;
  /// Triangles of modes 4 (triangles), 5 (strips) and 6 (fans), with or without indices, as point
  /// indices, counter-clockwise in world space (reversed under a mirroring transform). Points,
  /// lines and line strips/loops give points but no triangles.
  std::vector<std::array<int, 3>> triangles;
  bool hasNormals = false;            ///< some primitive has a NORMAL attribute
  std::vector<std::string> warnings;  ///< what tinygltf warned about (e.g. a missing image file)
};

/// Parses glTF JSON or GLB bytes (told apart by the GLB magic); `baseDir` resolves external
/// buffers and images. Throws InvalidInput "name: problem" for invalid assets, missing buffers,
/// out-of-range accessors or indices, unsupported modes or compression extensions, and when the
/// asset has no points.
GltfMesh parseGltf(std::string_view bytes, const std::string& name, const std::string& baseDir);

/// Reads a .gltf or .glb file (IoError when it cannot be read).
GltfMesh readGltfFile(const std::string& path);

/// The asset with its points replaced by `points` (same order and size as GltfMesh::points):
/// positions are written in world space and the transforms of the traversed nodes set to identity;
/// a mesh used by several instances is duplicated so that each gets its own positions; NORMAL
/// attributes are recomputed from the new triangles (area-weighted); POSITION min/max updated;
/// every other attribute, material, texture and extension kept. All buffers and images are
/// embedded (one buffer: the GLB BIN chunk, or a data URI in .gltf JSON). `binary`: GLB bytes,
/// else glTF JSON.
std::string encodeGltf(const GltfDocument& document, const std::vector<glm::dvec3>& points,
                       bool binary);

/// A minimal glTF asset of `points` and `triangles` (one node, one primitive; mode 0 points when
/// there are no triangles), with a NORMAL attribute when `normals` is non-empty (one per point).
std::string encodePlainGltf(const std::vector<glm::dvec3>& points,
                            const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<glm::dvec3>& normals, bool binary);

}  // namespace gc
