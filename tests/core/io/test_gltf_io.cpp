// Tests of glTF reading (node transforms, instancing, modes) and deformed writing (.gltf/.glb).
#include <catch2/catch.hpp>

#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/gltf_io.h"
#include "core/io/mesh.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

/// Writes small glTF assets by hand: binary data, buffer views and accessors.
struct GltfBuilder {
  std::string bin;
  std::vector<std::string> views, accessors;

  int view(const void* data, std::size_t n) {
    while (bin.size() % 4) bin += '\0';
    views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(bin.size()) +
                    ",\"byteLength\":" + std::to_string(n) + "}");
    bin.append(static_cast<const char*>(data), n);
    return static_cast<int>(views.size() - 1);
  }
  int floats(const std::vector<float>& v, int comps, std::size_t countOverride = 0) {
    const int bv = view(v.data(), v.size() * 4);
    const char* type = comps == 2 ? "VEC2" : comps == 3 ? "VEC3" : "SCALAR";
    const std::size_t count = countOverride ? countOverride : v.size() / comps;
    accessors.push_back("{\"bufferView\":" + std::to_string(bv) + ",\"componentType\":5126,\"count\":" +
                        std::to_string(count) + ",\"type\":\"" + type + "\"}");
    return static_cast<int>(accessors.size() - 1);
  }
  int indices(const std::vector<std::uint16_t>& v) {
    const int bv = view(v.data(), v.size() * 2);
    accessors.push_back("{\"bufferView\":" + std::to_string(bv) + ",\"componentType\":5123,\"count\":" +
                        std::to_string(v.size()) + ",\"type\":\"SCALAR\"}");
    return static_cast<int>(accessors.size() - 1);
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
    return s;
  }
  /// The asset JSON; `bufferUri` empty: the buffer embedded as a data URI.
  std::string json(const std::string& meshes, const std::string& nodes, const std::string& scenes,
                   const std::string& bufferUri = "") const {
    const std::string uri = bufferUri.empty() ? "data:application/octet-stream;base64," + base64(bin) : bufferUri;
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":" + scenes + ",\"nodes\":" + nodes +
           ",\"meshes\":" + meshes + ",\"accessors\":[" + join(accessors) + "],\"bufferViews\":[" +
           join(views) + "],\"buffers\":[{\"byteLength\":" + std::to_string(bin.size()) + ",\"uri\":\"" + uri +
           "\"}]}";
  }
};

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

/// A one-triangle mesh with NORMAL and TEXCOORD_0 and indices; returns the mesh JSON.
std::string triangleMesh(GltfBuilder& b) {
  const int pos = b.floats(kTriangle, 3);
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, 3);
  const int uv = b.floats({0, 0, 1, 0, 0, 1}, 2);
  const int idx = b.indices({0, 1, 2});
  return "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" +
         std::to_string(nrm) + ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"indices\":" + std::to_string(idx) +
         "}]}]";
}

tinygltf::Model loadWithTinygltf(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool glb = readFileBytes(path).substr(0, 4) == "glTF";
  const bool ok = glb ? loader.LoadBinaryFromFile(&m, &err, &warn, path)
                      : loader.LoadASCIIFromFile(&m, &err, &warn, path);
  INFO(err);
  REQUIRE(ok);
  return m;
}

std::vector<float> accessorFloats(const tinygltf::Model& m, int a) {
  const tinygltf::Accessor& acc = m.accessors[a];
  const tinygltf::BufferView& v = m.bufferViews[acc.bufferView];
  const int comps = acc.type == TINYGLTF_TYPE_VEC3 ? 3 : acc.type == TINYGLTF_TYPE_VEC2 ? 2 : 1;
  const std::size_t stride = v.byteStride ? v.byteStride : 4 * comps;
  std::vector<float> out(acc.count * comps);
  for (std::size_t i = 0; i < acc.count; ++i)
    std::memcpy(&out[i * comps], m.buffers[v.buffer].data.data() + v.byteOffset + acc.byteOffset + i * stride,
                4 * comps);
  return out;
}

void checkNear(const glm::dvec3& a, const glm::dvec3& b) {
  CHECK(a.x == Approx(b.x).margin(1e-6));
  CHECK(a.y == Approx(b.y).margin(1e-6));
  CHECK(a.z == Approx(b.z).margin(1e-6));
}

}  // namespace

TEST_CASE("glTF: hierarchical node transforms (TRS) are applied to positions", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  // Parent: translate (1,2,3) and scale 2; child: translate (0,0,1), rotate 90 degrees about z.
  const std::string nodes =
      "[{\"translation\":[1,2,3],\"scale\":[2,2,2],\"children\":[1]},"
      "{\"mesh\":0,\"translation\":[0,0,1],\"rotation\":[0,0,0.70710678118654757,0.70710678118654757]}]";
  TempFolder dir("gltf");
  const std::string p = dir.write("trs.gltf", b.json(meshes, nodes, "[{\"nodes\":[0]}]"));
  const Mesh mesh = readMesh(p);
  REQUIRE(mesh.numPoints() == 3);
  checkNear(mesh.points()[0], {1, 2, 5});
  checkNear(mesh.points()[1], {1, 4, 5});
  checkNear(mesh.points()[2], {-1, 2, 5});
  CHECK(mesh.hasNormals());
  REQUIRE(mesh.triangles().size() == 1);
  CHECK(mesh.triangles()[0] == std::array<int, 3>{0, 1, 2});
}

TEST_CASE("glTF: matrix transforms, a mesh instanced twice, deformed write", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  const std::string nodes =
      "[{\"mesh\":0,\"translation\":[10,0,0]},"
      "{\"mesh\":0,\"matrix\":[2,0,0,0, 0,2,0,0, 0,0,2,0, 0,5,0,1]}]";
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(dir.write("twice.gltf", b.json(meshes, nodes, "[{\"nodes\":[0,1]}]")));
  REQUIRE(mesh.numPoints() == 6);
  CHECK(mesh.points()[1] == glm::dvec3(11, 0, 0));
  CHECK(mesh.points()[4] == glm::dvec3(2, 5, 0));
  CHECK(mesh.triangles().size() == 2);
  CHECK(mesh.triangles()[1] == std::array<int, 3>{3, 4, 5});

  // Deform: the first instance folded into the x-z plane, the second lifted by 1.
  std::vector<glm::dvec3> moved = mesh.points();
  for (int i = 0; i < 3; ++i) moved[i] = glm::dvec3(moved[i].x, 0, moved[i].y);
  for (int i = 3; i < 6; ++i) moved[i] += glm::dvec3(0, 0, 1);
  const std::string out = dir.file("twice_out.gltf");
  mesh.write(out, moved);

  const Mesh back = readMesh(out);
  REQUIRE(back.numPoints() == 6);
  for (int i = 0; i < 6; ++i) CHECK(back.points()[i] == moved[i]);

  const tinygltf::Model m = loadWithTinygltf(out);
  REQUIRE(m.nodes.size() == 2);
  for (const auto& n : m.nodes) {
    CHECK(n.matrix.empty());
    CHECK(n.translation.empty());
    CHECK(n.rotation.empty());
    CHECK(n.scale.empty());
  }
  CHECK(m.nodes[0].mesh != m.nodes[1].mesh);  // each instance has its own positions
  REQUIRE(m.meshes.size() == 2);
  CHECK(m.buffers.size() == 1);
  for (int inst = 0; inst < 2; ++inst) {
    const tinygltf::Primitive& prim = m.meshes[m.nodes[inst].mesh].primitives[0];
    const tinygltf::Accessor& pos = m.accessors[prim.attributes.at("POSITION")];
    REQUIRE(pos.minValues.size() == 3);
    REQUIRE(pos.maxValues.size() == 3);
    for (int k = 0; k < 3; ++k) {
      double lo = 1e300, hi = -1e300;
      for (int i = 0; i < 3; ++i) {
        lo = std::min(lo, moved[3 * inst + i][k]);
        hi = std::max(hi, moved[3 * inst + i][k]);
      }
      CHECK(pos.minValues[k] == lo);
      CHECK(pos.maxValues[k] == hi);
    }
    // Normals recomputed: the folded triangle faces -y, the lifted one still +z.
    const std::vector<float> n = accessorFloats(m, prim.attributes.at("NORMAL"));
    REQUIRE(n.size() == 9);
    const glm::dvec3 expected = inst == 0 ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1);
    for (int i = 0; i < 3; ++i) checkNear({n[3 * i], n[3 * i + 1], n[3 * i + 2]}, expected);
    // Other attributes carried through unchanged.
    CHECK(accessorFloats(m, prim.attributes.at("TEXCOORD_0")) == std::vector<float>{0, 0, 1, 0, 0, 1});
  }
}

TEST_CASE("glTF: .glb round trip, and .gltf with an external buffer", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  const std::string nodes = "[{\"mesh\":0,\"translation\":[0.5,0,0],\"scale\":[1,3,1]}]";
  TempFolder dir("gltf");
  std::ofstream(dir.file("model.bin"), std::ios::binary) << b.bin;
  const std::string in = dir.write("ext.gltf", b.json(meshes, nodes, "[{\"nodes\":[0]}]", "model.bin"));
  const Mesh mesh = readMesh(in);
  REQUIRE(mesh.numPoints() == 3);
  CHECK(mesh.points()[2] == glm::dvec3(0.5, 3, 0));

  std::vector<glm::dvec3> moved = mesh.points();
  for (auto& p : moved) p *= 2.0;
  const std::string glb = dir.file("out.glb");
  mesh.write(glb, moved);
  CHECK(readFileBytes(glb).substr(0, 4) == "glTF");
  const Mesh back = readMesh(glb);
  REQUIRE(back.numPoints() == 3);
  for (int i = 0; i < 3; ++i) CHECK(back.points()[i] == moved[i]);

  // .glb in, .glb and .gltf out again.
  back.write(dir.file("again.glb"), back.points());
  CHECK(readMesh(dir.file("again.glb")).points() == moved);
  fs::create_directories(dir.path / "elsewhere");
  back.write(dir.file("elsewhere/again.gltf"), back.points());
  CHECK(readFileBytes(dir.file("elsewhere/again.gltf")).find("data:application/octet-stream;base64") !=
        std::string::npos);
  CHECK(readMesh(dir.file("elsewhere/again.gltf")).points() == moved);
}

TEST_CASE("glTF: strips, fans, non-indexed triangles and lines", "[gltf_io]") {
  GltfBuilder b;
  const int quad = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, 3);
  const int tri = b.floats(kTriangle, 3);
  const std::string q = std::to_string(quad), t = std::to_string(tri);
  const std::string meshes = "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + q + "},\"mode\":5}," +
                             "{\"attributes\":{\"POSITION\":" + q + "},\"mode\":6}," +
                             "{\"attributes\":{\"POSITION\":" + t + "}}," +
                             "{\"attributes\":{\"POSITION\":" + t + "},\"mode\":1}]}]";
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(dir.write("modes.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")));
  // Two distinct POSITION accessors: 4 + 3 points; shared ones are not duplicated.
  REQUIRE(mesh.numPoints() == 7);
  const std::vector<std::array<int, 3>> expected = {{0, 1, 2}, {2, 1, 3}, {0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
  CHECK(mesh.triangles() == expected);
  std::vector<glm::dvec3> moved = mesh.points();
  for (auto& p : moved) p.z += 1;
  mesh.write(dir.file("modes.glb"), moved);
  const Mesh back = readMesh(dir.file("modes.glb"));
  CHECK(back.points() == moved);
  CHECK(back.triangles() == expected);
}

TEST_CASE("glTF: a mirroring transform flips triangles in world space and in the output", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  TempFolder dir("gltf");
  const Mesh mesh =
      readMesh(dir.write("mirror.gltf", b.json(meshes, "[{\"mesh\":0,\"scale\":[-1,1,1]}]", "[{\"nodes\":[0]}]")));
  REQUIRE(mesh.triangles().size() == 1);
  CHECK(mesh.triangles()[0] == std::array<int, 3>{0, 2, 1});
  const auto& p = mesh.points();
  const glm::dvec3 n = glm::cross(p[mesh.triangles()[0][1]] - p[0], p[mesh.triangles()[0][2]] - p[0]);
  CHECK(n.z > 0);  // still facing +z, as the mirrored asset is rendered
  mesh.write(dir.file("mirror_out.gltf"), p);
  const Mesh back = readMesh(dir.file("mirror_out.gltf"));
  CHECK(back.points() == p);
  CHECK(back.triangles() == mesh.triangles());
}

TEST_CASE("glTF: cross-format output as OBJ", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(dir.write("x.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")));
  mesh.write(dir.file("x.obj"), mesh.points());
  const ObjModel obj = readObjFile(dir.file("x.obj"));
  CHECK(obj.positions == mesh.points());
  REQUIRE(obj.normals.size() == 3);
  CHECK(obj.normals[0] == glm::dvec3(0, 0, 1));
  CHECK(triangulateObjFaces(obj) == mesh.triangles());
}

TEST_CASE("glTF: bad input is InvalidInput naming the file", "[gltf_io]") {
  TempFolder dir("gltf");
  auto msg = [&](const std::string& name, const std::string& text) {
    const std::string p = dir.write(name, text);
    return invalidInputMessage([&] { readMesh(p); });
  };
  const std::string e = dir.file("e.gltf");
  CHECK(msg("e.gltf", "") == e + ": empty file, not a glTF asset");
  CHECK(msg("e.gltf", std::string("\x00\x01garbage\xff", 10)) == e + ": not a glTF asset (neither JSON nor GLB)");
  CHECK_THAT(msg("e.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {"),
             Catch::StartsWith(e + ": invalid glTF"));
  CHECK_THAT(msg("e.glb", std::string("glTF\x02\0\0\0\x10\0\0\0", 12)), Catch::StartsWith(dir.file("e.glb") + ": invalid glTF"));

  GltfBuilder b1;
  const int pos = b1.floats(kTriangle, 3);
  const int idx = b1.indices({0, 1, 5});
  const std::string m1 = "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                         "},\"indices\":" + std::to_string(idx) + "}]}]";
  CHECK(msg("e.gltf", b1.json(m1, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")) ==
        e + ": mesh 0 primitive 0: index 5 out of range (3 vertices)");

  GltfBuilder b2;
  const int big = b2.floats(kTriangle, 3, 10);  // claims 10 elements over 3
  const std::string m2 = "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(big) + "}}]}]";
  CHECK(msg("e.gltf", b2.json(m2, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")) ==
        e + ": mesh 0 primitive 0 POSITION (accessor 0) reads past the end of its buffer");

  GltfBuilder b3;
  b3.floats(kTriangle, 3);
  CHECK(msg("e.gltf", b3.json("[]", "[{}]", "[{\"nodes\":[0]}]")) == e + ": no mesh positions in the scene");

  CHECK_THROWS_AS(readMesh(dir.file("missing.glb")), IoError);
}

TEST_CASE("glTF: images, textures and materials are kept (embedded in the output)", "[gltf_io]") {
  // A real 1x1 PNG, embedded as a data URI; the output must carry the same bytes.
  const std::string png64 =
      "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkYPhfDwAChwGA60e6kgAAAABJRU5ErkJggg==";
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  std::string json = b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]");
  json.pop_back();  // add images, textures and a material to the asset object
  json += ",\"images\":[{\"uri\":\"data:image/png;base64," + png64 +
          "\"}],\"textures\":[{\"source\":0}],\"materials\":[{\"name\":\"skin\",\"pbrMetallicRoughness\":"
          "{\"baseColorTexture\":{\"index\":0}}}]}";
  json.replace(json.find("\"primitives\":[{"), 15, "\"primitives\":[{\"material\":0,");
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(dir.write("tex.gltf", json));
  for (const char* out : {"tex.glb", "tex_out.gltf"}) {
    INFO(out);
    mesh.write(dir.file(out), mesh.points());
    const tinygltf::Model m = loadWithTinygltf(dir.file(out));
    REQUIRE(m.images.size() == 1);
    CHECK(m.images[0].width == 1);  // decodable: the PNG bytes survived
    REQUIRE(m.images[0].bufferView >= 0);
    CHECK(m.images[0].mimeType == "image/png");
    const tinygltf::BufferView& v = m.bufferViews[m.images[0].bufferView];
    const std::string bytes(reinterpret_cast<const char*>(m.buffers[v.buffer].data.data()) + v.byteOffset, v.byteLength);
    CHECK(bytes.substr(1, 3) == "PNG");
    CHECK(bytes.size() == 70);
    REQUIRE(m.materials.size() == 1);
    CHECK(m.materials[0].name == "skin");
    CHECK(m.materials[0].pbrMetallicRoughness.baseColorTexture.index == 0);
    CHECK(m.meshes[0].primitives[0].material == 0);
  }
}

TEST_CASE("glTF: sparse accessors are applied to positions", "[gltf_io]") {
  GltfBuilder b;
  const int pos = b.floats(kTriangle, 3);
  const std::uint16_t which = 1;
  const int iv = b.view(&which, 2);
  const std::vector<float> value = {5, 5, 5};
  const int vv = b.view(value.data(), 12);
  b.accessors[pos].pop_back();
  b.accessors[pos] += ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(iv) +
                      ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(vv) + "}}}";
  const std::string meshes = "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}]}]";
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(dir.write("sparse.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")));
  REQUIRE(mesh.numPoints() == 3);
  CHECK(mesh.points()[0] == glm::dvec3(0, 0, 0));
  CHECK(mesh.points()[1] == glm::dvec3(5, 5, 5));
  CHECK(mesh.points()[2] == glm::dvec3(0, 1, 0));
  std::vector<glm::dvec3> moved = mesh.points();
  moved[1] = glm::dvec3(7, 7, 7);
  mesh.write(dir.file("sparse_out.glb"), moved);
  CHECK(readMesh(dir.file("sparse_out.glb")).points() == moved);
}

TEST_CASE("glTF: index accessors must be unsigned integers; a huge index is reported exactly",
          "[gltf_io]") {
  TempFolder dir("gltf");
  const std::string e = dir.file("e.gltf");
  auto msg = [&](const GltfBuilder& b, int pos, int idx) {
    const std::string meshes =
        "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
        "},\"indices\":" + std::to_string(idx) + "}]}]";
    const std::string p =
        dir.write("e.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]"));
    return invalidInputMessage([&] { readMesh(p); });
  };
  const std::string notInteger =
      "; glTF indices are unsigned integers (5121 UNSIGNED_BYTE, 5123 "
      "UNSIGNED_SHORT or 5125 UNSIGNED_INT)";
  {
    // FLOAT indices, once ordinary and once beyond 2^63 (undefined behaviour in the old message).
    for (const float value : {1.0f, 1e19f}) {
      GltfBuilder b;
      const int pos = b.floats(kTriangle, 3);
      const int idx = b.floats({0, value, 2}, 1);
      CHECK(msg(b, pos, idx) ==
            e + ": mesh 0 primitive 0 indices (accessor 1) have component type 5126 FLOAT" +
                notInteger);
    }
  }
  {
    GltfBuilder b;  // signed SHORT indices
    const int pos = b.floats(kTriangle, 3);
    const std::int16_t v[3] = {0, 1, 2};
    const int bv = b.view(v, sizeof v);
    b.accessors.push_back("{\"bufferView\":" + std::to_string(bv) +
                          ",\"componentType\":5122,\"count\":3,\"type\":\"SCALAR\"}");
    CHECK(msg(b, pos, 1) ==
          e + ": mesh 0 primitive 0 indices (accessor 1) have component type 5122 SHORT" +
              notInteger);
  }
  {
    GltfBuilder b;  // the largest UNSIGNED_INT
    const int pos = b.floats(kTriangle, 3);
    const std::uint32_t v[3] = {0, 4294967295u, 2};
    const int bv = b.view(v, sizeof v);
    b.accessors.push_back("{\"bufferView\":" + std::to_string(bv) +
                          ",\"componentType\":5125,\"count\":3,\"type\":\"SCALAR\"}");
    CHECK(msg(b, pos, 1) == e + ": mesh 0 primitive 0: index 4294967295 out of range (3 vertices)");
  }
  {
    GltfBuilder b;  // sparse indices of FLOAT type
    const int pos = b.floats(kTriangle, 3);
    const float which = 1e19f;
    const int iv = b.view(&which, 4);
    const std::vector<float> value = {5, 5, 5};
    const int vv = b.view(value.data(), 12);
    b.accessors[pos].pop_back();
    b.accessors[pos] +=
        ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(iv) +
        ",\"componentType\":5126},\"values\":{\"bufferView\":" + std::to_string(vv) + "}}}";
    const std::string meshes =
        "[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}]}]";
    const std::string p =
        dir.write("s.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]"));
    CHECK_THAT(
        invalidInputMessage([&] { readMesh(p); }),
        Catch::EndsWith("sparse indices have component type 5126 FLOAT; glTF sparse indices are "
                        "unsigned integers (5121, 5123 or 5125)"));
  }
}

TEST_CASE("glTF: an embedded crafted JPEG is kept as bytes, never decoded", "[gltf_io]") {
  // The 9 bytes that make Debian's stb_image 2.27 write past a Huffman table.
  const std::string evil("\xff\xd8\xff\xc4\x00\xec\x00\xff\x35", 9);
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  const int iv = b.view(evil.data(), evil.size());
  for (const bool inView : {false, true}) {
    INFO((inView ? "buffer view" : "data URI"));
    std::string json = b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]");
    json.pop_back();
    json += inView ? ",\"images\":[{\"bufferView\":" + std::to_string(iv) +
                         ",\"mimeType\":\"image/jpeg\"}]}"
                   : ",\"images\":[{\"uri\":\"data:image/jpeg;base64," + base64(evil) + "\"}]}";
    TempFolder dir("gltf");
    const Mesh mesh = readMesh(dir.write("evil.gltf", json));
    CHECK(mesh.numPoints() == 3);
    mesh.write(dir.file("evil_out.glb"), mesh.points());
    CHECK(readFileBytes(dir.file("evil_out.glb")).find(evil) != std::string::npos);
  }
}

TEST_CASE("glTF: positions whose bytes other data also reads are not overwritten in place",
          "[gltf_io]") {
  // Nine zero floats: the positions of a degenerate triangle, and (through a second view over the
  // same first bytes) its three UNSIGNED_BYTE indices 0, 0, 0. Writing new positions into those
  // bytes would change the indices (the fuzzer found "index 16256 out of range" on reading back).
  GltfBuilder b;
  const std::vector<float> zeros(9, 0.0f);
  const int pos = b.floats(zeros, 3);
  b.views.push_back("{\"buffer\":0,\"byteOffset\":0,\"byteLength\":3}");
  b.accessors.push_back("{\"bufferView\":" + std::to_string(b.views.size() - 1) +
                        ",\"componentType\":5121,\"count\":3,\"type\":\"SCALAR\"}");
  const std::string meshes = "[{\"primitives\":[{\"attributes\":{\"POSITION\":" +
                             std::to_string(pos) + "},\"indices\":" +
                             std::to_string(b.accessors.size() - 1) + "}]}]";
  TempFolder dir("gltf");
  const Mesh mesh =
      readMesh(dir.write("overlap.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")));
  REQUIRE(mesh.numPoints() == 3);
  const std::vector<glm::dvec3> moved = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  mesh.write(dir.file("overlap_out.gltf"), moved);
  const Mesh back = readMesh(dir.file("overlap_out.gltf"));
  REQUIRE(back.numPoints() == 3);
  for (int i = 0; i < 3; ++i) CHECK(back.points()[i] == moved[i]);
  REQUIRE(back.triangles().size() == 1);
  CHECK(back.triangles()[0] == std::array<int, 3>{0, 0, 0});
}

TEST_CASE("glTF: interleaved positions and normals are still overwritten in place", "[gltf_io]") {
  // One view with stride 24: position (x, y, z) then normal (x, y, z) per vertex.
  GltfBuilder b;
  const std::vector<float> interleaved = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
  const int view = b.view(interleaved.data(), interleaved.size() * 4);
  b.views[std::size_t(view)].insert(b.views[std::size_t(view)].size() - 1, ",\"byteStride\":24");
  b.accessors.push_back("{\"bufferView\":" + std::to_string(view) +
                        ",\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}");
  b.accessors.push_back("{\"bufferView\":" + std::to_string(view) +
                        ",\"byteOffset\":12,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}");
  const int idx = b.indices({0, 1, 2});
  const std::string meshes =
      "[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1},\"indices\":" +
      std::to_string(idx) + "}]}]";
  TempFolder dir("gltf");
  const Mesh mesh =
      readMesh(dir.write("interleaved.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]}]")));
  const std::vector<glm::dvec3> moved = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  mesh.write(dir.file("interleaved_out.gltf"), moved);
  const tinygltf::Model m = loadWithTinygltf(dir.file("interleaved_out.gltf"));
  REQUIRE(m.accessors.size() == 3);  // nothing appended: both attributes written where they were
  CHECK(m.meshes[0].primitives[0].attributes.at("POSITION") == 0);
  const std::vector<float> p = accessorFloats(m, 0);
  CHECK(p == std::vector<float>{0, 0, 1, 1, 0, 1, 0, 1, 1});
}

TEST_CASE("glTF: an asset with an empty scene is written so that it reads back", "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  TempFolder dir("gltf");
  const Mesh mesh = readMesh(
      dir.write("scenes.gltf", b.json(meshes, "[{\"mesh\":0}]", "[{\"nodes\":[0]},{}]")));
  const std::vector<glm::dvec3> moved = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  for (const char* name : {"scenes_out.gltf", "scenes_out.glb"}) {
    INFO(name);
    mesh.write(dir.file(name), moved);
    const Mesh back = readMesh(dir.file(name));
    REQUIRE(back.numPoints() == 3);
    CHECK(back.points() == moved);
    CHECK(loadWithTinygltf(dir.file(name)).scenes.size() == 2);
  }
}

TEST_CASE("glTF: a point beyond the range of 32-bit floats is refused, not written as inf",
          "[gltf_io]") {
  GltfBuilder b;
  const std::string meshes = triangleMesh(b);
  TempFolder dir("gltf");
  const Mesh mesh =
      readMesh(dir.write("far.gltf", b.json(meshes, "[{\"mesh\":0,\"translation\":[1e39,0,0]}]",
                                            "[{\"nodes\":[0]}]")));
  REQUIRE(mesh.numPoints() == 3);
  CHECK(mesh.points()[0].x == 1e39);
  const std::string message =
      invalidInputMessage([&] { mesh.write(dir.file("far_out.glb"), mesh.points()); });
  CHECK_THAT(message, Catch::Contains("outside the range of glTF's 32-bit floats"));
  CHECK_FALSE(dir.exists("far_out.glb"));
}
