// Atomic file writing through a file-descriptor stream buffer, and whole-file reading.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <streambuf>
#include <vector>

#include "core/bounded_read.h"
#include "core/errors.h"

namespace gc {
namespace {

std::string errnoText(int err) { return std::strerror(err); }

/// An output stream buffer writing to a POSIX file descriptor; remembers the first write error.
class FdStreamBuf : public std::streambuf {
 public:
  explicit FdStreamBuf(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  FdStreamBuf(const FdStreamBuf&) = delete;
  FdStreamBuf& operator=(const FdStreamBuf&) = delete;

  /// errno of the first failed write, 0 when none failed.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type ch) override {
    if (!flushBuffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }

  int sync() override { return flushBuffer() ? 0 : -1; }

  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(buffer_.size())) {
      if (!flushBuffer() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

 private:
  bool flushBuffer() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = n == 0 || writeAll(pbase(), n);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }

  bool writeAll(const char* p, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

/// Splits `path` into its folder ("." when none) and its last component.
void splitPath(const std::string& path, std::string& dir, std::string& base) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    dir = ".";
    base = path;
  } else {
    dir = slash == 0 ? "/" : path.substr(0, slash);
    base = path.substr(slash + 1);
  }
}

/// Creates a new, unique temporary file beside `path`; returns its descriptor and sets `tmpPath`.
int createTemporary(const std::string& path, std::string& tmpPath) {
  static std::atomic<unsigned> counter{0};
  std::string dir, base;
  splitPath(path, dir, base);
  if (base.empty()) throw IoError(path + ": cannot write: the path names a folder");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto ticks = static_cast<unsigned long long>(
        std::chrono::steady_clock::now().time_since_epoch().count());
    tmpPath = (dir == "/" ? std::string("/") : dir + "/") + "." + base + ".tmp" +
              std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
              std::to_string(ticks % 1000000007ULL);
    const int fd = ::open(tmpPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST) throw IoError(path + ": cannot write: " + errnoText(errno));
  }
  throw IoError(path + ": cannot write: no free temporary name");
}

/// fsync()s the folder holding `path` so the rename is durable; failures are ignored (some file
/// systems refuse to sync folders).
void syncFolderOf(const std::string& path) {
  std::string dir, base;
  splitPath(path, dir, base);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  std::string tmpPath;
  int fd = createTemporary(path, tmpPath);
  auto discard = [&]() {
    if (fd >= 0) ::close(fd);
    fd = -1;
    ::unlink(tmpPath.c_str());
  };
  try {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) (void)::fchmod(fd, st.st_mode & 07777);
    FdStreamBuf buf(fd);
    std::ostream out(&buf);
    writer(out);
    out.flush();
    if (buf.error() != 0) throw IoError(path + ": cannot write: " + errnoText(buf.error()));
    if (!out) throw IoError(path + ": cannot write: output stream failed");
    if (::fsync(fd) != 0) throw IoError(path + ": cannot write: " + errnoText(errno));
    const int closeResult = ::close(fd);
    fd = -1;
    if (closeResult != 0) throw IoError(path + ": cannot write: " + errnoText(errno));
    if (::rename(tmpPath.c_str(), path.c_str()) != 0)
      throw IoError(path + ": cannot write: " + errnoText(errno));
  } catch (...) {
    discard();
    throw;
  }
  syncFolderOf(path);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string readFileBytes(const std::string& path) { return readCheckedFile(path, ReadChecks{}); }

void adviseHugePages(const void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kPage = 4096;
  if (bytes < (std::size_t{2} << 20)) return;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (e > b) (void)::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace gc
