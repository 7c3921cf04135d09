// Tests of the bounded readers: binary data refused from the first block, special files in chunks.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/io/cage_io.h"
#include "core/util/errors.h"
#include "core/io/gltf_io.h"
#include "core/io/image.h"
#include "core/io/obj_io.h"
#include "core/io/points_io.h"
#include "core/scene/scene_file.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

TEST_CASE("Every reader refuses /dev/zero after its first block", "[bounded_read]") {
  TempFolder dir("bounded_read");
  auto zero = [&](const std::string& name) {
    const std::string p = dir.file(name);
    fs::create_symlink("/dev/zero", p);
    return p;
  };
  const std::string points = zero("zero.txt"), obj = zero("zero.obj"), cage2 = zero("zero.cage2"),
                    json = zero("zero.json"), gltf = zero("zero.gltf"), glb = zero("zero.glb"),
                    png = zero("zero.png");
  const auto start = Clock::now();
  CHECK(invalidInputMessage([&] { readPointsFile(points, 3); }) ==
        points + ":1: binary data, not a text file");
  CHECK(invalidInputMessage([&] { readPointsFile("/dev/zero", 2); }) ==
        "/dev/zero:1: binary data, not a text file");
  CHECK(invalidInputMessage([&] { readObjFile(obj); }) == obj + ":1: binary data, not a text file");
  CHECK(invalidInputMessage([&] { readCageFile(cage2); }) ==
        cage2 + ":1: binary data, not a text file");
  CHECK(invalidInputMessage([&] { readCageFile(obj); }) ==
        obj + ":1: binary data, not a text file");
  CHECK(invalidInputMessage([&] {
          loadScene(json);
        }).find(json + ":1: binary data, not a text file") != std::string::npos);
  CHECK(invalidInputMessage([&] { readGltfFile(gltf); }) ==
        gltf + ": not a glTF asset (neither JSON nor GLB)");
  CHECK(invalidInputMessage([&] { readGltfFile(glb); }) ==
        glb + ": not a glTF asset (neither JSON nor GLB)");
  CHECK(invalidInputMessage([&] { readImageFile(png); }) == png + ": not a PNG or JPEG image");
  CHECK(secondsSince(start) < 5.0);
}

TEST_CASE("A FIFO of binary data is refused after its first block, not read to its end",
          "[bounded_read]") {
  TempFolder dir("bounded_read");
  const std::string fifo = dir.file("points.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // O_RDWR does not wait for a reader; the 64 KiB written fit in the pipe. The writer stays open
  // (a reader reading to the end would wait) until the reader is done or 20 s have passed.
  const int fd = ::open(fifo.c_str(), O_RDWR | O_CLOEXEC);
  REQUIRE(fd >= 0);
  const std::string zeros(kFirstBlockBytes, '\0');
  REQUIRE(::write(fd, zeros.data(), zeros.size()) == static_cast<ssize_t>(zeros.size()));
  std::atomic<bool> done{false};
  std::thread closer([&] {
    for (int i = 0; i < 2000 && !done; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ::close(fd);
  });
  const auto start = Clock::now();
  const std::string message = invalidInputMessage([&] { readPointsFile(fifo, 3); });
  const double seconds = secondsSince(start);
  done = true;
  closer.join();
  CHECK(message == fifo + ":1: binary data, not a text file");
  CHECK(seconds < 5.0);
}

TEST_CASE("A large sparse file of zeros is refused from its first block", "[bounded_read]") {
  TempFolder dir("bounded_read");
  const std::string p = dir.write("big.txt", "1 2 3\n4 5 6\n");
  fs::resize_file(p, std::uintmax_t{4} << 30);  // 4 GiB, sparse: no disk or memory used
  const auto start = Clock::now();
  CHECK(invalidInputMessage([&] { readPointsFile(p, 3); }) ==
        p + ":3: binary data, not a text file");
  CHECK(invalidInputMessage([&] { readObjFile(p); }) == p + ":3: binary data, not a text file");
  CHECK(secondsSince(start) < 2.0);
}

TEST_CASE("Text is read whole across chunks; a NUL byte far in gives its line", "[bounded_read]") {
  TempFolder dir("bounded_read");
  std::string text;
  int lines = 0;
  while (text.size() < (std::size_t{17} << 20) + 12345) {
    text += "0.125 -2.5 " + std::to_string(lines) + "\n";
    ++lines;
  }
  const std::string p = dir.write("long.txt", text);
  CHECK(readTextFile(p) == text);
  CHECK(readFileBytes(p) == text);
  CHECK(readPointsFile(p, 3).size() == static_cast<std::size_t>(lines));
  std::string withNul = text;
  withNul += std::string("7 8 9\n\0", 7);
  const std::string q = dir.write("nul.txt", withNul);
  CHECK(invalidInputMessage([&] { readTextFile(q); }) ==
        q + ":" + std::to_string(lines + 2) + ": binary data, not a text file");
  // The line is that of the first byte the parser refuses, before the NUL byte too.
  const std::string bytes("1 2 3\n\x01\n4 5 6\n\0", 15);
  const std::string r = dir.write("ctl.txt", bytes);
  CHECK(invalidInputMessage([&] { readTextFile(r); }) == r + ":2: binary data, not a text file");
  CHECK(invalidInputMessage([&] { parsePoints(bytes, r, 3); }) ==
        r + ":2: binary data, not a text file");
  // Binary reading is unchanged: the NUL byte is kept.
  CHECK(readFileBytes(q) == withNul);
}

TEST_CASE("readCheckedFile: the first block decides, and bounds what is read", "[bounded_read]") {
  TempFolder dir("bounded_read");
  const std::string p = dir.write("data.bin", std::string(100000, 'x'));
  std::size_t seen = 0;
  ReadChecks checks;
  checks.first = [&](std::string_view first) {
    seen = first.size();
    FileNeeds needs;
    needs.maxBytes = 70000;
    return needs;
  };
  CHECK(readCheckedFile(p, checks) == std::string(70000, 'x'));
  CHECK(seen == kFirstBlockBytes);
  // /dev/zero bounded by what its first block declares: returns at once.
  checks.first = [](std::string_view) {
    FileNeeds needs;
    needs.maxBytes = 1000;
    return needs;
  };
  CHECK(readCheckedFile("/dev/zero", checks) == std::string(1000, '\0'));
  checks.first = [](std::string_view) -> FileNeeds { throw InvalidInput("refused"); };
  CHECK(invalidInputMessage([&] { readCheckedFile("/dev/zero", checks); }) == "refused");
  // Short and empty files; missing files and folders stay IoErrors.
  CHECK(readTextFile(dir.write("short.txt", "1 2 3\n")) == "1 2 3\n");
  CHECK(readTextFile(dir.write("empty.txt", "")).empty());
  CHECK_THROWS_AS(readTextFile(dir.file("missing.txt")), IoError);
  CHECK_THROWS_AS(readTextFile(dir.path.string()), IoError);
  CHECK(maxFileBytes() > (std::size_t{64} << 20));
}
