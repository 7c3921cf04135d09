// The parsed glTF asset kept with a mesh for writing it back deformed, and the reading helpers
// that writing shares (internal to core/io/gltf_io.cpp and gltf_write.cpp).
#pragma once

#include <tiny_gltf.h>

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/io/gltf_io.h"

namespace gc {

struct GltfDocument {
  /// One node that draws a mesh, with its world matrix.
  struct Instance {
    int node = -1;  ///< -1: a mesh taken without a node (the asset has no nodes)
    int mesh = -1;
    glm::dmat4 world{1.0};
    bool mirrored = false;  ///< det(world) < 0: triangle winding reversed in world space
  };
  /// The points of one POSITION accessor in one instance.
  struct Range {
    int instance = -1;
    int accessor = -1;
    std::size_t first = 0;
    std::size_t count = 0;
  };
  /// One primitive of one instance.
  struct PrimitiveRef {
    int instance = -1;
    int primitive = -1;
    int range = -1;
    std::size_t firstTriangle = 0;
    std::size_t numTriangles = 0;
  };

  std::string name;
  tinygltf::Model model;
  std::vector<Instance> instances;
  std::vector<Range> ranges;
  std::vector<PrimitiveRef> primitives;
  std::vector<std::array<int, 3>> triangles;  ///< world-oriented, point indices
  std::vector<char> reached;                  ///< per node: visited by the traversal
  std::size_t numPoints = 0;
};

namespace gltf_detail {

/// Throws InvalidInput "name: problem".
[[noreturn]] void fail(const std::string& name, const std::string& problem);
/// tinygltf's messages on one line.
std::string oneLine(const std::string& s);
/// Bytes of one component of a glTF component type (0 for an unknown type).
int componentSize(int type);
/// Components of a glTF accessor type ("VEC3": 3; 0 for an unknown type).
int componentCount(int type);
/// The values of accessor `index` with `components` components each (sparse parts applied),
/// bounds-checked; `what` names it in messages.
std::vector<double> readAccessor(const tinygltf::Model& m, const std::string& name, int index,
                                 int components, const std::string& what);
/// Whether a primitive mode draws triangles (default, TRIANGLES, STRIP, FAN).
bool isTriangleMode(int mode);
/// Walks the scene's nodes and fills doc's instances, ranges, primitives, triangles and the
/// mesh's world-space points.
void buildPoints(GltfDocument& doc, GltfMesh& out);

}  // namespace gltf_detail
}  // namespace gc
