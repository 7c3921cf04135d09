// Tests of cage file reading (.cage2, 2D/3D OBJ, glTF) into CageFile, and cage writing.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/cage_io.h"
#include "core/util/errors.h"
#include "support/cage_family.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

using Loops = std::vector<std::vector<int>>;

CageFile objCage(const std::string& text, const std::string& name = "c.obj") {
  return cageFromObj(parseObj(text, name));
}

}  // namespace

TEST_CASE("cage2: loops, comments, blank lines, closing vertex dropped", "[cage_io]") {
  TempFolder dir("cage");
  const std::string p = dir.write("sq.cage2",
                                  "# outer square, counter-clockwise\n"
                                  "\n"
                                  "0 0\n"
                                  "4 0\n"
                                  "4 4  # corner\n"
                                  "0,4\n"
                                  "0 0\n"
                                  "\n"
                                  "\r\n"
                                  "# hole, clockwise\n"
                                  "1 1\n"
                                  "1 3\n"
                                  "3 3\n"
                                  "3 1\n");
  const CageFile c = readCageFile(p);
  CHECK(c.dim == 2);
  REQUIRE(c.vertices.size() == 8);
  CHECK(c.vertices[3] == glm::dvec3(0, 4, 0));
  CHECK(c.vertices[4] == glm::dvec3(1, 1, 0));
  CHECK(c.loops == Loops{{0, 1, 2, 3}, {4, 5, 6, 7}});
  CHECK(c.loopLines == std::vector<int>{3, 11});
  CHECK(c.vertexLines[4] == 11);
  CHECK(c.triangles.empty());
}

TEST_CASE("cage2: bad input names file and line", "[cage_io]") {
  auto msg = [](const std::string& text) { return invalidInputMessage([&] { parseCage2(text, "c.cage2"); }); };
  CHECK(msg("0 0\n1 0 0\n") == "c.cage2:2: expected 2 numbers (x y), found 3");
  CHECK(msg("0 0\n1\n") == "c.cage2:2: expected 2 numbers (x y), found 1");
  CHECK(msg("0 0\n1 nan\n") == "c.cage2:2: not a finite number 'nan'");
  CHECK(msg("0 0\nx 1\n") == "c.cage2:2: bad number 'x'");
  CHECK(msg("") == "c.cage2: no vertices");
  CHECK(msg("# nothing\n\n") == "c.cage2: no vertices");
  CHECK(msg(std::string("0 0\n\x00\x01", 6)) == "c.cage2:2: binary data, not a text file");
  CHECK(msg("0 0\n1 0\n1") == "c.cage2:3: expected 2 numbers (x y), found 1");  // truncated
}

TEST_CASE("2D OBJ: closed polylines are the loops, in file order", "[cage_io]") {
  const CageFile c = objCage(
      "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv 1 1 0\nv 1 3 0\nv 3 3 0\nv 3 1 0\n"
      "l 1 2 3 4 1\n"
      "l 5 6 7 8 5\n");
  CHECK(c.dim == 2);
  CHECK(c.loops == Loops{{0, 1, 2, 3}, {4, 5, 6, 7}});
  CHECK(c.loopLines == std::vector<int>{9, 10});
}

TEST_CASE("2D OBJ: two-index segments are chained into loops", "[cage_io]") {
  const CageFile c = objCage(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 0\nv 6 5 0\nv 6 6 0\n"
      "l 1 2\nl 3 4\nl 2 3\nl 4 1\n"  // out of order
      "l 5 6\nl 7 6\nl 7 5\n");       // one segment reversed
  CHECK(c.loops == Loops{{0, 1, 2, 3}, {4, 5, 6}});
  CHECK(c.loopLines == std::vector<int>{8, 12});
}

TEST_CASE("2D OBJ: open or branching polylines are errors with a line", "[cage_io]") {
  CHECK(invalidInputMessage([] { objCage("v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n"); }) ==
        "c.obj:4: open polyline: vertex 3 is not joined back to vertex 1");
  CHECK(invalidInputMessage([] { objCage("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 2 0\nl 1 2\nl 2 3\nl 3 1\nl 4 3\n"); }) ==
        "c.obj:6: vertex 3 joins more than two polyline ends (the polylines branch)");
  CHECK(invalidInputMessage([] { objCage("v 0 0 0\nv 1 0 0\nv 1 1 0\n"); }) ==
        "c.obj: a 2D cage (every z = 0) needs `l` polylines or faces");
}

TEST_CASE("2D OBJ: without polylines, the faces' boundary gives the loops", "[cage_io]") {
  // A square split into two counter-clockwise triangles: the loop runs counter-clockwise.
  const CageFile ccw = objCage("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  CHECK(ccw.dim == 2);
  CHECK(ccw.loops == Loops{{0, 1, 2, 3}});
  // Clockwise faces: the loop follows them (the faces stay on its inside).
  const CageFile cw = objCage("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 3 2\nf 1 4 3\n");
  CHECK(cw.loops == Loops{{2, 1, 0, 3}});  // from the first boundary edge (2->1)
  // A square ring of four quads: outer loop counter-clockwise, the hole clockwise.
  const CageFile ring = objCage(
      "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\nv 1 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\n"
      "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  REQUIRE(ring.loops.size() == 2);
  CHECK(ring.loops[0] == std::vector<int>{0, 1, 2, 3});
  CHECK(ring.loops[1] == std::vector<int>{5, 4, 7, 6});
  CHECK(ring.loopLines == std::vector<int>{9, 9});
}

TEST_CASE("3D OBJ: polygons triangulated in place, unreferenced vertices kept", "[cage_io]") {
  const CageFile c = objCage(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 9 9 9\n"
      "f 1 2 5\n"
      "f 1 4 3 2\n"
      "f -6 -2 -3\n"
      "l 1 2\n");
  CHECK(c.dim == 3);
  CHECK(c.vertices.size() == 6);  // vertex 6 is referenced by nothing: kept
  const std::vector<std::array<int, 3>> expected = {{0, 1, 4}, {0, 3, 2}, {0, 2, 1}, {0, 4, 3}};
  CHECK(c.triangles == expected);
  CHECK(c.triangleLines == std::vector<int>{7, 8, 8, 9});
  REQUIRE(c.warnings.size() == 1);
  CHECK_THAT(c.warnings[0], Catch::Contains("polylines ignored"));
}

TEST_CASE("3D OBJ cage: bad input names file and line", "[cage_io]") {
  TempFolder dir("cage");
  const std::string p = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 9\n");
  CHECK(invalidInputMessage([&] { readCageFile(p); }) == p + ":6: face index 9 out of range (4 vertices)");
  const std::string q = dir.write("nan.obj", "v 0 0 0\nv 1 0 nan\n");
  CHECK(invalidInputMessage([&] { readCageFile(q); }) == q + ":2: coordinate is not a finite number 'nan'");
  const std::string r = dir.write("nofaces.obj", "v 0 0 0\nv 1 0 1\n");
  CHECK_THAT(invalidInputMessage([&] { readCageFile(r); }), Catch::StartsWith(r + ": no faces"));
  CHECK_THROWS_AS(readCageFile(dir.file("missing.cage2")), IoError);
  CHECK_THAT(invalidInputMessage([&] { readCageFile("cage.ply"); }), Catch::Contains("unsupported cage format"));
}

TEST_CASE("glTF cage: primitives merged in world space, duplicates welded", "[cage_io]") {
  // Two triangles in two primitives sharing an edge by position only.
  const std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],"
      "\"nodes\":[{\"mesh\":0,\"translation\":[0,0,1]}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}},{\"attributes\":{\"POSITION\":1}}]}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},"
      "{\"bufferView\":1,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":36}],"
      "\"buffers\":[{\"byteLength\":72,\"uri\":\"data:application/octet-stream;base64,"
      // (0,0,0) (1,0,0) (0,1,0) | (1,0,0) (1,1,0) (0,1,0) as little-endian floats
      "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAA\"}]}";
  TempFolder dir("cage");
  const CageFile c = readCageFile(dir.write("c.gltf", json));
  CHECK(c.dim == 3);
  REQUIRE(c.vertices.size() == 4);
  CHECK(c.vertices[3] == glm::dvec3(1, 1, 1));
  const std::vector<std::array<int, 3>> expected = {{0, 1, 2}, {1, 3, 2}};
  CHECK(c.triangles == expected);
  REQUIRE(c.warnings.size() == 1);
  CHECK_THAT(c.warnings[0], Catch::Contains("2 duplicate vertices welded"));
}

TEST_CASE("cage writing round trips: 3D OBJ, 2D .cage2 and 2D OBJ", "[cage_io]") {
  TempFolder dir("cage");
  const Cage3 cube = test::cubeCage();
  writeCageFile(dir.file("cube.obj"), cube);
  const CageFile c3 = readCageFile(dir.file("cube.obj"));
  CHECK(c3.dim == 3);
  CHECK(c3.vertices == cube.vertices);
  CHECK(c3.triangles == cube.faces);

  const Cage2 holed = test::squareWithHoleCage();
  for (const char* name : {"holed.cage2", "holed.obj"}) {
    INFO(name);
    writeCageFile(dir.file(name), holed);
    const CageFile c2 = readCageFile(dir.file(name));
    CHECK(c2.dim == 2);
    REQUIRE(c2.vertices.size() == holed.vertices.size());
    for (std::size_t i = 0; i < holed.vertices.size(); ++i)
      CHECK(glm::dvec2(c2.vertices[i]) == holed.vertices[i]);
    // Edges loop by loop reproduce the cage's edges in order.
    std::vector<std::array<int, 2>> edges;
    for (const auto& loop : c2.loops)
      for (std::size_t k = 0; k < loop.size(); ++k) edges.push_back({loop[k], loop[(k + 1) % loop.size()]});
    CHECK(edges == holed.faces);
  }
  CHECK_THROWS_AS(writeCageFile(dir.file("cube.cage2"), cube), InvalidInput);
  CHECK_THROWS_AS(writeCageFile(dir.file("cube.stl"), cube), InvalidInput);
}

TEST_CASE("cage writing: .cage2 refuses a numbering it cannot keep; OBJ keeps it", "[cage_io]") {
  TempFolder dir("cage");
  Cage2 c;
  c.vertices = {{0, 0}, {1, 1}, {1, 0}};
  c.faces = {{0, 2}, {2, 1}, {1, 0}};  // loop 0 -> 2 -> 1
  CHECK_THROWS_AS(writeCageFile(dir.file("c.cage2"), c), InvalidInput);
  CHECK(!fs::exists(dir.file("c.cage2")));
  writeCageFile(dir.file("c.obj"), c);
  CHECK(readCageFile(dir.file("c.obj")).loops == Loops{{0, 2, 1}});
  Cage2 open;
  open.vertices = {{0, 0}, {1, 0}, {1, 1}};
  open.faces = {{0, 1}, {1, 2}};
  CHECK_THROWS_AS(writeCageFile(dir.file("open.obj"), open), InvalidInput);
}

TEST_CASE("every shared sample cage reads as a cage", "[cage_io][shared-data]") {
  const fs::path root = GREENCAGE_SHARED_DATA;
  if (!fs::is_directory(root)) {
    WARN("shared data folder " << root << " not found; skipped");
    return;
  }
  int count = 0;
  for (const char* sub : {"cages", "2d"}) {
    if (!fs::is_directory(root / sub)) continue;
    for (const auto& e : fs::directory_iterator(root / sub)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() != ".obj" || name.find("cage") == std::string::npos) continue;
      INFO(e.path());
      CageFile c;
      REQUIRE_NOTHROW(c = readCageFile(e.path().string()));
      if (std::string(sub) == "2d") {
        CHECK(c.dim == 2);
        CHECK(c.loops.size() == 1);  // every 2D sample cage is one polygon
      } else {
        CHECK(c.dim == 3);
        CHECK(!c.triangles.empty());
      }
      ++count;
    }
  }
  CHECK(count > 0);
  if (fs::exists(root / "cages" / "armadilloman_cage.obj")) {
    const CageFile c = readCageFile((root / "cages" / "armadilloman_cage.obj").string());
    CHECK(c.vertices.size() == 110);
    CHECK(c.triangles.size() == 216);
  }
  if (fs::exists(root / "2d" / "long-fish-linear-cage.obj")) {
    const CageFile c = readCageFile((root / "2d" / "long-fish-linear-cage.obj").string());
    REQUIRE(c.loops.size() == 1);
    CHECK(c.loops[0].size() == 8);
  }
}
