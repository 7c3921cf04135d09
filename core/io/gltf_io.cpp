// glTF 2.0 reading: the world-space points of every instanced primitive (writing: gltf_write.cpp).
#include "core/io/gltf_io.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/io/gltf_document.h"
#include "core/util/errors.h"

namespace gc {

namespace gltf_detail {

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw InvalidInput(name + ": " + problem);
}

std::string oneLine(const std::string& s) {
  std::string out;
  bool pendingSep = false;
  for (const char c : s) {
    if (c == '\n' || c == '\r') {
      pendingSep = !out.empty();
      continue;
    }
    if (pendingSep) out += "; ";
    pendingSep = false;
    out += c;
  }
  return out;
}

/// Embedded and referenced images are kept as bytes, never decoded (GreenCage reads only meshes).
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

int componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
    default: return 0;
  }
}

/// glTF allows only unsigned integers for indices (of primitives and of sparse accessors).
bool isIndexComponentType(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

std::string componentTypeName(int type) {
  static const char* const kNames[] = {"BYTE", "UNSIGNED_BYTE", "SHORT", "UNSIGNED_SHORT",
                                       "INT",  "UNSIGNED_INT",  "FLOAT"};  // 5120 to 5126
  const std::string number = std::to_string(type);
  if (type >= TINYGLTF_COMPONENT_TYPE_BYTE && type <= TINYGLTF_COMPONENT_TYPE_FLOAT)
    return number + " " + kNames[type - TINYGLTF_COMPONENT_TYPE_BYTE];
  if (type == TINYGLTF_COMPONENT_TYPE_DOUBLE) return number + " DOUBLE";
  return number + " (unknown)";
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

double decodeComponent(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
  }
}

/// Reads `count` elements of `nc` components from a buffer view into out (count * nc values).
void readElements(const tinygltf::Model& m, const std::string& name, const std::string& what,
                  int viewIndex, std::size_t byteOffset, std::size_t count, int nc, int ctype,
                  bool normalized, bool allowStride, double* out) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= m.bufferViews.size())
    fail(name, what + ": buffer view " + std::to_string(viewIndex) + " does not exist");
  const tinygltf::BufferView& view = m.bufferViews[viewIndex];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    fail(name, what + ": buffer " + std::to_string(view.buffer) + " does not exist");
  const std::vector<unsigned char>& data = m.buffers[view.buffer].data;
  const std::size_t cs = static_cast<std::size_t>(componentSize(ctype));
  const std::size_t elem = cs * static_cast<std::size_t>(nc);
  const std::size_t stride = (allowStride && view.byteStride != 0) ? view.byteStride : elem;
  if (count == 0) return;
  if (view.byteOffset + view.byteLength > data.size() ||
      byteOffset + (count - 1) * stride + elem > view.byteLength)
    fail(name, what + " reads past the end of its buffer");
  const unsigned char* base = data.data() + view.byteOffset + byteOffset;
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < nc; ++k)
      out[i * nc + k] = decodeComponent(base + i * stride + k * cs, ctype, normalized);
}

/// The values of accessor `index` (count * components), sparse substitution applied.
std::vector<double> readAccessor(const tinygltf::Model& m, const std::string& name, int index,
                                 int components, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    fail(name, what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = m.accessors[index];
  const std::string label = what + " (accessor " + std::to_string(index) + ")";
  if (componentCount(a.type) != components)
    fail(name, label + " has " + std::to_string(componentCount(a.type)) + " components, " +
                   std::to_string(components) + " expected");
  if (componentSize(a.componentType) == 0)
    fail(name, label + " has an unknown component type " + std::to_string(a.componentType));
  std::vector<double> out(a.count * static_cast<std::size_t>(components), 0.0);
  if (a.bufferView >= 0)
    readElements(m, name, label, a.bufferView, a.byteOffset, a.count, components, a.componentType,
                 a.normalized, true, out.data());
  if (a.sparse.isSparse && a.sparse.count > 0) {
    const std::size_t n = static_cast<std::size_t>(a.sparse.count);
    if (!isIndexComponentType(a.sparse.indices.componentType))
      fail(name, label + ": sparse indices have component type " +
                     componentTypeName(a.sparse.indices.componentType) +
                     "; glTF sparse indices are unsigned integers (5121, 5123 or 5125)");
    std::vector<double> idx(n), val(n * static_cast<std::size_t>(components));
    readElements(m, name, label + " sparse indices", a.sparse.indices.bufferView,
                 static_cast<std::size_t>(a.sparse.indices.byteOffset), n, 1,
                 a.sparse.indices.componentType, false, false, idx.data());
    readElements(m, name, label + " sparse values", a.sparse.values.bufferView,
                 static_cast<std::size_t>(a.sparse.values.byteOffset), n, components,
                 a.componentType, a.normalized, false, val.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double j = idx[i];
      if (!(j >= 0) || j >= static_cast<double>(a.count)) fail(name, label + ": sparse index out of range");
      for (int k = 0; k < components; ++k)
        out[static_cast<std::size_t>(j) * components + k] = val[i * components + k];
    }
  }
  return out;
}

glm::dmat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[c * 4 + r];
    return m;
  }
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (node.translation.size() == 3)
    t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  if (node.rotation.size() == 4) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) {
      x /= len, y /= len, z /= len, w /= len;
    }
    // Column-major rotation matrix of the unit quaternion (x, y, z, w).
    r[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0);
    r[1] = glm::dvec4(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0);
    r[2] = glm::dvec4(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0);
  }
  if (node.scale.size() == 3) {
    s[0][0] = node.scale[0];
    s[1][1] = node.scale[1];
    s[2][2] = node.scale[2];
  }
  return t * r * s;
}

bool isTriangleMode(int mode) { return mode == -1 || mode == 4 || mode == 5 || mode == 6; }

/// Triangles (local indices) of a primitive with `numVertices` vertices.
std::vector<std::array<int, 3>> primitiveTriangles(const tinygltf::Model& m, const std::string& name,
                                                   const tinygltf::Primitive& prim,
                                                   std::size_t numVertices, const std::string& what) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode < 0 || mode > 6) fail(name, what + ": unknown primitive mode " + std::to_string(mode));
  std::vector<std::uint32_t> idx;
  if (prim.indices >= 0) {
    if (static_cast<std::size_t>(prim.indices) < m.accessors.size() &&
        !isIndexComponentType(m.accessors[prim.indices].componentType))
      fail(name,
           what + " indices (accessor " + std::to_string(prim.indices) + ") have component type " +
               componentTypeName(m.accessors[prim.indices].componentType) +
               "; glTF indices are unsigned integers (5121 UNSIGNED_BYTE, 5123 UNSIGNED_SHORT or "
               "5125 UNSIGNED_INT)");
    const std::vector<double> v = readAccessor(m, name, prim.indices, 1, what + " indices");
    idx.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] >= 0) || v[i] >= static_cast<double>(numVertices))
        fail(name, what + ": index " + std::to_string(static_cast<std::uint64_t>(v[i])) +
                       " out of range (" + std::to_string(numVertices) + " vertices)");
      idx[i] = static_cast<std::uint32_t>(v[i]);
    }
  } else if (isTriangleMode(mode)) {
    idx.resize(numVertices);
    for (std::size_t i = 0; i < numVertices; ++i) idx[i] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::array<int, 3>> tris;
  const std::size_t n = idx.size();
  auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
    tris.push_back({static_cast<int>(idx[a]), static_cast<int>(idx[b]), static_cast<int>(idx[c])});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 3 <= n; i += 3) tri(i, i + 1, i + 2);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (i % 2 == 0)
        tri(i, i + 1, i + 2);
      else
        tri(i + 1, i, i + 2);
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < n; ++i) tri(0, i, i + 1);
  }
  return tris;
}

void buildPoints(GltfDocument& doc, GltfMesh& out) {
  const tinygltf::Model& m = doc.model;
  const std::string& name = doc.name;
  for (const std::string& ext : m.extensionsRequired)
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression")
      fail(name, "compressed glTF meshes (" + ext + ") are not supported");

  // Collect the instances.
  doc.reached.assign(m.nodes.size(), 0);
  std::vector<int> roots;
  if (m.defaultScene >= 0 && static_cast<std::size_t>(m.defaultScene) < m.scenes.size()) {
    roots = m.scenes[m.defaultScene].nodes;
  } else if (!m.scenes.empty()) {
    roots = m.scenes[0].nodes;
  } else {
    std::vector<char> isChild(m.nodes.size(), 0);
    for (const tinygltf::Node& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size()) isChild[c] = 1;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
  }
  struct Item {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Item> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (item.node < 0 || static_cast<std::size_t>(item.node) >= m.nodes.size())
      fail(name, "node " + std::to_string(item.node) + " does not exist");
    if (doc.reached[item.node])
      fail(name, "node " + std::to_string(item.node) + " is reached twice (the node hierarchy is not a tree)");
    doc.reached[item.node] = 1;
    const tinygltf::Node& node = m.nodes[item.node];
    const glm::dmat4 world = item.parent * localMatrix(node);
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= m.meshes.size())
        fail(name, "node " + std::to_string(item.node) + ": mesh " + std::to_string(node.mesh) + " does not exist");
      GltfDocument::Instance inst;
      inst.node = item.node;
      inst.mesh = node.mesh;
      inst.world = world;
      inst.mirrored = glm::determinant(glm::dmat3(world)) < 0;
      doc.instances.push_back(inst);
    }
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
  }
  if (m.nodes.empty())
    for (std::size_t i = 0; i < m.meshes.size(); ++i) {
      GltfDocument::Instance inst;
      inst.mesh = static_cast<int>(i);
      doc.instances.push_back(inst);
    }

  // Points and triangles of every primitive of every instance.
  for (std::size_t ii = 0; ii < doc.instances.size(); ++ii) {
    const GltfDocument::Instance& inst = doc.instances[ii];
    const tinygltf::Mesh& mesh = m.meshes[inst.mesh];
    std::map<int, int> rangeOfAccessor;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const tinygltf::Primitive& prim = mesh.primitives[pi];
      const std::string what = "mesh " + std::to_string(inst.mesh) + " primitive " + std::to_string(pi);
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) {
        out.warnings.push_back(name + ": " + what + " has no POSITION attribute; ignored");
        continue;
      }
      auto checkAccessor = [&](int a, const std::string& label) {
        if (a < 0 || static_cast<std::size_t>(a) >= m.accessors.size())
          fail(name, what + " " + label + ": accessor " + std::to_string(a) + " does not exist");
      };
      for (const auto& kv : prim.attributes) checkAccessor(kv.second, kv.first);
      if (prim.indices >= 0) checkAccessor(prim.indices, "indices");
      for (const auto& target : prim.targets)
        for (const auto& kv : target) checkAccessor(kv.second, "morph target " + kv.first);
      const auto normal = prim.attributes.find("NORMAL");
      if (normal != prim.attributes.end()) {
        const tinygltf::Accessor& a = m.accessors[normal->second];
        if (a.type != TINYGLTF_TYPE_VEC3 || a.count != m.accessors[pos->second].count)
          fail(name, what + " NORMAL (accessor " + std::to_string(normal->second) +
                         ") must be VEC3 with one normal per position");
        readAccessor(m, name, normal->second, 3, what + " NORMAL");  // checks its bounds now
        out.hasNormals = true;
      }
      auto found = rangeOfAccessor.find(pos->second);
      if (found == rangeOfAccessor.end()) {
        const std::vector<double> p = readAccessor(m, name, pos->second, 3, what + " POSITION");
        GltfDocument::Range r;
        r.instance = static_cast<int>(ii);
        r.accessor = pos->second;
        r.first = doc.numPoints;
        r.count = p.size() / 3;
        for (std::size_t k = 0; k < r.count; ++k) {
          const glm::dvec4 w = inst.world * glm::dvec4(p[3 * k], p[3 * k + 1], p[3 * k + 2], 1.0);
          if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
            fail(name, what + ": position " + std::to_string(k) + " is not finite");
          out.points.emplace_back(w.x, w.y, w.z);
        }
        doc.numPoints += r.count;
        found = rangeOfAccessor.emplace(pos->second, static_cast<int>(doc.ranges.size())).first;
        doc.ranges.push_back(r);
      }
      const GltfDocument::Range& r = doc.ranges[found->second];
      GltfDocument::PrimitiveRef ref;
      ref.instance = static_cast<int>(ii);
      ref.primitive = static_cast<int>(pi);
      ref.range = found->second;
      ref.firstTriangle = doc.triangles.size();
      for (const auto& t : primitiveTriangles(m, name, prim, r.count, what)) {
        const int f = static_cast<int>(r.first);
        if (inst.mirrored)
          doc.triangles.push_back({f + t[0], f + t[2], f + t[1]});
        else
          doc.triangles.push_back({f + t[0], f + t[1], f + t[2]});
      }
      ref.numTriangles = doc.triangles.size() - ref.firstTriangle;
      doc.primitives.push_back(ref);
    }
  }
  if (out.points.empty()) fail(name, "no mesh positions in the scene");
  out.triangles = doc.triangles;
}

}  // namespace gltf_detail

using namespace gltf_detail;

GltfMesh parseGltf(std::string_view bytes, const std::string& name, const std::string& baseDir) {
  auto doc = std::make_shared<GltfDocument>();
  doc->name = name;
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!glb) {
    std::size_t i = 0;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i + 3 <= bytes.size() && std::memcmp(bytes.data() + i, "\xEF\xBB\xBF", 3) == 0) i += 3;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i == bytes.size()) fail(name, "empty file, not a glTF asset");
    if (bytes[i] != '{') fail(name, "not a glTF asset (neither JSON nor GLB)");
  }
  if (bytes.size() > 0xFFFFFFFFu) fail(name, "file too large for tinygltf");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageBytes, nullptr);
  std::string err, warn;
  bool ok = false;
  try {
    if (glb)
      ok = loader.LoadBinaryFromMemory(&doc->model, &err, &warn,
                                       reinterpret_cast<const unsigned char*>(bytes.data()),
                                       static_cast<unsigned int>(bytes.size()), baseDir);
    else
      ok = loader.LoadASCIIFromString(&doc->model, &err, &warn, bytes.data(),
                                      static_cast<unsigned int>(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    fail(name, std::string("invalid glTF: ") + e.what());
  }
  if (!ok) fail(name, "invalid glTF: " + (err.empty() ? std::string("unknown error") : oneLine(err)));
  GltfMesh out;
  out.name = name;
  if (!warn.empty()) out.warnings.push_back(name + ": " + oneLine(warn));
  buildPoints(*doc, out);
  out.document = doc;
  return out;
}

GltfMesh readGltfFile(const std::string& path) {
  // GLB: the header's length bounds the read; JSON: text, refused at its first NUL byte. Anything
  // else is refused from its first block (so /dev/zero is not read on).
  ReadChecks checks;
  checks.first = [&](std::string_view first) {
    FileNeeds needs;
    if (first.size() >= 12 && std::memcmp(first.data(), "glTF", 4) == 0) {
      std::uint32_t length = 0;
      std::memcpy(&length, first.data() + 8, 4);
      needs.maxBytes = std::max<std::size_t>(length, 12);
      return needs;
    }
    std::size_t i = 0;
    while (i < first.size() && std::isspace(static_cast<unsigned char>(first[i]))) ++i;
    if (first.substr(i, 3) == "\xEF\xBB\xBF") i += 3;
    while (i < first.size() && std::isspace(static_cast<unsigned char>(first[i]))) ++i;
    if (i < first.size() && first[i] != '{') fail(path, "not a glTF asset (neither JSON nor GLB)");
    needs.text = true;
    return needs;
  };
  const std::string bytes = readCheckedFile(path, checks);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
  return parseGltf(bytes, path, dir);
}

}  // namespace gc
