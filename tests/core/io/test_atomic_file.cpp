// Tests of atomic file writing (nothing partial or temporary left behind) and whole-file reading.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::TempFolder;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("atomic write creates and replaces a file, leaving no temporary", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("out.txt");
  writeFileAtomically(p, std::string_view("first\n"));
  CHECK(slurp(p) == "first\n");
  writeFileAtomically(p, [](std::ostream& out) {
    for (int i = 0; i < 100000; ++i) out << i << '\n';  // more than the stream buffer
  });
  const std::string text = slurp(p);
  CHECK(text.substr(0, 4) == "0\n1\n");
  CHECK(text.size() > 500000);
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("atomic write: a throwing writer leaves no file and no temporary", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("new.txt");
  CHECK_THROWS_AS(writeFileAtomically(p,
                                      [](std::ostream& out) {
                                        out << "partial output";
                                        throw InvalidInput("bad.obj:3: broken");
                                      }),
                  InvalidInput);
  CHECK(dir.entries().empty());
}

TEST_CASE("atomic write: a failure keeps the old file intact", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("keep.txt");
  writeFileAtomically(p, std::string_view("precious"));
  CHECK_THROWS_AS(writeFileAtomically(p,
                                      [](std::ostream& out) {
                                        out << std::string(200000, 'x');
                                        throw std::runtime_error("boom");
                                      }),
                  std::runtime_error);
  CHECK(slurp(p) == "precious");
  CHECK(dir.entries() == std::vector<std::string>{"keep.txt"});
}

TEST_CASE("atomic write into a missing folder is an IoError and creates nothing", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("no/such/folder/out.txt");
  CHECK_THROWS_AS(writeFileAtomically(p, std::string_view("x")), IoError);
  CHECK_THROWS_WITH(writeFileAtomically(p, std::string_view("x")), Catch::Contains(p));
  CHECK(dir.entries().empty());
}

TEST_CASE("atomic write over a folder fails and removes its temporary", "[atomic_file]") {
  TempFolder dir("atomic");
  fs::create_directories(dir.path / "sub");
  fs::create_directories(dir.path / "sub" / "inner");  // a non-empty folder cannot be replaced
  CHECK_THROWS_AS(writeFileAtomically(dir.file("sub"), std::string_view("x")), IoError);
  CHECK(dir.entries() == std::vector<std::string>{"sub"});
  CHECK(fs::is_directory(dir.path / "sub" / "inner"));
}

TEST_CASE("atomic write keeps the permission bits of the file it replaces", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("mode.txt");
  writeFileAtomically(p, std::string_view("a"));
  REQUIRE(::chmod(p.c_str(), 0640) == 0);
  writeFileAtomically(p, std::string_view("b"));
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0640);
  CHECK(slurp(p) == "b");
}

TEST_CASE("atomic write of a bare file name uses the current folder", "[atomic_file]") {
  TempFolder dir("atomic");
  const fs::path old = fs::current_path();
  fs::current_path(dir.path);
  writeFileAtomically("bare.txt", std::string_view("here"));
  fs::current_path(old);
  CHECK(slurp(dir.file("bare.txt")) == "here");
  CHECK(dir.entries() == std::vector<std::string>{"bare.txt"});
}

TEST_CASE("readFileBytes reads binary content and reports missing files and folders", "[atomic_file]") {
  TempFolder dir("atomic");
  const std::string p = dir.file("bin.dat");
  std::string bytes;
  for (int i = 0; i < 70000; ++i) bytes += static_cast<char>(i * 7);
  writeFileAtomically(p, bytes);
  CHECK(readFileBytes(p) == bytes);
  writeFileAtomically(dir.file("empty"), std::string_view());
  CHECK(readFileBytes(dir.file("empty")).empty());
  CHECK_THROWS_AS(readFileBytes(dir.file("missing.obj")), IoError);
  CHECK_THROWS_WITH(readFileBytes(dir.file("missing.obj")),
                    Catch::StartsWith(dir.file("missing.obj") + ": cannot open"));
  CHECK_THROWS_AS(readFileBytes(dir.path.string()), IoError);
}
