// Model mesh: reading by extension, point access, and format-preserving writing.
#include "core/io/mesh.h"

#include <cmath>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/file_extension.h"

namespace gc {

MeshFileFormat meshFileFormatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "obj") return MeshFileFormat::Obj;
  if (ext == "gltf") return MeshFileFormat::Gltf;
  if (ext == "glb") return MeshFileFormat::Glb;
  throw InvalidInput(path + ": unsupported mesh format (use .obj, .gltf or .glb)");
}

Mesh Mesh::fromObj(ObjModel model) {
  Mesh m;
  m.format_ = MeshFileFormat::Obj;
  m.path_ = model.name;
  m.triangles_ = triangulateObjFaces(model);
  m.hasNormals_ = !model.normals.empty() && !model.cornerVn.empty();
  m.obj_ = std::make_shared<const ObjModel>(std::move(model));
  return m;
}

Mesh Mesh::fromGltf(GltfMesh mesh) {
  Mesh m;
  m.format_ = MeshFileFormat::Gltf;
  m.path_ = std::move(mesh.name);
  m.points_ = std::move(mesh.points);
  m.triangles_ = std::move(mesh.triangles);
  m.hasNormals_ = mesh.hasNormals;
  m.warnings_ = std::move(mesh.warnings);
  m.gltf_ = std::move(mesh.document);
  return m;
}

bool Mesh::isPlanar() const {
  for (const glm::dvec3& p : points())
    if (p.z != 0.0) return false;
  return true;
}

std::string Mesh::encode(MeshFileFormat format, const std::vector<glm::dvec3>& newPoints) const {
  if (newPoints.size() != numPoints())
    throw std::invalid_argument("Mesh::encode: " + std::to_string(newPoints.size()) + " points for a mesh of " +
                                std::to_string(numPoints()));
  const bool toObj = format == MeshFileFormat::Obj;
  if (toObj && obj_) return encodeObj(*obj_, newPoints);
  if (!toObj && gltf_) return encodeGltf(*gltf_, newPoints, format == MeshFileFormat::Glb);
  const std::vector<glm::dvec3> normals =
      hasNormals_ ? computeVertexNormals(newPoints, triangles_) : std::vector<glm::dvec3>();
  if (toObj) return encodePlainObj(newPoints, triangles_, normals);
  return encodePlainGltf(newPoints, triangles_, normals, format == MeshFileFormat::Glb);
}

void Mesh::write(const std::string& path, const std::vector<glm::dvec3>& newPoints) const {
  const MeshFileFormat format = meshFileFormatOf(path);
  const std::string bytes = encode(format, newPoints);
  writeFileAtomically(path, bytes);
}

Mesh readMesh(const std::string& path) {
  switch (meshFileFormatOf(path)) {
    case MeshFileFormat::Obj: return Mesh::fromObj(readObjFile(path));
    default: return Mesh::fromGltf(readGltfFile(path));
  }
}

std::vector<glm::dvec3> computeVertexNormals(const std::vector<glm::dvec3>& points,
                                             const std::vector<std::array<int, 3>>& triangles) {
  std::vector<glm::dvec3> n(points.size(), glm::dvec3(0.0));
  for (const auto& t : triangles) {
    const glm::dvec3 c = glm::cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    for (int k = 0; k < 3; ++k) n[t[k]] += c;
  }
  for (glm::dvec3& v : n) {
    const double len = glm::length(v);
    v = (len > 0 && std::isfinite(len)) ? v / len : glm::dvec3(0.0);
  }
  return n;
}

}  // namespace gc
