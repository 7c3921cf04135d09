// Tests of the OBJ reader/rewriter and the Mesh over it: every element kept, normals recomputed,
// negative indices, polygons, file:line errors, and the shared sample meshes.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/mesh.h"
#include "core/io/obj_io.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Every kind of statement GreenCage must keep.
const char* const kFullObj =
    "# exported by hand\n"
    "mtllib scene.mtl\n"
    "o thing\n"
    "v 0 0 0 1.0\n"
    "v 1 0 0 0.5 0.25 0.125\n"
    "v 1 1 0\r\n"
    "v 0 1 0   # trailing comment\n"
    "v 0.5 0.5 1\n"
    "vt 0 0\n"
    "vt 1 0\n"
    "vt 1 1\n"
    "vt 0 1 0\n"
    "vn 0 0 1\n"
    "vn 0 0 -1\n"
    "vp 0.2 0.3\n"
    "g group1 group2\n"
    "usemtl red\n"
    "s 1\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "s off\n"
    "f 1//2 5//2 2//2\r\n"
    "f -4/-3 -3/-2 -1/-1\n"
    "f 4 3 5\n"
    "l 1 2 3\n"
    "l 4/1 5/2\n"
    "cstype bezier\n"
    "\n"
    "   \tf 2 3 5\n";

}  // namespace

TEST_CASE("OBJ: every element is parsed, indices resolved", "[obj_io]") {
  const ObjModel m = parseObj(kFullObj, "full.obj");
  REQUIRE(m.positions.size() == 5);
  CHECK(m.positions[4] == glm::dvec3(0.5, 0.5, 1));
  CHECK(m.numTexcoords == 4);
  REQUIRE(m.normals.size() == 2);
  CHECK(m.normals[1] == glm::dvec3(0, 0, -1));
  REQUIRE(m.numFaces() == 5);
  CHECK(m.faceStart == std::vector<std::size_t>{0, 4, 7, 10, 13, 16});
  // Negative indices count back from the last element defined so far (5 v, 4 vt at line 22).
  CHECK(std::vector<int>(m.cornerV.begin() + 7, m.cornerV.begin() + 10) == std::vector<int>{1, 2, 4});
  CHECK(std::vector<int>(m.cornerVt.begin() + 7, m.cornerVt.begin() + 10) == std::vector<int>{1, 2, 3});
  REQUIRE(m.cornerVt.size() == m.cornerV.size());
  REQUIRE(m.cornerVn.size() == m.cornerV.size());
  CHECK(m.cornerVt[4] == -1);  // "1//2"
  CHECK(m.cornerVn[4] == 1);
  CHECK(m.cornerVn[10] == -1);
  REQUIRE(m.numPolylines() == 2);
  CHECK(m.lineV == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(m.lineLines == std::vector<int>{24, 25});
  std::vector<int> vLines, fLines;
  findObjLines(m, &vLines, &fLines);
  CHECK(vLines == std::vector<int>{4, 5, 6, 7, 8});
  CHECK(fLines == std::vector<int>{19, 21, 22, 23, 28});
}

TEST_CASE("OBJ: polygons triangulate as (v0, vi, vi+1) in their place", "[obj_io]") {
  const ObjModel m = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
                              "f 1 2 3\nf 1 2 3 4\nf 1 2 3 4 5\n",
                              "poly.obj");
  std::vector<int> faceOf;
  const auto t = triangulateObjFaces(m, &faceOf);
  const std::vector<std::array<int, 3>> expected = {{0, 1, 2}, {0, 1, 2}, {0, 2, 3},
                                                    {0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  CHECK(t == expected);
  CHECK(faceOf == std::vector<int>{0, 1, 1, 2, 2, 2});
  CHECK(m.numTriangles() == 6);
}

TEST_CASE("OBJ: forward references are allowed", "[obj_io]") {
  const ObjModel m = parseObj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "fwd.obj");
  CHECK(m.cornerV == std::vector<int>{0, 1, 2});
}

TEST_CASE("OBJ: writing the same positions keeps every other byte", "[obj_io]") {
  TempFolder dir("obj");
  const std::string in = dir.write("full.obj", kFullObj);
  const Mesh mesh = readMesh(in);
  CHECK(mesh.numPoints() == 5);
  CHECK(mesh.triangles().size() == 2 + 1 + 1 + 1 + 1);
  CHECK(mesh.hasNormals());
  const std::string out = dir.file("copy.obj");
  mesh.write(out, mesh.points());
  const std::vector<std::string> a = splitLines(kFullObj), b = splitLines(readFileBytes(out));
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("line " << i + 1 << ": " << a[i] << " -> " << b[i]);
    if (startsWith(a[i], "v ")) {
      CHECK(startsWith(b[i], "v "));
    } else if (startsWith(a[i], "vn ")) {
      CHECK(startsWith(b[i], "vn "));
    } else {
      CHECK(a[i] == b[i]);  // f, vt, l, o, g, s, usemtl, mtllib, vp, cstype, comments, CRLF
    }
  }
  CHECK(b[3] == "v 0 0 0 1.0");
  CHECK(b[4] == "v 1 0 0 0.5 0.25 0.125");
  CHECK(b[5] == "v 1 1 0\r");  // the CRLF line break kept
  CHECK(b[6] == "v 0 1 0   # trailing comment");
  const ObjModel back = readObjFile(out);
  CHECK(back.positions == mesh.points());
  CHECK(back.cornerV == parseObj(kFullObj, "x").cornerV);
}

TEST_CASE("OBJ: deformed positions are written in %.17g and read back exactly", "[obj_io]") {
  TempFolder dir("obj");
  const Mesh mesh = readMesh(dir.write("m.obj", kFullObj));
  std::vector<glm::dvec3> moved = mesh.points();
  for (auto& p : moved) p = p * (1.0 / 3.0) + glm::dvec3(0.1, -1e-17, 12345.678901234567);
  const std::string out = dir.file("moved.obj");
  mesh.write(out, moved);
  const ObjModel back = readObjFile(out);
  REQUIRE(back.positions.size() == moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i) CHECK(back.positions[i] == moved[i]);
  CHECK(back.numTexcoords == 4);
  CHECK_THROWS_AS(mesh.write(dir.file("bad.obj"), std::vector<glm::dvec3>(2)), std::invalid_argument);
}

TEST_CASE("OBJ: normals are recomputed, area-weighted, from the deformed geometry", "[obj_io]") {
  // A tent: two triangles sharing edge 1-2, one of twice the area; vn 1 is shared by both,
  // vn 2 by the first only, vn 3 by none (kept as is).
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "vn 0 0 1\nvn 0 0 1\nvn 0.6 0.8 0\n"
      "f 1//2 2//1 3//1\n"
      "f 2//1 4//1 3//1\n";
  TempFolder dir("obj");
  const Mesh mesh = readMesh(dir.write("tent.obj", text));
  // Lift vertex 4 to z = 1 and stretch the first triangle along x by 2 (area doubles).
  std::vector<glm::dvec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const std::string out = dir.file("tent_out.obj");
  mesh.write(out, p);
  const ObjModel back = readObjFile(out);
  REQUIRE(back.normals.size() == 3);
  const glm::dvec3 n1 = glm::cross(p[1] - p[0], p[2] - p[0]);
  const glm::dvec3 n2 = glm::cross(p[3] - p[1], p[2] - p[1]);
  const glm::dvec3 shared = glm::normalize(n1 + n2);
  CHECK(back.normals[0].x == Approx(shared.x).margin(1e-15));
  CHECK(back.normals[0].y == Approx(shared.y).margin(1e-15));
  CHECK(back.normals[0].z == Approx(shared.z).margin(1e-15));
  CHECK(back.normals[1] == glm::dvec3(0, 0, 1));
  CHECK(back.normals[2] == glm::dvec3(0.6, 0.8, 0));
  // Turning the mesh upside down (180 degrees about x) flips the recomputed normals.
  const ObjModel model = readObjFile(dir.file("tent.obj"));
  std::vector<glm::dvec3> flipped = model.positions;
  for (auto& q : flipped) q = glm::dvec3(q.x, -q.y, -q.z);
  const auto nn = recomputeObjNormals(model, flipped);
  CHECK(nn[1] == glm::dvec3(0, 0, -1));
  CHECK(nn[0] == glm::dvec3(0, 0, -1));
}

TEST_CASE("OBJ: bad input is reported with file and line", "[obj_io]") {
  const std::string n = "bad.obj";
  auto msg = [&](const std::string& text) { return invalidInputMessage([&] { parseObj(text, n); }); };
  CHECK(msg("v 0 0 0\nv 1 x 0\n") == "bad.obj:2: bad number 'x' in vertex");
  CHECK(msg("v 0 0 nan\n") == "bad.obj:1: coordinate is not a finite number 'nan'");
  CHECK(msg("v 0 -inf 0\n") == "bad.obj:1: coordinate is not a finite number '-inf'");
  CHECK(msg("v 1e999 0 0\n") == "bad.obj:1: coordinate is not a finite number '1e999'");
  CHECK(msg("v 0 0\n") == "bad.obj:1: vertex needs 3 coordinates");
  CHECK(msg("v 0 0 0 junk\n") == "bad.obj:1: unexpected text 'junk'");
  CHECK(msg("v 0 0 0\nvn 0 1\n") == "bad.obj:2: normal needs 3 coordinates");
  CHECK(msg("v 0 0 0\nvt\n") == "bad.obj:2: texture coordinate needs 1 coordinate");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\n# c\nf 1 2 9\n") == "bad.obj:5: face index 9 out of range (3 vertices)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n") ==
        "bad.obj:4: face index 0 is not valid (OBJ indices start at 1)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n") ==
        "bad.obj:4: face index -4 out of range (3 vertices so far)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n") ==
        "bad.obj:5: texture coordinate index 2 out of range (1 vt)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//3\n") ==
        "bad.obj:5: normal index 3 out of range (1 vn)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nf 1 2\n") == "bad.obj:3: face with 2 vertices (at least 3 needed)");
  CHECK(msg("v 0 0 0\nl 1\n") == "bad.obj:2: line element with 1 vertex (at least 2 needed)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nl 1 7\n") == "bad.obj:3: line index 7 out of range (2 vertices)");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n") == "bad.obj:4: bad face corner '1/x'");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n") == "bad.obj:4: bad face corner '3x'");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n") ==
        "bad.obj:4: face index 2147483648 out of range");
  CHECK(msg("") == "bad.obj: no vertices");
  CHECK(msg("# just a comment\n\n") == "bad.obj: no vertices");
  CHECK(msg(std::string("v 0 0 0\n\x7f\x45\x4c\x46\x02\x01\x00\x00", 16)) ==
        "bad.obj:2: binary data, not a text file");
  // Truncated files: a cut in the middle of a vertex or a face.
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1") == "bad.obj:3: vertex needs 3 coordinates");
  CHECK(msg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2") == "bad.obj:4: face with 2 vertices (at least 3 needed)");
}

TEST_CASE("OBJ: a missing file is an IoError, a non-mesh extension InvalidInput", "[obj_io]") {
  CHECK_THROWS_AS(readMesh("/nonexistent/greencage/model.obj"), IoError);
  CHECK_THROWS_WITH(readMesh("model.stl"), Catch::Contains("unsupported mesh format"));
  CHECK(meshFileFormatOf("A.OBJ") == MeshFileFormat::Obj);
  CHECK(meshFileFormatOf("dir.v2/x.GlB") == MeshFileFormat::Glb);
}

TEST_CASE("OBJ: plain writer and cross-format output to glTF", "[obj_io]") {
  TempFolder dir("obj");
  const Mesh mesh = readMesh(dir.write("q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                               "f 1//1 2//1 3//1 4//1\n"));
  CHECK(mesh.isPlanar());
  std::vector<glm::dvec3> moved = mesh.points();
  for (auto& p : moved) p += glm::dvec3(0, 0, 2);
  const std::string glb = dir.file("q.glb");
  mesh.write(glb, moved);
  const Mesh back = readMesh(glb);
  REQUIRE(back.numPoints() == 4);
  CHECK(back.hasNormals());
  CHECK(back.triangles() == mesh.triangles());
  for (std::size_t i = 0; i < 4; ++i) CHECK(back.points()[i] == moved[i]);  // exact in float
  const std::string plain = encodePlainObj(moved, mesh.triangles(), computeVertexNormals(moved, mesh.triangles()));
  CHECK(plain.find("vn 0 0 1\n") != std::string::npos);
  CHECK(plain.find("f 1//1 3//3 4//4\n") != std::string::npos);
}

TEST_CASE("OBJ: every shared sample mesh and cage reads", "[obj_io][shared-data]") {
  const fs::path root = GREENCAGE_SHARED_DATA;
  if (!fs::is_directory(root)) {
    WARN("shared data folder " << root << " not found; skipped");
    return;
  }
  int count = 0;
  for (const char* sub : {"meshes", "cages", "2d"}) {
    if (!fs::is_directory(root / sub)) continue;
    for (const auto& e : fs::directory_iterator(root / sub)) {
      if (e.path().extension() != ".obj") continue;
      INFO(e.path());
      // The README's known failures are geometric (self-crossing, open, inward); all parse.
      Mesh m;
      REQUIRE_NOTHROW(m = readMesh(e.path().string()));
      CHECK(m.numPoints() > 0);
      ++count;
    }
  }
  CHECK(count > 0);
  // Spot checks against the README's vertex / face counts.
  if (fs::exists(root / "meshes" / "spot.obj")) {
    const Mesh spot = readMesh((root / "meshes" / "spot.obj").string());
    CHECK(spot.numPoints() == 2930);
    CHECK(spot.triangles().size() == 5856);
  }
  if (fs::exists(root / "meshes" / "stanford-bunny.obj")) {
    const Mesh bunny = readMesh((root / "meshes" / "stanford-bunny.obj").string());
    CHECK(bunny.numPoints() == 35947);  // unreferenced vertices included
    CHECK(bunny.triangles().size() == 69451);
  }
  if (fs::exists(root / "meshes" / "bar.obj")) {
    TempFolder dir("obj");
    const Mesh bar = readMesh((root / "meshes" / "bar.obj").string());
    std::vector<glm::dvec3> moved = bar.points();
    for (auto& p : moved) p = glm::dvec3(p.y, -p.x, p.z * 1.5);
    bar.write(dir.file("bar.obj"), moved);
    CHECK(readMesh(dir.file("bar.obj")).points() == moved);
  }
}
