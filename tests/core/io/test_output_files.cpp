// Tests of output transactions: all or nothing, special targets written in place, temporaries
// removed on SIGINT/SIGTERM and swept when their process is gone.
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/output_files.h"
#include "core/io/temporary_files.h"
#include "support/temp_folder.h"

namespace fs = std::filesystem;
using namespace gc;
using gc::test::TempFolder;

namespace {

/// The entries of `dir` that look like temporaries.
std::vector<std::string> temporariesIn(const TempFolder& dir) {
  std::vector<std::string> found;
  for (const std::string& name : dir.entries())
    if (temporaryOwner(name) != 0) found.push_back(name);
  return found;
}

/// The id of a process that has exited (and been reaped): nothing runs under it now.
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

/// Reads a FIFO to its end on a thread (the writer's open() waits for this reader).
struct FifoReader {
  std::string data;
  std::thread thread;
  explicit FifoReader(const std::string& path) {
    thread = std::thread([this, path] {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd < 0) return;
      char buf[4096];
      for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
        data.append(buf, static_cast<std::size_t>(n));
      ::close(fd);
    });
  }
  std::string finish() {
    thread.join();
    return data;
  }
};

/// A 64 KiB tmpfs mounted on a folder while it lives (mounted() false where mounting is refused).
struct TinyDisk {
  TempFolder dir{"tinydisk"};
  bool mounted = false;
  TinyDisk() { mounted = ::mount("tmpfs", dir.path.c_str(), "tmpfs", 0, "size=64k") == 0; }
  ~TinyDisk() {
    if (mounted) ::umount2(dir.path.c_str(), MNT_DETACH);
  }
};

}  // namespace

TEST_CASE("output transaction: every output appears only at commit", "[output_files]") {
  TempFolder dir("outputs");
  OutputFiles outputs;
  outputs.open(dir.file("a.txt")) << "first\n";
  outputs.open(dir.file("b.txt")) << std::string(300000, 'b');  // more than the stream buffer
  CHECK_FALSE(dir.exists("a.txt"));
  CHECK_FALSE(dir.exists("b.txt"));
  CHECK(temporariesIn(dir).size() == 2);
  outputs.commit();
  CHECK(dir.read("a.txt") == "first\n");
  CHECK(dir.read("b.txt").size() == 300000);
  CHECK(dir.entries() == std::vector<std::string>{"a.txt", "b.txt"});
  CHECK(liveTemporaryCount() == 0);
}

TEST_CASE("output transaction: one failing output leaves no new file and old ones intact",
          "[output_files]") {
  TempFolder dir("outputs");
  const std::string kept = dir.write("kept.txt", "precious");
  REQUIRE(::symlink("/dev/full", dir.file("full").c_str()) == 0);
  {
    OutputFiles outputs;
    outputs.open(dir.file("new.txt")) << "new";
    outputs.open(kept) << "replaced";
    outputs.open(dir.file("full")) << "cannot go anywhere";
    CHECK_THROWS_WITH(outputs.commit(), Catch::Contains("full: cannot write: No space left"));
  }
  CHECK(dir.entries() == std::vector<std::string>{"full", "kept.txt"});
  CHECK(dir.read("kept.txt") == "precious");
  CHECK(fs::is_symlink(dir.file("full")));
  CHECK(liveTemporaryCount() == 0);
}

TEST_CASE("output transaction: destroyed before commit, it removes its temporaries",
          "[output_files]") {
  TempFolder dir("outputs");
  try {
    OutputFiles outputs;
    outputs.open(dir.file("a.txt")) << "a";
    throw InvalidInput("bad input after the first output");
  } catch (const InvalidInput&) {
  }
  CHECK(dir.entries().empty());
  CHECK(liveTemporaryCount() == 0);
}

TEST_CASE("output transaction: the same target twice, or an empty path, is refused",
          "[output_files]") {
  TempFolder dir("outputs");
  OutputFiles outputs;
  outputs.open(dir.file("a.txt"));
  CHECK_THROWS_AS(outputs.open(dir.file("a.txt")), InvalidInput);
  CHECK_THROWS_AS(outputs.open(""), InvalidInput);
  CHECK_THROWS_AS(outputs.open(dir.path.string()), IoError);  // a folder
}

TEST_CASE("atomic write into a FIFO writes through it and keeps the FIFO", "[output_files]") {
  TempFolder dir("outputs");
  const std::string fifo = dir.file("pipe");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  FifoReader reader(fifo);
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + "\n";
  writeFileAtomically(fifo, text);
  CHECK(reader.finish() == text);
  struct stat st {};
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  CHECK(dir.entries() == std::vector<std::string>{"pipe"});
}

TEST_CASE("atomic write through a symbolic link to a device keeps the link", "[output_files]") {
  TempFolder dir("outputs");
  const std::string null = dir.file("null");
  REQUIRE(::symlink("/dev/null", null.c_str()) == 0);
  writeFileAtomically(null, std::string_view("discarded"));
  CHECK(fs::is_symlink(null));
  CHECK(fs::read_symlink(null) == "/dev/null");
  CHECK(dir.entries() == std::vector<std::string>{"null"});
  // A device that refuses the bytes is an IoError, not a silent success.
  const std::string full = dir.file("full");
  REQUIRE(::symlink("/dev/full", full.c_str()) == 0);
  CHECK_THROWS_AS(writeFileAtomically(full, std::string_view("x")), IoError);
  CHECK(fs::is_symlink(full));
  // A link to a regular file is still replaced, not followed (the contract of the editor's saves).
  const std::string target = dir.write("target.txt", "old");
  REQUIRE(::symlink(target.c_str(), dir.file("link.txt").c_str()) == 0);
  writeFileAtomically(dir.file("link.txt"), std::string_view("new"));
  CHECK_FALSE(fs::is_symlink(dir.file("link.txt")));
  CHECK(dir.read("target.txt") == "old");
  CHECK(dir.read("link.txt") == "new");
}

TEST_CASE("temporary names give their owner's process id", "[output_files]") {
  CHECK(temporaryOwner(".out.csv.tmp1234-0-99") == 1234);
  CHECK(temporaryOwner(".a.tmp7.txt.tmp42-3-1") == 42);
  CHECK(temporaryOwner("out.csv.tmp1234-0-99") == 0);  // not hidden
  CHECK(temporaryOwner(".out.csv") == 0);
  CHECK(temporaryOwner(".out.tmp-1") == 0);
  CHECK(temporaryOwner(".out.tmp12") == 0);
}

TEST_CASE("stale temporaries of dead processes are swept by the next write to the folder",
          "[output_files]") {
  TempFolder dir("outputs");
  const std::string stale = ".big.csv.tmp" + std::to_string(deadPid()) + "-0-17";
  const std::string live = ".other.obj.tmp" + std::to_string(::getppid()) + "-0-17";
  dir.write(stale, std::string(100000, 'x'));
  dir.write(live, "still being written by a running process");
  dir.write(".notes.tmp", "not a temporary");
  writeFileAtomically(dir.file("out.txt"), std::string_view("done"));
  CHECK(dir.entries() == std::vector<std::string>{".notes.tmp", live, "out.txt"});
  // The sweep itself, on a folder this process has not written to yet.
  TempFolder other("outputs");
  other.write(stale, "x");
  CHECK(sweepStaleTemporaries(other.path.string()) == 1);
  CHECK(other.entries().empty());
}

TEST_CASE("SIGTERM or SIGINT during a write removes the temporary", "[output_files]") {
  for (const int sig : {SIGTERM, SIGINT}) {
    TempFolder dir("outputs");
    const std::string target = dir.file("big.txt");
    const pid_t child = ::fork();
    if (child == 0) {
      ::signal(sig, SIG_DFL);
      writeFileAtomically(target, [](std::ostream& out) {
        for (;;) {
          out << std::string(1 << 16, 'x');
          ::usleep(1000);
        }
      });
      ::_exit(0);
    }
    // Wait until the child's temporary holds data, then stop the child.
    bool started = false;
    for (int i = 0; i < 2000 && !started; ++i) {
      for (const std::string& name : temporariesIn(dir))
        started = started || fs::file_size(dir.path / name) > 0;
      if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    CHECK(started);
    ::kill(child, sig);
    int status = 0;
    ::waitpid(child, &status, 0);
    INFO("signal " << sig);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("a full disk fails the write and leaves nothing", "[output_files]") {
  TinyDisk disk;
  if (!disk.mounted) {
    WARN("cannot mount a tmpfs here (needs root): full-disk case skipped");
    return;
  }
  const std::string kept = disk.dir.write("kept.txt", "precious");
  CHECK_THROWS_WITH(writeFileAtomically(disk.dir.file("big.txt"), std::string(200000, 'x')),
                    Catch::Contains("No space left on device"));
  CHECK_THROWS_AS(writeFileAtomically(kept, std::string(200000, 'y')), IoError);
  CHECK(disk.dir.entries() == std::vector<std::string>{"kept.txt"});
  CHECK(disk.dir.read("kept.txt") == "precious");
}
