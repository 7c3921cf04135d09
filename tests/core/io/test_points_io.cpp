// Tests of points files, table output and the shared %.17g / number parsing helpers.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/points_io.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

std::string printfG17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

TEST_CASE("points: whitespace, commas, comments, blank lines, CRLF", "[points_io]") {
  TempFolder dir("points");
  const std::string p = dir.write("pts.txt",
                                  "# header comment\n"
                                  "1 2 3\n"
                                  "\n"
                                  "  4.5,\t-6e-1 , 7  # trailing comment\n"
                                  "+8,9,10\r\n"
                                  "   \t\n"
                                  "1e300 -0 .5");
  const auto pts = readPointsFile(p, 3);
  REQUIRE(pts.size() == 4);
  CHECK(pts[0] == glm::dvec3(1, 2, 3));
  CHECK(pts[1] == glm::dvec3(4.5, -0.6, 7));
  CHECK(pts[2] == glm::dvec3(8, 9, 10));
  CHECK(pts[3] == glm::dvec3(1e300, 0, 0.5));
}

TEST_CASE("points: dimension 2 gives z = 0", "[points_io]") {
  const auto pts = parsePoints("0.25 0.75\n1,2\n", "p2.txt", 2);
  REQUIRE(pts.size() == 2);
  CHECK(pts[0] == glm::dvec3(0.25, 0.75, 0));
  CHECK(pts[1] == glm::dvec3(1, 2, 0));
}

TEST_CASE("points: bad input names file and line", "[points_io]") {
  const std::string n = "pts.txt";
  auto msg = [&](const std::string& text, int dim = 3) {
    return invalidInputMessage([&] { parsePoints(text, n, dim); });
  };
  CHECK(msg("1 2 3\n1 2\n") == "pts.txt:2: expected 3 numbers, found 2");
  CHECK(msg("1 2 3 4\n") == "pts.txt:1: expected 3 numbers, found 4");
  CHECK(msg("1 2 3\n", 2) == "pts.txt:1: expected 2 numbers, found 3");
  CHECK(msg("# c\n1 x 3\n") == "pts.txt:2: bad number 'x'");
  CHECK(msg("1 2 3abc\n") == "pts.txt:1: bad number '3abc'");
  CHECK(msg("1 2 3 garbage\n") == "pts.txt:1: bad number 'garbage'");
  CHECK(msg("nan 2 3\n") == "pts.txt:1: not a finite number 'nan'");
  CHECK(msg("1 inf 3\n") == "pts.txt:1: not a finite number 'inf'");
  CHECK(msg("1 2 1e999\n") == "pts.txt:1: not a finite number '1e999'");
  CHECK(msg("1,2,3,\n") == "pts.txt:1: trailing comma");
  CHECK(msg("1,,2,3\n") == "pts.txt:1: expected a number, found ','");
  CHECK(msg("") == "pts.txt: no points");
  CHECK(msg("# only a comment\n\n") == "pts.txt: no points");
  CHECK(msg(std::string("1 2 3\n\x01\x02\x00\x7f", 10)) == "pts.txt:2: binary data, not a text file");
  CHECK(msg("1 2 3\n4 5") == "pts.txt:2: expected 3 numbers, found 2");  // truncated last line
}

TEST_CASE("points: a missing file is an IoError", "[points_io]") {
  CHECK_THROWS_AS(readPointsFile("/nonexistent/greencage/points.txt", 3), IoError);
}

TEST_CASE("formatDouble prints exactly %.17g", "[points_io]") {
  std::mt19937_64 rng(42);
  std::vector<double> values = {0.0, -0.0, 1.0, -1.5, 0.1, 1e-310, 5e-324, 1e300, -2.5e-8,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), 123456789012345678.0};
  std::uniform_real_distribution<double> u(-1000, 1000);
  for (int i = 0; i < 200; ++i) values.push_back(u(rng));
  for (int i = 0; i < 200; ++i) {
    std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, 8);
    if (std::isfinite(d)) values.push_back(d);
  }
  for (const double v : values) {
    INFO(v);
    CHECK(formatDouble(v) == printfG17(v));
    if (std::isfinite(v)) {
      const std::string s = formatDouble(v);
      double back = 0;
      REQUIRE(parseDouble(s.data(), s.data() + s.size(), back) == s.data() + s.size());
      CHECK(back == v);
    }
  }
  CHECK(formatDouble(std::nan("")).find("nan") != std::string::npos);
}

TEST_CASE("parseDouble handles signs, underflow and rejects non-numbers", "[points_io]") {
  auto parse = [](const std::string& s, double& v) {
    const char* e = parseDouble(s.data(), s.data() + s.size(), v);
    return e ? static_cast<long>(e - s.data()) : -1L;
  };
  double v = 0;
  CHECK(parse("+2.5", v) == 4);
  CHECK(v == 2.5);
  CHECK(parse("-.5e1x", v) == 5);
  CHECK(v == -5);
  CHECK(parse("1e-400", v) == 6);
  CHECK(v == 0);
  CHECK(parse("1e400", v) == 5);
  CHECK(std::isinf(v));
  CHECK(parse("+-1", v) == -1);
  CHECK(parse("abc", v) == -1);
  CHECK(parse("", v) == -1);
}

TEST_CASE("points and CSV writers: %.17g, separators, no header, round trip", "[points_io]") {
  const std::vector<glm::dvec3> pts = {{0.1, -2, 1e-20}, {1.0 / 3.0, 4, 5}};
  std::ostringstream o3, o2, csv;
  writePoints(o3, pts, 3);
  CHECK(o3.str() == "0.10000000000000001 -2 9.9999999999999995e-21\n0.33333333333333331 4 5\n");
  writePoints(o2, pts, 2);
  CHECK(o2.str() == "0.10000000000000001 -2\n0.33333333333333331 4\n");
  const double table[6] = {1, 0.5, -0.25, 2, 3, 1e100};
  writeCsv(csv, table, 2, 3);
  CHECK(csv.str() == "1,0.5,-0.25\n2,3,1e+100\n");

  TempFolder dir("points");
  const std::string p = (dir.path / "out.txt").string();
  writePointsFile(p, pts, 3);
  const auto back = readPointsFile(p, 3);
  REQUIRE(back.size() == 2);
  CHECK(back[0] == pts[0]);
  CHECK(back[1] == pts[1]);
  const std::string c = (dir.path / "coords.csv").string();
  writeCsvFile(c, table, 2, 3);
  CHECK(readFileBytes(c) == csv.str());
  std::string row;
  appendRow(row, table, 3, ' ');
  CHECK(row == "1 0.5 -0.25\n");
}

TEST_CASE("a large points output is written completely", "[points_io]") {
  std::vector<glm::dvec3> pts(50000);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = glm::dvec3(i, 0.5 * i, -1.0 * i);
  std::ostringstream out;
  writePoints(out, pts, 3);
  const auto back = parsePoints(out.str(), "big", 3);
  REQUIRE(back.size() == pts.size());
  CHECK(back.back() == pts.back());
}

TEST_CASE("a large table formats the same on one thread and on several", "[points_io]") {
  const std::size_t rows = 700, cols = 300;  // above the threshold for parallel formatting
  std::vector<double> table(rows * cols);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (double& v : table) v = u(rng);
  std::ostringstream one, three;
  writeCsv(one, table.data(), rows, cols, 1);
  writeCsv(three, table.data(), rows, cols, 3);
  CHECK(one.str() == three.str());
  std::string expected;
  appendRow(expected, table.data() + (rows - 1) * cols, cols, ',');
  CHECK(one.str().size() > expected.size());
  CHECK(one.str().substr(one.str().size() - expected.size()) == expected);
}
