// The command-line contract (README "Command line"), exercised by running build/greencage as a
// user would.
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/cagegen/cage_benchmark_models.h"
#include "core/geometry/winding_number.h"
#include "core/io/cage_io.h"
#include "core/io/image.h"
#include "core/io/obj_io.h"
#include "core/io/points_io.h"
#include "core/geometry/procedural_shapes.h"
#include "core/io/temporary_files.h"
#include "support/image_region.h"
#include "support/run_in_folder.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

/// The executable under test: GREENCAGE_TEST_EXECUTABLE when set (to run these tests against
/// another build), else the one built with the tests.
std::string executable() {
  const char* other = std::getenv("GREENCAGE_TEST_EXECUTABLE");
  return other != nullptr && *other != '\0' ? other : GREENCAGE_EXECUTABLE;
}

struct Result {
  int status;
  std::string out, err;
};

/// A fresh folder per test case, where the command runs.
struct Workspace {
  gc::test::TempFolder folder{"cli"};
  const fs::path& dir = folder.path;
  std::string path(const std::string& name) const { return folder.file(name); }
  std::string write(const std::string& name, const std::string& text) const {
    return folder.write(name, text);
  }
  std::string read(const std::string& name) const { return folder.read(name); }
  bool exists(const std::string& name) const { return folder.exists(name); }
  /// Files in the folder, to check that nothing (no temporary) was left behind.
  std::size_t fileCount() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }

  Result run(const std::string& args) const {
    const gc::test::CommandResult r = gc::test::runInFolder(dir, "'" + executable() + "' " + args);
    return {r.status, r.out, r.err};
  }
};

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
    "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

std::vector<std::vector<double>> parseRows(const std::string& text, char sep) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream ls(line);
    std::string item;
    while (std::getline(ls, item, sep))
      if (!item.empty()) row.push_back(std::strtod(item.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

int countLines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("version and help flags on every command", "[cli]") {
  Workspace w;
  const Result v = w.run("--version");
  CHECK(v.status == 0);
  CHECK_THAT(v.out, Contains("greencage"));
  for (const std::string cmd : {"", "coords ", "deform ", "bench ", "example ", "cage "}) {
    const Result h = w.run(cmd + "--help");
    INFO(cmd);
    CHECK(h.status == 0);
    CHECK_THAT(h.out, Contains("Usage"));
  }
}

TEST_CASE("coords: Green on the cube reproduces the points", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("p.txt", "# inside\n0.5 0.5 0.5\n0.3,0.2,0.7\n0.25 0.25 0.25\n0.5 0.5 0.999\n");
  const Result r = w.run("coords --cage cube.obj --points p.txt --method green --out c.csv");
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto rows = parseRows(w.read("c.csv"), ',');
  REQUIRE(rows.size() == 4);
  const double pts[4][3] = {
      {0.5, 0.5, 0.5}, {0.3, 0.2, 0.7}, {0.25, 0.25, 0.25}, {0.5, 0.5, 0.999}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == 20);
    double sum = 0;
    for (int k = 0; k < 8; ++k) sum += rows[i][k];
    CHECK(sum == Approx(1.0).margin(1e-12));
  }
  // Reproduction: sum phi v + sum psi n = eta (normals of the 12 faces, per the file's order).
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const double n[12][3] = {{0, 0, -1}, {0, 0, -1}, {0, 0, 1},  {0, 0, 1},  {0, -1, 0}, {0, -1, 0},
                           {0, 1, 0},  {0, 1, 0},  {-1, 0, 0}, {-1, 0, 0}, {1, 0, 0},  {1, 0, 0}};
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      double x = 0;
      for (int a = 0; a < 8; ++a) x += rows[i][a] * v[a][k];
      for (int j = 0; j < 12; ++j) x += rows[i][8 + j] * n[j][k];
      CHECK(x == Approx(pts[i][k]).margin(1e-10));
    }
  // Without --out the CSV goes to standard output, identical.
  const Result s = w.run("coords --cage cube.obj --points p.txt --method green");
  CHECK(s.status == 0);
  CHECK(s.out == w.read("c.csv"));
}

TEST_CASE("coords: MVC on a .cage2 polygon with a hole", "[cli]") {
  Workspace w;
  w.write("h.cage2", "0 0\n4 0\n4 4\n0 4\n\n1 1\n1 3\n3 3\n3 1\n");
  w.write("p.txt", "0.5 0.5\n3.5 2\n2 0.5\n");
  const Result r = w.run("coords --cage h.cage2 --points p.txt --method mvc");
  REQUIRE(r.status == 0);
  const auto rows = parseRows(r.out, ',');
  REQUIRE(rows.size() == 3);
  for (const auto& row : rows) {
    REQUIRE(row.size() == 8);
    double sum = 0;
    for (double x : row) sum += x;
    CHECK(sum == Approx(1.0));
  }
}

TEST_CASE("coords and deform: harmonic on a polygon with a hole and on the cube", "[cli][harmonic]") {
  Workspace w;
  // 2D: a square with a square hole; rows are phi_0..phi_7 then x y (0 inside).
  w.write("h.cage2", "0 0\n4 0\n4 4\n0 4\n\n1 1\n1 3\n3 3\n3 1\n");
  w.write("p.txt", "0.5 0.5\n3.5 2\n2 0.5\n6 6\n");
  const double v2[8][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
  const double p2[4][2] = {{0.5, 0.5}, {3.5, 2}, {2, 0.5}, {6, 6}};
  const Result r = w.run("coords --cage h.cage2 --points p.txt --method harmonic --mesh-size 0.05");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("1 point(s) lie outside the cage"));
  const auto rows = parseRows(r.out, ',');
  REQUIRE(rows.size() == 4);
  for (std::size_t i = 0; i < 3; ++i) {
    REQUIRE(rows[i].size() == 10);
    double sum = 0, x = 0, y = 0;
    for (int a = 0; a < 8; ++a) {
      CHECK(rows[i][a] >= -1e-12);  // positive inside
      sum += rows[i][a];
      x += rows[i][a] * v2[a][0];
      y += rows[i][a] * v2[a][1];
    }
    CHECK(sum == Approx(1.0).margin(1e-9));
    CHECK(x == Approx(p2[i][0]).margin(1e-9));
    CHECK(y == Approx(p2[i][1]).margin(1e-9));
    CHECK(rows[i][8] == 0.0);
    CHECK(rows[i][9] == 0.0);
  }
  // Outside: no weights, the point itself in the last columns.
  for (int a = 0; a < 8; ++a) CHECK(rows[3][a] == 0.0);
  CHECK(rows[3][8] == 6.0);
  CHECK(rows[3][9] == 6.0);

  // Deformed by a translation of the cage: inside points move with it, the outside one stays.
  w.write("moved.cage2", "1 0\n5 0\n5 4\n1 4\n\n2 1\n2 3\n4 3\n4 1\n");
  const Result d = w.run("deform --cage h.cage2 --deformed-cage moved.cage2 --points p.txt "
                         "--method harmonic --mesh-size 0.05 --out -");
  REQUIRE(d.status == 0);
  const auto moved = parseRows(d.out, ' ');
  REQUIRE(moved.size() == 4);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(moved[i][0] == Approx(p2[i][0] + 1.0).margin(1e-9));
    CHECK(moved[i][1] == Approx(p2[i][1]).margin(1e-9));
  }
  CHECK(moved[3][0] == 6.0);
  CHECK(moved[3][1] == 6.0);

  // 3D: the unit cube, a coarse mesh; rows are phi_0..phi_7 then x y z.
  w.write("cube.obj", kCube);
  w.write("c.txt", "0.5 0.5 0.5\n0.3 0.2 0.7\n");
  const Result c = w.run("coords --cage cube.obj --points c.txt --method harmonic --mesh-size 0.2");
  REQUIRE(c.status == 0);
  const auto cube = parseRows(c.out, ',');
  REQUIRE(cube.size() == 2);
  const double v3[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                           {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const double p3[2][3] = {{0.5, 0.5, 0.5}, {0.3, 0.2, 0.7}};
  for (std::size_t i = 0; i < 2; ++i) {
    REQUIRE(cube[i].size() == 11);
    for (int k = 0; k < 3; ++k) {
      double x = 0;
      for (int a = 0; a < 8; ++a) x += cube[i][a] * v3[a][k];
      CHECK(x == Approx(p3[i][k]).margin(1e-9));
    }
  }
  // A mesh size out of range is bad input.
  const Result bad = w.run("coords --cage cube.obj --points c.txt --method harmonic --mesh-size 0.9");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("--mesh-size must be in [0.001, 0.5]"));
}

TEST_CASE("deform: points, meshes and distortion", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  // The deformed cage: the cube scaled by 2 (same faces).
  w.write("cube2.obj", "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 2 2 0\nv 0 0 2\nv 2 0 2\nv 0 2 2\nv 2 2 2\n" +
                           std::string(kCube).substr(std::string(kCube).find("f ")));
  w.write("p.txt", "0.5 0.5 0.5\n0.1 0.2 0.3\n");
  Result r = w.run(
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
      "--distortion-out d.txt --out o.txt");
  REQUIRE(r.status == 0);
  auto rows = parseRows(w.read("o.txt"), ' ');
  REQUIRE(rows.size() == 2);
  CHECK(rows[0][0] == Approx(1.0));
  CHECK(rows[1][2] == Approx(0.6));
  auto dist = parseRows(w.read("d.txt"), ' ');
  REQUIRE(dist.size() == 2);
  CHECK(dist[0].size() == 1);
  CHECK(dist[0][0] == Approx(1.0).margin(1e-9));

  // A mesh with normals and texture coordinates keeps every element.
  w.write("tri.obj",
          "# a model\nv 0.2 0.2 0.2\nv 0.8 0.2 0.2\nv 0.2 0.8 0.2\nvt 0 0\nvt 1 0\nvt 0 1\n"
          "vn 0 0 1\nusemtl skin\nf 1/1/1 2/2/1 3/3/1\n");
  r = w.run(
      "deform --cage cube.obj --deformed-cage cube2.obj --mesh tri.obj --method mvc --out t2.obj");
  REQUIRE(r.status == 0);
  const std::string t2 = w.read("t2.obj");
  CHECK_THAT(t2, Contains("# a model") && Contains("vt 1 0") && Contains("usemtl skin") &&
                     Contains("f 1/1/1 2/2/1 3/3/1"));
  CHECK_THAT(t2, Contains("v 1.6000000000000001 0.40000000000000002 0.40000000000000002") ||
                     Contains("v 1.6 0.4 0.4") || Contains("v 1.6000000000000001 0.4"));

  // glTF output by extension.
  r = w.run(
      "deform --cage cube.obj --deformed-cage cube2.obj --mesh tri.obj --method green --out "
      "t2.glb");
  CHECK(r.status == 0);
  CHECK(w.exists("t2.glb"));
}

TEST_CASE("deform 2D: distortion has the conformality residual, Green conformal", "[cli]") {
  Workspace w;
  w.write("l.cage2", "0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n");
  w.write("l2.cage2", "0 0\n2.2 0.1\n2 1.2\n1 1\n1.1 2\n-0.1 2\n");
  w.write("p.txt", "0.5 0.5\n1.5 0.5\n0.5 1.5\n");
  const Result r = w.run(
      "deform --cage l.cage2 --deformed-cage l2.cage2 --points p.txt "
      "--method green --distortion-out d.txt --out o.txt");
  REQUIRE(r.status == 0);
  const auto d = parseRows(w.read("d.txt"), ' ');
  REQUIRE(d.size() == 3);
  for (const auto& row : d) {
    REQUIRE(row.size() == 2);
    CHECK(row[0] == Approx(1.0).margin(1e-8));
    CHECK(row[1] < 1e-8);
  }
  const auto o = parseRows(w.read("o.txt"), ' ');
  REQUIRE(o.size() == 3);
  CHECK(o[0].size() == 2);
}

TEST_CASE("points outside the cage are counted apart from those on it", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  // One on a face, one at a corner, two outside, one inside.
  w.write("p.txt", "0.5 0.5 0\n1 1 1\n3 3 3\n-2 0.5 0.5\n0.5 0.5 0.5\n");
  for (const std::string command : {"coords", "deform"}) {
    INFO(command);
    const std::string job = command == "coords"
                                ? "coords --cage cube.obj --points p.txt --method green --out o.txt"
                                : "deform --cage cube.obj --deformed-cage cube.obj --points p.txt "
                                  "--method green --out o.txt";
    const Result r = w.run(job);
    CHECK(r.status == 0);
    CHECK_THAT(r.err, Contains("2 point(s) lie on the cage"));
    CHECK_THAT(r.err, Contains("2 point(s) lie outside the cage"));
  }
  w.write("in.txt", "0.5 0.5 0\n1 1 1\n0.5 0.5 0.5\n");
  const Result onlyOn = w.run("coords --cage cube.obj --points in.txt --method green --out o.txt");
  CHECK(onlyOn.status == 0);
  CHECK_THAT(onlyOn.err, !Contains("outside"));
}

TEST_CASE("points on the cage are valid input: a warning with their count", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("p.txt", "0.5 0.5 0\n1 1 1\n0.5 0.5 0.5\n");
  const Result r = w.run("coords --cage cube.obj --points p.txt --method green --out c.csv");
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Contains("2 point(s) lie on the cage"));
  const auto rows = parseRows(w.read("c.csv"), ',');
  REQUIRE(rows.size() == 3);
  double s0 = 0, s1 = 0;
  for (int k = 0; k < 8; ++k) {
    s0 += rows[0][k];
    s1 += rows[1][k];
  }
  CHECK(s0 == Approx(0.5).margin(1e-12));    // on a face
  CHECK(s1 == Approx(0.125).margin(1e-12));  // at a corner: the solid-angle fraction
}

TEST_CASE("inverted cages are flipped with a warning", "[cli]") {
  Workspace w;
  // Reverse every face: "f a b c" -> "f a c b".
  std::istringstream in(kCube);
  std::string line, text;
  while (std::getline(in, line)) {
    if (line[0] == 'f') {
      std::istringstream ls(line.substr(2));
      std::string a, b, c;
      ls >> a >> b >> c;
      line = "f " + a + " " + c + " " + b;
    }
    text += line + "\n";
  }
  w.write("inv.obj", text);
  w.write("p.txt", "0.5 0.5 0.5\n");
  const Result r = w.run("coords --cage inv.obj --points p.txt --method green");
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Contains("inward"));
  const auto rows = parseRows(r.out, ',');
  double s = 0;
  for (int k = 0; k < 8; ++k) s += rows.at(0).at(k);
  CHECK(s == Approx(1.0));
}

TEST_CASE("self-intersecting cages: a warning naming the first pair and the count, exit 0",
          "[cli][self-intersections]") {
  Workspace w;
  // Two unit cubes overlapping in [0.5, 1] x [0.5, 1] x [0, 0.5] (neither first vertex inside the
  // other cube, so no component is re-oriented).
  std::string two = kCube;
  two += "v 0.5 0.5 -0.5\nv 1.5 0.5 -0.5\nv 0.5 1.5 -0.5\nv 1.5 1.5 -0.5\n"
         "v 0.5 0.5 0.5\nv 1.5 0.5 0.5\nv 0.5 1.5 0.5\nv 1.5 1.5 0.5\n"
         "f 9 11 12\nf 9 12 10\nf 13 14 16\nf 13 16 15\nf 9 10 14\nf 9 14 13\n"
         "f 11 15 16\nf 11 16 12\nf 9 13 15\nf 9 15 11\nf 10 12 16\nf 10 16 14\n";
  w.write("two.obj", two);
  w.write("cube.obj", kCube);
  w.write("model.obj", "v 0.2 0.2 0.2\nv 0.4 0.2 0.2\nv 0.2 0.4 0.2\nf 1 2 3\n");
  w.write("p.txt", "0.2 0.2 0.2\n");
  // A loop whose vertex 3 lies on edge 0, and whose edge 3 runs back along it.
  w.write("touching.cage2", "0 0\n4 0\n4 4\n2 0\n");
  w.write("p2.txt", "3 1\n");
  const std::string warning = "the cage intersects or touches itself";
  for (const std::string& args :
       {std::string("coords --cage two.obj --points p.txt --method mvc --out c.csv"),
        std::string("deform --cage two.obj --deformed-cage two.obj --points p.txt --method green "
                    "--out d.txt"),
        std::string("render model.obj two.obj --out r.png --size 64x48")}) {
    const Result r = w.run(args);
    INFO(args << "\nstderr: " << r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.err, Contains("two.obj: faces ") && Contains(" intersect (") &&
                          Contains(" intersecting pairs)") && Contains(warning));
  }
  CHECK(w.exists("c.csv"));
  CHECK(w.exists("d.txt"));
  CHECK(w.exists("r.png"));
  const Result r2 = w.run("coords --cage touching.cage2 --points p2.txt --method mvc --out c2.csv");
  CHECK(r2.status == 0);
  CHECK_THAT(r2.err, Contains("touching.cage2: edges 0 and 2 intersect (2 intersecting pairs)") &&
                         Contains(warning));
  // A clean cage: no warning.
  const Result clean = w.run("coords --cage cube.obj --points p.txt --method mvc --out c3.csv");
  CHECK(clean.status == 0);
  CHECK_THAT(clean.err, !Contains(warning));
}

TEST_CASE("bad input: exit status 2, one line on stderr, no output left behind", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("p.txt", "0.5 0.5 0.5\n");
  w.write("p2.txt", "0.5 0.5\n");
  w.write("pnan.txt", "0.5 nan 0.5\n");
  w.write("empty.txt", "");
  w.write("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
  w.write("garbage.obj", std::string("\x7f"
                                     "ELF\x02\x01\x01\0\0\0\0\0",
                                     12));
  w.write("trunc.obj", "v 0 0 0\nv 1 0");
  w.write("seven.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\n");
  const std::size_t before = w.fileCount();
  struct Case {
    std::string args, mention;
  };
  const std::vector<Case> cases = {
      {"coords --cage missing.obj --points p.txt --method green --out o.csv", "missing.obj"},
      {"coords --cage open.obj --points p.txt --method green --out o.csv", "open"},
      {"coords --cage garbage.obj --points p.txt --method green --out o.csv", "garbage.obj"},
      {"coords --cage trunc.obj --points p.txt --method green --out o.csv", "trunc.obj:2"},
      {"coords --cage cube.obj --points p2.txt --method green --out o.csv", "p2.txt:1"},
      {"coords --cage cube.obj --points pnan.txt --method green --out o.csv", "pnan.txt:1"},
      {"coords --cage cube.obj --points empty.txt --method green --out o.csv", "empty.txt"},
      {"coords --cage cube.obj --points p.txt --method bogus --out o.csv", "bogus"},
      {"coords --cage cube.obj --points p.txt --method mvc --exit-faces 1 --out o.csv",
       "green only"},
      {"coords --cage cube.obj --points p.txt --method green --mesh-size 0.05 --out o.csv",
       "harmonic only"},
      {"coords --cage cube.obj --points p.txt --method green --exit-faces 1,x --out o.csv",
       "exit-faces"},
      {"coords --cage cube.obj --points p.txt --method green --exit-faces 12 --out o.csv",
       "exit face 12"},
      {"coords --cage cube.obj --points p.txt --method green --bogus --out o.csv", "bogus"},
      {"deform --cage cube.obj --deformed-cage seven.obj --points p.txt --method green --out o.txt",
       "seven.obj"},
      {"deform --cage cube.obj --deformed-cage cube.obj --points p.txt --method mvc --scale-blend "
       "0.5 "
       "--out o.txt",
       "green only"},
      {"deform --cage cube.obj --deformed-cage cube.obj --points p.txt --method green "
       "--scale-blend 1.5 "
       "--out o.txt",
       "scale-blend"},
      {"deform --cage cube.obj --deformed-cage cube.obj --method green --out o.txt", "--points"},
      {"deform --cage cube.obj --deformed-cage cube.obj --mesh p.txt --method green --out o.obj",
       "p.txt"},
      {"bench --cage cube.obj --runs 1", "--mesh"},
  };
  for (const auto& c : cases) {
    const Result r = w.run(c.args);
    INFO(c.args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(countLines(r.err) == 1);
    CHECK_THAT(r.err, Contains(c.mention));
    CHECK(w.fileCount() == before);
  }
}

TEST_CASE("a failed run leaves an existing output file untouched", "[cli]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("pnan.txt", "0.5 0.5 inf\n");
  w.write("o.csv", "precious\n");
  const Result r = w.run("coords --cage cube.obj --points pnan.txt --method green --out o.csv");
  CHECK(r.status == 2);
  CHECK(w.read("o.csv") == "precious\n");
}

TEST_CASE("example writes the twisted bar for both methods", "[cli]") {
  Workspace w;
  const Result r = w.run("example --out ex");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("bar_green.obj"));
  for (const std::string f : {"bar.obj", "cage.obj", "cage_twisted.obj", "bar_green.obj",
                              "bar_mvc.obj", "distortion_green.txt", "distortion_mvc.txt"})
    CHECK(w.exists("ex/" + f));
  // The picture is written whenever a headless GL context opens; otherwise the output says why.
  CHECK((w.exists("ex/bar_side_by_side.png") || r.out.find("no picture") != std::string::npos));
  // The twisted bar keeps its shape better under Green: lower median distortion than MVC.
  auto median = [&](const std::string& f) {
    auto rows = parseRows(w.read(f), ' ');
    std::vector<double> v;
    for (auto& row : rows) v.push_back(row.at(0));
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  CHECK(median("ex/distortion_green.txt") < median("ex/distortion_mvc.txt"));
}

TEST_CASE("render: a PNG for a built-in scene; bad scenes and sizes refused", "[cli][render]") {
  Workspace w;
  const Result ok =
      w.run("render demo:l-checkerboard --out l.png --size 160x120 --view side-by-side");
  if (ok.status == 3) {
    WARN("skipped: no GL context: " << ok.err);
    return;
  }
  REQUIRE(ok.status == 0);
  const std::string png = w.read("l.png");
  REQUIRE(png.size() > 8);
  CHECK(png.substr(1, 3) == "PNG");
  const std::size_t before = w.fileCount();
  for (const std::string args :
       {"render demo:nope --out x.png", "render demo:torus --out x.png --size 0x10",
        "render demo:torus --out x.png --size 100000x10", "render missing.json --out x.png",
        "render demo:torus --out x.png --view sideways",
        "render demo:torus --out x.png --deform-on tpu",
        "render demo:torus --out x.png --gl-backend vulkan"}) {
    const Result r = w.run(args);
    INFO(args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(countLines(r.err) == 1);
    CHECK_FALSE(w.exists("x.png"));
  }
  CHECK(w.fileCount() == before);
  // Without distortion nothing is printed on standard output.
  CHECK(ok.out.empty());
}

TEST_CASE("render: distortion figures per shown method (paper figure 13)", "[cli][render]") {
  Workspace w;
  const Result r = w.run("render demo:planes-circles-2 --view green,mvc --histogram --size 160x80 "
                         "--out p.png");
  if (r.status == 3) {
    WARN("skipped: no GL context: " << r.err);
    return;
  }
  REQUIRE(r.status == 0);
  INFO("stdout:\n" << r.out);
  // "distortion METHOD: max X, median Y (N points)", one line per shown method in the view's order.
  std::istringstream lines(r.out);
  std::vector<std::string> methods;
  std::vector<double> maxima, medians;
  std::string line;
  while (std::getline(lines, line)) {
    char method[32] = {};
    double mx = 0, median = 0;
    unsigned long points = 0;
    REQUIRE(std::sscanf(line.c_str(), "distortion %31[a-z]: max %lf, median %lf (%lu points)", method,
                        &mx, &median, &points) == 4);
    methods.push_back(method);
    maxima.push_back(mx);
    medians.push_back(median);
    CHECK(points == 13122);  // every model point
  }
  REQUIRE(methods == std::vector<std::string>{"green", "mvc"});
  CHECK(maxima[0] < 3.2);
  CHECK(maxima[1] > 100);
  CHECK(medians[0] >= 1.0);
  CHECK(medians[0] <= maxima[0]);
  // With the PNG on standard output the figures go to standard error.
  const Result piped =
      w.run("render demo:planes-circles-2 --view mvc --distortion --size 64x48 --out -");
  REQUIRE(piped.status == 0);
  CHECK(piped.out.substr(1, 3) == "PNG");
  CHECK_THAT(piped.err, Contains("distortion mvc: max "));
}

namespace {

/// Entries of the workspace that look like temporaries (.NAME.tmpPID-...).
std::vector<std::string> temporariesIn(const Workspace& w) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(w.dir))
    if (gc::temporaryOwner(e.path().filename().string()) != 0)
      found.push_back(e.path().filename().string());
  return found;
}

/// The cube scaled by 2 (same faces), the deformed cage of several tests.
std::string scaledCube() {
  return "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 2 2 0\nv 0 0 2\nv 2 0 2\nv 0 2 2\nv 2 2 2\n" +
         std::string(kCube).substr(std::string(kCube).find("f "));
}

/// `count` points inside the unit cube, one per line.
std::string cubePoints(int count) {
  std::string text;
  for (int i = 0; i < count; ++i)
    text += std::to_string(0.05 + 0.9 * std::fmod(0.618 * i, 1.0)) + " " +
            std::to_string(0.05 + 0.9 * std::fmod(0.414 * i, 1.0)) + " " +
            std::to_string(0.05 + 0.9 * std::fmod(0.732 * i, 1.0)) + "\n";
  return text;
}

/// Reads a FIFO to its end on a thread (the command's open() waits for this reader).
struct FifoReader {
  std::string data;
  std::thread thread;
  explicit FifoReader(const std::string& path) {
    thread = std::thread([this, path] {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd < 0) return;
      char buf[4096];
      for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) data.append(buf, std::size_t(n));
      ::close(fd);
    });
  }
  std::string finish() {
    thread.join();
    return data;
  }
};

/// A 64 KiB tmpfs mounted on a folder of the workspace while it lives.
struct TinyDisk {
  std::string path;
  bool mounted = false;
  explicit TinyDisk(const Workspace& w) : path(w.path("disk")) {
    fs::create_directories(path);
    mounted = ::mount("tmpfs", path.c_str(), "tmpfs", 0, "size=64k") == 0;
  }
  ~TinyDisk() {
    if (mounted) ::umount2(path.c_str(), MNT_DETACH);
  }
  std::size_t entries() const {
    return std::size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

bool isFifo(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

}  // namespace

TEST_CASE("render: a picture placed in its cage's units draws as the same picture in pixels",
          "[cli][render]") {
  Workspace w;
  // A 64 x 32 picture of colour ramps, a cage around most of it and a bent pose, in pixels; the
  // same scene with the cage in other units (world = s * pixel + o) and the picture placed there.
  gc::Image picture(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = picture.pixel(x, y);
      p[0] = std::uint8_t(4 * x);
      p[1] = std::uint8_t(8 * y);
      p[2] = std::uint8_t((x / 8 + y / 8) % 2 ? 230 : 40);
      p[3] = 255;
    }
  gc::writePngFile(w.path("ramp.png"), picture);
  const std::vector<std::pair<double, double>> rest = {{4, 4}, {60, 4}, {60, 28}, {4, 28}};
  const std::vector<std::pair<double, double>> bent = {{4, 4}, {60, 10}, {66, 34}, {4, 28}};
  const double s = 1.0 / 40.0, ox = -0.8, oy = -0.4;
  auto cageText = [](const std::vector<std::pair<double, double>>& v, double scale, double x0,
                     double y0) {
    std::string text;
    char line[80];
    for (const auto& [x, y] : v) {
      std::snprintf(line, sizeof line, "%.17g %.17g\n", scale * x + x0, scale * y + y0);
      text += line;
    }
    return text;
  };
  w.write("rest.cage2", cageText(rest, 1, 0, 0));
  w.write("bent.cage2", cageText(bent, 1, 0, 0));
  w.write("rest-units.cage2", cageText(rest, s, ox, oy));
  w.write("bent-units.cage2", cageText(bent, s, ox, oy));
  const std::string common = R"("version": 1, "dim": 2, "model": "ramp.png", "view": "green")";
  w.write("pixels.json",
          "{" + common + R"(, "cage": "rest.cage2", "deformed_cage": "bent.cage2"})");
  w.write("placed.json", "{" + common +
                             R"(, "cage": "rest-units.cage2", "deformed_cage": "bent-units.cage2",
          "picture_placement": {"scale": 0.025, "offset": [-0.8, -0.4]}})");
  w.write("unplaced.json",
          "{" + common + R"(, "cage": "rest-units.cage2", "deformed_cage": "bent-units.cage2"})");
  std::map<std::string, gc::Image> shots;
  for (const std::string name : {"pixels", "placed", "unplaced"}) {
    const Result r = w.run("render " + name + ".json --out " + name + ".png --size 200x150");
    if (r.status == 3) {
      WARN("skipped: no GL context: " << r.err);
      return;
    }
    INFO(name << ": " << r.err);
    REQUIRE(r.status == 0);
    shots[name] = gc::readImageFile(w.path(name + ".png"));
  }
  const gc::test::ImageDifference same =
      gc::test::compareImages(shots["pixels"], shots["placed"], gc::test::kGoldenTolerance);
  INFO(same.differing << " pixels differ, worst " << same.worst);
  CHECK(gc::test::sameByGoldenRule(same));
  // Without the placement the cage misses the picture: another picture altogether.
  CHECK(gc::test::compareImages(shots["pixels"], shots["unplaced"], gc::test::kGoldenTolerance)
            .differingFraction() > 0.05);
}

TEST_CASE("outputs: write errors on standard output are exit 2 with a message", "[cli][outputs]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(3000));  // more than one stream buffer of CSV
  const std::string exe = "'" + executable() + "'";
  for (const std::string args :
       {"coords --cage cube.obj --points p.txt --method green",
        "coords --cage cube.obj --points p.txt --method green --out -",
        "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method mvc --out -",
        "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
        "--distortion-out - --out o.txt"}) {
    const gc::test::CommandResult r =
        gc::test::runInFolder(w.dir, "(" + exe + " " + args + " > /dev/full)");
    INFO(args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("standard output: cannot write: No space left on device"));
    CHECK(countLines(r.err) == 1);
    CHECK_FALSE(w.exists("o.txt"));
  }
  // A short report on standard output (printf) is checked at exit too.
  const gc::test::CommandResult v =
      gc::test::runInFolder(w.dir, "(" + exe + " example --out ex > /dev/full)");
  CHECK(v.status == 2);
  CHECK_THAT(v.err, Contains("standard output: cannot write"));
  CHECK_FALSE(w.exists("ex"));
}

TEST_CASE("outputs: '-' writes text to standard output on coords and deform", "[cli][outputs]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(10));
  const std::string deform =
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt "
      "--method green ";
  REQUIRE(w.run(deform + "--distortion-out d.txt --out o.txt").status == 0);
  const Result points = w.run(deform + "--out -");
  CHECK(points.status == 0);
  CHECK(points.out == w.read("o.txt"));
  const Result distortion = w.run(deform + "--distortion-out - --out o2.txt");
  CHECK(distortion.status == 0);
  CHECK(distortion.out == w.read("d.txt"));
  CHECK(w.read("o2.txt") == w.read("o.txt"));
  const Result both = w.run(deform + "--distortion-out - --out -");
  CHECK(both.status == 2);
  CHECK_THAT(both.err, Contains("named as two outputs"));
  // A mesh to standard output keeps its input's format.
  w.write("tri.obj", "v 0.2 0.2 0.2\nv 0.8 0.2 0.2\nv 0.2 0.8 0.2\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  const std::string mesh =
      "deform --cage cube.obj --deformed-cage cube2.obj --mesh tri.obj --method green ";
  REQUIRE(w.run(mesh + "--out t2.obj").status == 0);
  const Result meshOut = w.run(mesh + "--out -");
  CHECK(meshOut.status == 0);
  CHECK(meshOut.out == w.read("t2.obj"));
  REQUIRE(w.run("coords --cage cube.obj --points p.txt --method mvc --out c.csv").status == 0);
  const Result coords = w.run("coords --cage cube.obj --points p.txt --method mvc --out -");
  CHECK(coords.status == 0);
  CHECK(coords.out == w.read("c.csv"));
}

TEST_CASE("outputs: FIFOs and devices are written in place, never replaced", "[cli][outputs]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(2000));
  REQUIRE(w.run("coords --cage cube.obj --points p.txt --method green --out c.csv").status == 0);
  // A FIFO: the reader gets the CSV, the FIFO stays.
  const std::string fifo = w.path("pipe");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  FifoReader reader(fifo);
  const Result r = w.run("coords --cage cube.obj --points p.txt --method green --out pipe");
  CHECK(r.status == 0);
  CHECK(reader.finish() == w.read("c.csv"));
  CHECK(isFifo(fifo));
  // A symbolic link to /dev/null: written through, the link stays.
  REQUIRE(::symlink("/dev/null", w.path("null").c_str()) == 0);
  CHECK(w.run("deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
              "--distortion-out null --out o.txt")
            .status == 0);
  CHECK(fs::is_symlink(w.path("null")));
  CHECK(fs::read_symlink(w.path("null")) == "/dev/null");
  CHECK(w.exists("o.txt"));
  // A link to /dev/full: the write error is reported, the link stays.
  REQUIRE(::symlink("/dev/full", w.path("full").c_str()) == 0);
  const Result full = w.run("coords --cage cube.obj --points p.txt --method green --out full");
  CHECK(full.status == 2);
  CHECK_THAT(full.err, Contains("full: cannot write: No space left on device"));
  CHECK(fs::is_symlink(w.path("full")));
  CHECK(temporariesIn(w).empty());
}

TEST_CASE("outputs: a failing output leaves none of the others behind", "[cli][outputs]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(100));
  w.write("o.txt", "precious\n");
  REQUIRE(::symlink("/dev/full", w.path("full").c_str()) == 0);
  const std::size_t before = w.fileCount();
  const std::string deform =
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt "
      "--method green ";
  for (const std::string args :
       {"--distortion-out d.txt --out full", "--distortion-out full --out o.txt",
        "--distortion-out d.txt --out missing/o.txt"}) {
    const Result r = w.run(deform + args);
    INFO(args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(countLines(r.err) == 1);
    CHECK_FALSE(w.exists("d.txt"));
    CHECK(w.read("o.txt") == "precious\n");
    CHECK(w.fileCount() == before);
  }
}

TEST_CASE("outputs: a full disk fails the job and leaves nothing on it", "[cli][outputs]") {
  Workspace w;
  TinyDisk disk(w);
  if (!disk.mounted) {
    WARN("cannot mount a tmpfs here (needs root): full-disk cases skipped");
    return;
  }
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(2000));  // ~100 KB of points out, ~40 KB of distortion
  const Result r = w.run(
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt "
      "--method green --distortion-out disk/d.txt --out disk/o.txt");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("No space left on device"));
  CHECK(disk.entries() == 0);
  const Result c = w.run("coords --cage cube.obj --points p.txt --method green --out disk/c.csv");
  CHECK(c.status == 2);
  CHECK(disk.entries() == 0);
  const Result e = w.run("example --out disk/ex/sub");
  CHECK(e.status == 2);
  CHECK_THAT(e.err, Contains("No space left on device"));
  CHECK(disk.entries() == 0);  // not even the folder it made
}

TEST_CASE("outputs: SIGTERM or SIGINT during a large write leaves no temporary", "[cli][outputs]") {
  Workspace w;
  // 100K points in a 256-face cage, about 19 blocks: the output grows for a few seconds.
  const gc::Cage3 cage = gc::makeUvSphereCage(8, 16, glm::dvec3(1.0));
  w.write("sphere.obj", gc::encodePlainObj(cage.vertices, cage.faces));
  std::ostringstream points;
  gc::writePoints(points, gc::samplePointsInEllipsoid(100000, glm::dvec3(0.8), 3), 3);
  w.write("p.txt", points.str());
  for (const int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    for (const std::string& name : temporariesIn(w)) fs::remove(w.dir / name);  // a failed try's
    const std::string exe = executable();
    // The child takes the default dispositions before the signal can reach it (this process's
    // handlers are the test framework's).
    sigset_t stop, previous;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &stop, &previous);
    const pid_t child = ::fork();
    if (child == 0) {
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      ::sigprocmask(SIG_SETMASK, &previous, nullptr);
      if (::chdir(w.dir.c_str()) != 0) ::_exit(127);
      const int null = ::open("/dev/null", O_RDWR);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(exe.c_str(), exe.c_str(), "deform", "--cage", "sphere.obj", "--deformed-cage",
              "sphere.obj", "--points", "p.txt", "--method", "green", "--distortion-out", "d.txt",
              "--out", "o.txt", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    bool writing = false;
    for (int i = 0; i < 4000 && !writing; ++i) {
      for (const std::string& name : temporariesIn(w)) {
        std::error_code ec;
        writing = writing || fs::file_size(w.dir / name, ec) > 0;
      }
      if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    CHECK(writing);
    ::kill(child, sig);
    int status = 0;
    bool ended = false;
    for (int i = 0; i < 3000 && !ended; ++i) {
      ended = ::waitpid(child, &status, WNOHANG) == child;
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!ended) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
    }
    CHECK(ended);
    CHECK(WIFSIGNALED(status));
    CHECK(temporariesIn(w).empty());
    CHECK_FALSE(w.exists("o.txt"));
    CHECK_FALSE(w.exists("d.txt"));
  }
}

TEST_CASE("outputs: a closed pipe on standard output leaves no temporary", "[cli][outputs]") {
  Workspace w;
  const gc::Cage3 cage = gc::makeUvSphereCage(4, 8, glm::dvec3(1.0));
  w.write("sphere.obj", gc::encodePlainObj(cage.vertices, cage.faces));
  std::ostringstream points;
  gc::writePoints(points, gc::samplePointsInEllipsoid(100000, glm::dvec3(0.8), 3), 3);
  w.write("p.txt", points.str());
  // head reads a little and exits: the next write gets SIGPIPE while d.txt is a temporary.
  const gc::test::CommandResult r = gc::test::runInFolder(
      w.dir, "('" + executable() +
                 "' deform --cage sphere.obj --deformed-cage sphere.obj --points p.txt --method "
                 "green --distortion-out d.txt --out - | head -c 100 > "
                 "/dev/null)");
  CHECK(r.status == 0);
  CHECK(temporariesIn(w).empty());
  CHECK_FALSE(w.exists("d.txt"));
}

TEST_CASE("outputs: the next run sweeps stale temporaries whose process is gone",
          "[cli][outputs]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("p.txt", cubePoints(5));
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stale = ".c.csv.tmp" + std::to_string(dead) + "-0-5";
  const std::string autosave = ".scene.json.tmp" + std::to_string(dead) + "-3-9";
  const std::string live = ".c.csv.tmp" + std::to_string(::getpid()) + "-0-5";
  w.write(stale, std::string(50000, 'x'));
  w.write(autosave, "{");
  w.write(live, "a running process is writing this");
  const Result r = w.run("coords --cage cube.obj --points p.txt --method mvc --out c.csv");
  CHECK(r.status == 0);
  CHECK_FALSE(w.exists(stale));
  CHECK_FALSE(w.exists(autosave));
  CHECK(w.exists(live));
}

TEST_CASE("memory: a job over --max-memory is refused before it starts", "[cli][memory]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(1000));
  const std::size_t before = w.fileCount();
  const Result c =
      w.run("coords --cage cube.obj --points p.txt --method green --max-memory 64K --out c.csv");
  CHECK(c.status == 2);
  CHECK(countLines(c.err) == 1);
  CHECK_THAT(c.err, Contains("coords needs about") &&
                        Contains("coordinates (1024 points x 20 coefficients") &&
                        Contains("--max-memory allows 64 KiB"));
  const Result d = w.run(
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
      "--distortion-out d.txt --max-memory 100K --out o.txt");
  CHECK(d.status == 2);
  CHECK_THAT(d.err, Contains("deform needs about") && Contains("coordinates and gradients") &&
                        Contains("--max-memory allows 100 KiB"));
  // bench and render check what they will bind too (render before it opens a GL context).
  const Result b = w.run("bench --cage cube.obj --mesh p.txt --runs 1 --max-memory 16K");
  CHECK(b.status == 2);
  CHECK_THAT(b.err,
             Contains("bench case needs about") && Contains("1000 points x 20 coefficients"));
  const Result r = w.run("render demo:l-checkerboard --size 64x64 --max-memory 16K --out x.png");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("render needs about") && Contains("--max-memory allows 16 KiB"));
  const Result bad =
      w.run("coords --cage cube.obj --points p.txt --method green --max-memory lots");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Contains("--max-memory: 'lots'"));
  CHECK(w.fileCount() == before);
  // Enough memory: the same jobs run.
  CHECK(w.run("coords --cage cube.obj --points p.txt --method green --max-memory 8M --out c.csv")
            .status == 0);
  CHECK(w.run("deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
              "--distortion-out d.txt --max-memory 8M --out o.txt")
            .status == 0);
}

TEST_CASE("blocks: results in blocks are byte-identical to one block", "[cli][memory]") {
  Workspace w;
  w.write("cube.obj", kCube);
  w.write("cube2.obj", scaledCube());
  w.write("p.txt", cubePoints(1000) + "0.5 0.5 0\n1.5 0.5 0.5\n");  // on the cage, outside
  w.write("l.cage2", "0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n");
  w.write("l2.cage2", "0 0\n2.2 0.1\n2 1.2\n1 1\n1.1 2\n-0.1 2\n");
  std::string planar;
  for (int i = 0; i < 900; ++i)
    planar += std::to_string(0.05 + 0.9 * std::fmod(0.618 * i, 1.0)) + " " +
              std::to_string(0.05 + 1.9 * std::fmod(0.414 * i, 1.0)) + "\n";
  w.write("q.txt", planar);
  const std::vector<std::string> jobs = {
      "coords --cage cube.obj --points p.txt --method green --out OUT.csv",
      "coords --cage l.cage2 --points q.txt --method mvc --out OUT.csv",
      "deform --cage cube.obj --deformed-cage cube2.obj --points p.txt --method green "
      "--distortion-out OUT.d --out OUT.txt",
      "deform --cage l.cage2 --deformed-cage l2.cage2 --points q.txt --method green "
      "--distortion-out OUT.d --out OUT.txt",
      "deform --cage l.cage2 --deformed-cage l2.cage2 --points q.txt --method mvc --out OUT.txt"};
  auto named = [](std::string job, const std::string& name) {
    for (std::size_t at; (at = job.find("OUT")) != std::string::npos;) job.replace(at, 3, name);
    return job;
  };
  for (const std::string& job : jobs) {
    INFO(job);
    const Result whole = w.run(named(job, "whole"));
    const Result blocks = w.run(named(job, "blocks") + " --block-points 256");
    REQUIRE(whole.status == 0);
    REQUIRE(blocks.status == 0);
    CHECK(blocks.err == whole.err);  // the same warnings, counted over every block
    for (const std::string ext : {".csv", ".txt", ".d"}) {
      CHECK(w.exists("whole" + ext) == w.exists("blocks" + ext));
      CHECK(w.read("blocks" + ext) == w.read("whole" + ext));
      fs::remove(w.path("whole" + ext));
      fs::remove(w.path("blocks" + ext));
    }
  }
}

TEST_CASE("cage --picture: a .cage2 round the shape, its figures, bad input refused",
          "[cli][cage]") {
  Workspace w;
  // A disc of radius 14 and a 2-pixel speck on a transparent 64 x 40 picture.
  gc::Image picture(64, 40);
  int pixels = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = x + 0.5 - 20, dy = y + 0.5 - 20;
      const bool in = dx * dx + dy * dy <= 14.0 * 14.0 || (y == 30 && (x == 55 || x == 56));
      std::uint8_t* p = picture.pixel(x, y);
      p[0] = 200;
      p[1] = 80;
      p[2] = 20;
      p[3] = in ? 255 : 0;
      pixels += in ? 1 : 0;
    }
  gc::writePngFile(w.path("shape.png"), picture);

  const Result r = w.run("cage --picture shape.png --out c.cage2 --vertices 16 --offset 3");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("shape: " + std::to_string(pixels) +
                             " pixels (from alpha), 2 components, 0 holes"));
  CHECK_THAT(r.err, Contains("2 outer loops, 0 hole loops"));
  CHECK_THAT(r.err, Contains("distance from the cage to the shape: min"));
  CHECK_THAT(r.err, Contains("time:"));
  const gc::CageFile cage = gc::readCageFile(w.path("c.cage2"));
  CHECK(cage.dim == 2);
  REQUIRE(cage.loops.size() == 2);
  CHECK(cage.vertices.size() <= 16);
  // The disc's loop lies round (20, 40 - 20) in world units (y up), within the offset and a pixel.
  double minX = 1e9, maxX = -1e9;
  for (int v : cage.loops[0]) {
    minX = std::min(minX, cage.vertices[std::size_t(v)].x);
    maxX = std::max(maxX, cage.vertices[std::size_t(v)].x);
  }
  CHECK(minX >= 6 - 3 - 1);
  CHECK(minX <= 6 - 2);
  CHECK(maxX >= 34 + 2);
  CHECK(maxX <= 34 + 3 + 1);

  // OBJ polylines, and .cage2 text on standard output.
  REQUIRE(w.run("cage --picture shape.png --out c.obj").status == 0);
  CHECK(gc::readCageFile(w.path("c.obj")).loops.size() == 2);
  const Result out = w.run("cage --picture shape.png --out - --vertices 10");
  REQUIRE(out.status == 0);
  CHECK(gc::parseCage2(out.out, "stdout").loops.size() == 2);

  // Too few vertices for two loops: still a cage, with a warning.
  const Result few = w.run("cage --picture shape.png --out few.cage2 --vertices 4");
  CHECK(few.status == 0);
  CHECK_THAT(few.err, Contains("warning: the shape needs more than 4 vertices"));

  gc::Image empty(20, 10);
  gc::writePngFile(w.path("empty.png"), empty);
  w.write("notes.txt", "not a picture\n");
  const std::size_t before = w.fileCount();
  struct Case {
    std::string args, mention;
  };
  const std::vector<Case> cases = {
      {"cage --picture empty.png --out o.cage2",
       "empty.png: picture cage: the picture has no shape"},
      {"cage --picture missing.png --out o.cage2", "missing.png"},
      {"cage --picture notes.txt --out o.cage2", "notes.txt"},
      {"cage --picture shape.png --out o.txt", "o.txt: a 2D cage is written as .cage2 or .obj"},
      {"cage --picture shape.png --out o.cage2 --vertices 2", "the vertex count must be 3..100000"},
      {"cage --picture shape.png --out o.cage2 --offset 0", "the margin must be 1..1000 pixels"},
      {"cage --picture shape.png --out o.cage2 --alpha-threshold 300", "alpha threshold"},
      {"cage --picture shape.png --out o.cage2 --shape-from paint", "--shape-from"},
      {"cage --picture shape.png", "--out"},
      {"cage --out o.cage2", "--picture"},
  };
  for (const auto& c : cases) {
    const Result bad = w.run(c.args);
    INFO(c.args << "\nstderr: " << bad.err);
    CHECK(bad.status == 2);
    CHECK(countLines(bad.err) == 1);
    CHECK_THAT(bad.err, Contains(c.mention));
    CHECK(w.fileCount() == before);
  }
}

TEST_CASE("cage --mesh: a closed cage around a torus, with its report", "[cli][cagegen]") {
  Workspace w;
  const gc::BenchmarkModel torus = gc::makeTorus(1.0, 0.3, 48, 16);
  std::ostringstream obj;
  for (const auto& p : torus.points) obj << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : torus.triangles) obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  w.write("torus.obj", obj.str());
  const Result r = w.run("cage --mesh torus.obj --out cage.obj --vertices 80");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("genus 1"));
  CHECK_THAT(r.err, Contains("encloses the model: min winding 1.000, 0 vertices outside, 0 edge crossings"));
  CHECK_THAT(r.err, Contains("0 self-intersections"));
  const gc::CageFile file = gc::readCageFile(w.path("cage.obj"));
  REQUIRE(file.dim == 3);
  CHECK(file.vertices.size() <= 100);
  CHECK(file.vertices.size() >= 60);
  gc::Cage3 cage;
  cage.vertices = file.vertices;
  cage.faces = file.triangles;
  for (const auto& p : torus.points) CHECK(gc::windingNumber(cage, p) == Approx(1.0).margin(1e-9));
  CHECK(gc::windingNumber(cage, glm::dvec3(0.0)) == Approx(0.0).margin(1e-9));  // the hole is kept

  SECTION("a given offset") {
    const Result o = w.run("cage --mesh torus.obj --out wide.obj --offset 0.15");
    INFO(o.err);
    REQUIRE(o.status == 0);
    CHECK_THAT(o.err, Contains("offset 0.15 "));
  }
  SECTION("--method box: a subdivided box, also enclosing") {
    const Result b = w.run("cage --mesh torus.obj --out box.obj --method box --vertices 100");
    INFO(b.err);
    REQUIRE(b.status == 0);
    CHECK_THAT(b.err, Contains("genus 0"));
    CHECK_THAT(b.err, Contains("encloses the model"));
    const gc::CageFile boxFile = gc::readCageFile(w.path("box.obj"));
    CHECK(boxFile.vertices.size() >= 80);
    CHECK(boxFile.vertices.size() <= 120);
    const Result bad = w.run("cage --mesh torus.obj --out b2.obj --method blob");
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Contains("wrap (following the shape) or box"));
  }
  SECTION("bad input: exit 2, one message, no file") {
    const Result a = w.run("cage --mesh torus.obj --out cage.cage2");
    CHECK(a.status == 2);
    CHECK_THAT(a.err, Contains("a 3D cage is written as .obj"));
    CHECK_FALSE(w.exists("cage.cage2"));
    w.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    const Result b = w.run("cage --mesh points.obj --out b.obj");
    CHECK(b.status == 2);
    CHECK_THAT(b.err, Contains("points.obj: the model has no triangles"));
    CHECK_FALSE(w.exists("b.obj"));
    const Result c = w.run("cage --mesh torus.obj --picture x.png --out c.obj");
    CHECK(c.status == 2);
    CHECK_THAT(c.err, Contains("cage takes one model"));
    const Result d = w.run("cage --mesh torus.obj --out d.obj --vertices 2");
    CHECK(d.status == 2);
    CHECK_THAT(d.err, Contains("between 8 and 5000"));
    const Result e = w.run("cage --mesh missing.obj --out e.obj");
    CHECK(e.status == 2);
    CHECK_FALSE(w.exists("e.obj"));
  }
}
