// glTF 2.0 writing: the asset written back with deformed positions and normals, and plain meshes.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/io/gltf_document.h"
#include "core/io/gltf_io.h"
#include "core/util/errors.h"

namespace gc {

using namespace gltf_detail;

namespace {

/// Images are written back as they were read (their URIs or bytes kept): nothing to write.
bool keepImageUri(const std::string*, const std::string*, const tinygltf::Image*, bool,
                  std::string*, void*) {
  return false;
}

/// Appends `n` bytes to buffer 0 (4-byte aligned) as a new buffer view; returns its index.
int appendView(tinygltf::Model& m, const void* bytes, std::size_t n, int target) {
  std::vector<unsigned char>& data = m.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = n;
  view.target = target;
  const unsigned char* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + n);
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size() - 1);
}

int addVec3Accessor(tinygltf::Model& m, const std::vector<float>& xyz, bool minMax) {
  tinygltf::Accessor a;
  a.bufferView =
      appendView(m, xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = xyz.size() / 3;
  if (minMax && a.count > 0) {
    a.minValues = {xyz[0], xyz[1], xyz[2]};
    a.maxValues = a.minValues;
    for (std::size_t i = 0; i < a.count; ++i)
      for (int k = 0; k < 3; ++k) {
        a.minValues[k] = std::min<double>(a.minValues[k], xyz[3 * i + k]);
        a.maxValues[k] = std::max<double>(a.maxValues[k], xyz[3 * i + k]);
      }
  }
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

int addIndexAccessor(tinygltf::Model& m, const std::vector<std::uint32_t>& idx) {
  tinygltf::Accessor a;
  a.bufferView = appendView(m, idx.data(), idx.size() * sizeof(std::uint32_t),
                            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = idx.size();
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

/// Whether accessor `a` can be overwritten in place with float VEC3 data (dense, in bounds).
bool isDenseFloatVec3(const tinygltf::Model& m, int a) {
  const tinygltf::Accessor& acc = m.accessors[a];
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || acc.type != TINYGLTF_TYPE_VEC3 ||
      acc.sparse.isSparse || acc.normalized || acc.count == 0 || acc.bufferView < 0 ||
      static_cast<std::size_t>(acc.bufferView) >= m.bufferViews.size())
    return false;
  const tinygltf::BufferView& view = m.bufferViews[acc.bufferView];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size()) return false;
  const std::size_t stride = view.byteStride ? view.byteStride : 12;
  return stride >= 12 && view.byteOffset + view.byteLength <= m.buffers[view.buffer].data.size() &&
         acc.byteOffset + (acc.count - 1) * stride + 12 <= view.byteLength;
}

/// True when no other accessor (sparse parts included) or image reads any byte that overwriting
/// the dense VEC3 float accessor `a` in place would write: its bytes are [start + i stride, start +
/// i stride + 12). Interleaved attributes of one view (same stride, disjoint fields) share no byte.
bool ownsItsBytes(const tinygltf::Model& m, int a) {
  const tinygltf::Accessor& acc = m.accessors[a];
  const tinygltf::BufferView& view = m.bufferViews[acc.bufferView];
  const std::size_t stride = view.byteStride ? view.byteStride : 12;
  const std::size_t start = view.byteOffset + acc.byteOffset;
  const std::size_t end = start + (acc.count - 1) * stride + 12;
  // [b0, b1) of buffer `buffer` read by someone else: shared when it meets [start, end), unless it
  // is another field of the same interleaved view.
  auto clashes = [&](int bufferView, std::size_t offset, std::size_t bytes, std::size_t field,
                     bool sameStrideField) {
    if (bufferView < 0 || static_cast<std::size_t>(bufferView) >= m.bufferViews.size())
      return false;
    const tinygltf::BufferView& other = m.bufferViews[bufferView];
    if (other.buffer != view.buffer) return false;
    const std::size_t b0 = other.byteOffset + offset, b1 = b0 + bytes;
    if (b1 <= start || end <= b0) return false;
    if (sameStrideField && bufferView == acc.bufferView && view.byteStride > 0) {
      const std::size_t mine = acc.byteOffset % stride, theirs = offset % stride;
      if (mine + 12 <= stride && theirs + field <= stride &&
          (mine + 12 <= theirs || theirs + field <= mine))
        return false;
    }
    return true;
  };
  for (std::size_t b = 0; b < m.accessors.size(); ++b) {
    if (static_cast<int>(b) == a) continue;
    const tinygltf::Accessor& o = m.accessors[b];
    const std::size_t element =
        std::size_t(componentSize(o.componentType)) * componentCount(o.type);
    if (o.bufferView >= 0 && static_cast<std::size_t>(o.bufferView) < m.bufferViews.size() &&
        o.count > 0) {
      const tinygltf::BufferView& ov = m.bufferViews[o.bufferView];
      const std::size_t os = ov.byteStride ? ov.byteStride : element;
      if (clashes(o.bufferView, o.byteOffset, (o.count - 1) * os + element, element, os == stride))
        return false;
    }
    if (o.sparse.isSparse) {
      if (clashes(o.sparse.indices.bufferView, o.sparse.indices.byteOffset,
                  std::size_t(o.sparse.count) * componentSize(o.sparse.indices.componentType), 0,
                  false) ||
          clashes(o.sparse.values.bufferView, o.sparse.values.byteOffset,
                  std::size_t(o.sparse.count) * element, 0, false))
        return false;
    }
  }
  for (const tinygltf::Image& image : m.images)
    if (image.bufferView >= 0 &&
        static_cast<std::size_t>(image.bufferView) < m.bufferViews.size() &&
        clashes(image.bufferView, 0, m.bufferViews[image.bufferView].byteLength, 0, false))
      return false;
  return true;
}

void overwriteVec3(tinygltf::Model& m, int a, const std::vector<float>& xyz, bool minMax) {
  tinygltf::Accessor& acc = m.accessors[a];
  const tinygltf::BufferView& view = m.bufferViews[acc.bufferView];
  const std::size_t stride = view.byteStride ? view.byteStride : 12;
  unsigned char* base = m.buffers[view.buffer].data.data() + view.byteOffset + acc.byteOffset;
  for (std::size_t i = 0; i < acc.count; ++i) std::memcpy(base + i * stride, &xyz[3 * i], 12);
  if (minMax && acc.count > 0) {
    acc.minValues = {xyz[0], xyz[1], xyz[2]};
    acc.maxValues = acc.minValues;
    for (std::size_t i = 0; i < acc.count; ++i)
      for (int k = 0; k < 3; ++k) {
        acc.minValues[k] = std::min<double>(acc.minValues[k], xyz[3 * i + k]);
        acc.maxValues[k] = std::max<double>(acc.maxValues[k], xyz[3 * i + k]);
      }
  }
}

/// Number of references to each accessor anywhere in the model.
std::vector<int> accessorUses(const tinygltf::Model& m) {
  std::vector<int> uses(m.accessors.size(), 0);
  auto use = [&](int a) {
    if (a >= 0 && static_cast<std::size_t>(a) < uses.size()) ++uses[a];
  };
  for (const tinygltf::Mesh& mesh : m.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) {
      for (const auto& kv : p.attributes) use(kv.second);
      use(p.indices);
      for (const auto& target : p.targets)
        for (const auto& kv : target) use(kv.second);
    }
  for (const tinygltf::Skin& s : m.skins) use(s.inverseBindMatrices);
  for (const tinygltf::Animation& an : m.animations)
    for (const tinygltf::AnimationSampler& s : an.samplers) {
      use(s.input);
      use(s.output);
    }
  return uses;
}

/// Moves every buffer's bytes into buffer 0 (so GLB has one BIN chunk) and embeds images.
void consolidateBuffers(tinygltf::Model& m) {
  if (m.buffers.empty()) m.buffers.emplace_back();
  for (std::size_t b = 1; b < m.buffers.size(); ++b) {
    std::vector<unsigned char>& data = m.buffers[0].data;
    while (data.size() % 16 != 0) data.push_back(0);
    const std::size_t base = data.size();
    data.insert(data.end(), m.buffers[b].data.begin(), m.buffers[b].data.end());
    for (tinygltf::BufferView& v : m.bufferViews)
      if (v.buffer == static_cast<int>(b)) {
        v.buffer = 0;
        v.byteOffset += base;
      }
  }
  m.buffers.resize(1);
  m.buffers[0].uri.clear();
  for (tinygltf::Image& img : m.images) {
    if (img.bufferView < 0 && !img.image.empty() && img.as_is) {
      const unsigned char* p = img.image.data();
      const std::size_t n = img.image.size();
      std::string mime = img.mimeType;
      if (n >= 4 && std::memcmp(p, "\x89PNG", 4) == 0)
        mime = "image/png";
      else if (n >= 3 && p[0] == 0xFF && p[1] == 0xD8 && p[2] == 0xFF)
        mime = "image/jpeg";
      else if (n >= 12 && std::memcmp(p, "RIFF", 4) == 0 && std::memcmp(p + 8, "WEBP", 4) == 0)
        mime = "image/webp";
      else if (n >= 12 && std::memcmp(p, "\xABKTX 20\xBB", 8) == 0)
        mime = "image/ktx2";
      if (mime.empty()) continue;  // unknown kind: keep the uri as it was
      img.bufferView = appendView(m, p, n, 0);
      img.mimeType = mime;
      img.uri.clear();
    }
    img.image.clear();
  }
}

/// tinygltf writes an object with nothing in it (a node, a scene, a material of defaults) as null,
/// and then refuses to read it: every null element of a top-level array becomes {} again.
std::string restoreEmptyObjects(const std::string& json) {
  nlohmann::json root = nlohmann::json::parse(json);
  bool changed = false;
  for (auto& item : root.items())
    if (item.value().is_array())
      for (auto& element : item.value())
        if (element.is_null()) {
          element = nlohmann::json::object();
          changed = true;
        }
  return changed ? root.dump() : json;
}

std::uint32_t readU32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void appendU32(std::string& s, std::uint32_t v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}

std::string serialize(tinygltf::Model& m, bool binary) {
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(keepImageUri, nullptr);
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, !binary, binary))
    throw IoError("glTF serialisation failed");
  const std::string written = out.str();
  if (!binary) return restoreEmptyObjects(written);
  // GLB: header (magic, version, length), the JSON chunk (length, "JSON", text padded with
  // spaces to 4 bytes), then the BIN chunk as it is.
  if (written.size() < 20) throw IoError("glTF serialisation failed");
  const std::size_t jsonLength = readU32(written, 12);
  if (20 + jsonLength > written.size()) throw IoError("glTF serialisation failed");
  std::string json = restoreEmptyObjects(written.substr(20, jsonLength));
  while (json.size() % 4) json += ' ';
  const std::string rest = written.substr(20 + jsonLength);
  std::string glb = written.substr(0, 8);
  appendU32(glb, std::uint32_t(12 + 8 + json.size() + rest.size()));
  appendU32(glb, std::uint32_t(json.size()));
  glb += "JSON";
  glb += json;
  glb += rest;
  return glb;
}

/// The points as glTF's 32-bit floats; InvalidInput when one lies beyond their range (a finite
/// double there would be written as inf, and the file could not be read again).
std::vector<float> toFloats(const glm::dvec3* p, std::size_t n) {
  std::vector<float> f(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      f[3 * i + k] = static_cast<float>(p[i][k]);
      if (!std::isfinite(f[3 * i + k]))
        throw InvalidInput("a point (" + std::to_string(p[i].x) + ", " + std::to_string(p[i].y) +
                           ", " + std::to_string(p[i].z) +
                           ") lies outside the range of glTF's 32-bit floats (about 3.4e38)");
    }
  return f;
}

}  // namespace

std::string encodeGltf(const GltfDocument& doc, const std::vector<glm::dvec3>& points,
                       bool binary) {
  if (points.size() != doc.numPoints)
    throw std::invalid_argument("encodeGltf: " + std::to_string(points.size()) + " points for " +
                                std::to_string(doc.numPoints));
  tinygltf::Model m = doc.model;
  consolidateBuffers(m);
  const std::vector<int> uses = accessorUses(m);

  // Meshes referenced by nodes the traversal did not reach must stay as they are.
  std::vector<char> usedOutside(m.meshes.size(), 0), claimed(m.meshes.size(), 0);
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (!doc.reached[n] && m.nodes[n].mesh >= 0 &&
        static_cast<std::size_t>(m.nodes[n].mesh) < m.meshes.size())
      usedOutside[m.nodes[n].mesh] = 1;

  for (std::size_t ii = 0; ii < doc.instances.size(); ++ii) {
    const GltfDocument::Instance& inst = doc.instances[ii];
    int meshIndex = inst.mesh;
    const bool inPlace = !claimed[meshIndex] && !usedOutside[meshIndex];
    claimed[meshIndex] = 1;
    if (!inPlace) {
      m.meshes.push_back(m.meshes[inst.mesh]);
      meshIndex = static_cast<int>(m.meshes.size() - 1);
      if (inst.node >= 0) m.nodes[inst.node].mesh = meshIndex;
    }
    // The primitives of this instance, grouped by range.
    std::map<int, std::vector<const GltfDocument::PrimitiveRef*>> byRange;
    for (const GltfDocument::PrimitiveRef& ref : doc.primitives)
      if (ref.instance == static_cast<int>(ii)) byRange[ref.range].push_back(&ref);

    for (const auto& [rangeIndex, refs] : byRange) {
      const GltfDocument::Range& range = doc.ranges[rangeIndex];
      const std::vector<float> xyz = toFloats(points.data() + range.first, range.count);
      // POSITION: in place when only this mesh's primitives of this range use the accessor.
      int refsHere = 0;
      for (const auto& prim : m.meshes[meshIndex].primitives)
        for (const auto& kv : prim.attributes)
          if (kv.second == range.accessor) ++refsHere;
      int posAccessor = range.accessor;
      if (inPlace && isDenseFloatVec3(m, range.accessor) && refsHere == uses[range.accessor] &&
          range.count > 0 && ownsItsBytes(m, range.accessor))
        overwriteVec3(m, range.accessor, xyz, true);
      else if (range.count > 0)
        posAccessor = addVec3Accessor(m, xyz, true);

      // NORMAL: recomputed from this instance's triangles on this range.
      std::set<int> normalAccessors;
      for (const auto* ref : refs) {
        const auto& attrs = m.meshes[meshIndex].primitives[ref->primitive].attributes;
        const auto it = attrs.find("NORMAL");
        if (it != attrs.end()) normalAccessors.insert(it->second);
      }
      int normalAccessor = -1;
      if (!normalAccessors.empty() && range.count > 0) {
        std::vector<glm::dvec3> sum(range.count, glm::dvec3(0.0));
        for (const auto* ref : refs)
          for (std::size_t t = ref->firstTriangle; t < ref->firstTriangle + ref->numTriangles;
               ++t) {
            const auto& tri = doc.triangles[t];
            const glm::dvec3 n =
                glm::cross(points[tri[1]] - points[tri[0]], points[tri[2]] - points[tri[0]]);
            for (int k = 0; k < 3; ++k) sum[tri[k] - range.first] += n;
          }
        // Fallback for vertices on no triangle: the old normal, transformed to world space.
        const int oldNormals = *normalAccessors.begin();
        const std::vector<double> old = readAccessor(doc.model, doc.name, oldNormals, 3, "NORMAL");
        glm::dmat3 normalMatrix = glm::dmat3(inst.world);
        if (std::abs(glm::determinant(normalMatrix)) > 0)
          normalMatrix = glm::transpose(glm::inverse(normalMatrix));
        std::vector<glm::dvec3> normals(range.count);
        for (std::size_t k = 0; k < range.count; ++k) {
          double len = glm::length(sum[k]);
          if (len > 0 && std::isfinite(len)) {
            normals[k] = sum[k] / len;
            continue;
          }
          glm::dvec3 n(0.0);
          if (old.size() == 3 * range.count)
            n = normalMatrix * glm::dvec3(old[3 * k], old[3 * k + 1], old[3 * k + 2]);
          len = glm::length(n);
          normals[k] = (len > 0 && std::isfinite(len)) ? n / len : glm::dvec3(0, 0, 1);
        }
        const std::vector<float> nf = toFloats(normals.data(), normals.size());
        int normalRefsHere = 0;
        for (const auto& prim : m.meshes[meshIndex].primitives)
          for (const auto& kv : prim.attributes)
            if (kv.second == oldNormals) ++normalRefsHere;
        int refsInRange = 0;
        for (const auto* ref : refs) {
          const auto& attrs = m.meshes[meshIndex].primitives[ref->primitive].attributes;
          const auto it = attrs.find("NORMAL");
          if (it != attrs.end() && it->second == oldNormals) ++refsInRange;
        }
        if (inPlace && normalAccessors.size() == 1 && isDenseFloatVec3(m, oldNormals) &&
            m.accessors[oldNormals].count == range.count && normalRefsHere == uses[oldNormals] &&
            refsInRange == normalRefsHere && ownsItsBytes(m, oldNormals)) {
          overwriteVec3(m, oldNormals, nf, false);
          normalAccessor = oldNormals;
        } else {
          normalAccessor = addVec3Accessor(m, nf, false);
        }
      }

      for (const auto* ref : refs) {
        tinygltf::Primitive& prim = m.meshes[meshIndex].primitives[ref->primitive];
        prim.attributes["POSITION"] = posAccessor;
        if (normalAccessor >= 0 && prim.attributes.count("NORMAL"))
          prim.attributes["NORMAL"] = normalAccessor;
        if (inst.mirrored && isTriangleMode(prim.mode)) {
          // Baking a mirroring transform flips the winding: store the world-oriented triangles.
          std::vector<std::uint32_t> idx;
          idx.reserve(3 * ref->numTriangles);
          for (std::size_t t = ref->firstTriangle; t < ref->firstTriangle + ref->numTriangles; ++t)
            for (int k = 0; k < 3; ++k)
              idx.push_back(static_cast<std::uint32_t>(doc.triangles[t][k] - range.first));
          if (!idx.empty()) {
            prim.indices = addIndexAccessor(m, idx);
            prim.mode = TINYGLTF_MODE_TRIANGLES;
          }
        }
      }
    }
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (doc.reached[n]) {
      tinygltf::Node& node = m.nodes[n];
      node.matrix.clear();
      node.translation.clear();
      node.rotation.clear();
      node.scale.clear();
    }
  return serialize(m, binary);
}

std::string encodePlainGltf(const std::vector<glm::dvec3>& points,
                            const std::vector<std::array<int, 3>>& triangles,
                            const std::vector<glm::dvec3>& normals, bool binary) {
  if (!normals.empty() && normals.size() != points.size())
    throw std::invalid_argument("encodePlainGltf: one normal per point expected");
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "GreenCage";
  m.buffers.emplace_back();
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = addVec3Accessor(m, toFloats(points.data(), points.size()), true);
  if (!normals.empty()) {
    std::vector<glm::dvec3> unit = normals;
    for (glm::dvec3& n : unit)
      if (!(glm::length(n) > 0)) n = glm::dvec3(0, 0, 1);  // glTF normals must be unit vectors
    prim.attributes["NORMAL"] = addVec3Accessor(m, toFloats(unit.data(), unit.size()), false);
  }
  if (triangles.empty()) {
    prim.mode = TINYGLTF_MODE_POINTS;
  } else {
    std::vector<std::uint32_t> idx;
    idx.reserve(3 * triangles.size());
    for (const auto& t : triangles)
      for (int k = 0; k < 3; ++k) idx.push_back(static_cast<std::uint32_t>(t[k]));
    prim.indices = addIndexAccessor(m, idx);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
  }
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return serialize(m, binary);
}

}  // namespace gc
