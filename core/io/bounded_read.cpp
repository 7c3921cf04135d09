// Whole-file reading in chunks: first-block checks, NUL detection for text, a memory bound.
#include "core/io/bounded_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"

namespace gc {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{16} << 20;

/// Closes a file descriptor on every path out.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

std::string megabytes(std::size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

/// Throws the text-file error when data[from, to) holds a NUL byte. The line is that of the first
/// byte checkTextFile refuses (a control character other than tab, CR, LF, FF, VT; or DEL), so the
/// message is the one the parser would give for the whole file.
void checkNoNul(const std::string& data, std::size_t from, std::size_t to,
                const std::string& path) {
  const void* nul = std::memchr(data.data() + from, '\0', to - from);
  if (!nul) return;
  const char* const end = static_cast<const char*>(nul);
  long line = 1;
  for (const char* p = data.data(); p < end; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '\n') ++line;
    if (c >= 0x20 ? c == 0x7f : c != '\n' && c != '\t' && c != '\r' && c != '\f' && c != '\v')
      break;
  }
  throw InvalidInput(path + ":" + std::to_string(line) + ": binary data, not a text file");
}

}  // namespace

std::size_t maxFileBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return static_cast<std::size_t>(-1);
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize);
}

std::string readCheckedFile(const std::string& path, const ReadChecks& checks) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path + ": cannot open: " + std::strerror(errno));
  const FdCloser closer{fd};
  struct stat st {};
  std::size_t expected = 0;
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw IoError(path + ": cannot open: " + std::strerror(EISDIR));
    if (S_ISREG(st.st_mode) && st.st_size > 0) expected = static_cast<std::size_t>(st.st_size);
  }
  const std::size_t memoryLimit = maxFileBytes();
  bool text = checks.text;
  std::string data;
  std::size_t size = 0;
  std::size_t checked = 0;  // data[0, checked) has been checked for NUL bytes
  // Reads until `target` bytes are held; false at the end of the file.
  auto readUpTo = [&](std::size_t target) {
    if (data.size() < target) data.resize(target);
    while (size < target) {
      const ssize_t n = ::read(fd, &data[size], target - size);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw IoError(path + ": cannot read: " + std::strerror(errno));
      }
      if (n == 0) return false;
      size += static_cast<std::size_t>(n);
      if (text) {
        checkNoNul(data, checked, size, path);
        checked = size;
      }
    }
    return true;
  };
  // The first block, checked before anything else is read (or allocated).
  bool more = readUpTo(kFirstBlockBytes);
  std::size_t need = static_cast<std::size_t>(-1);
  if (checks.first) {
    const FileNeeds needs = checks.first(std::string_view(data.data(), size));
    need = needs.maxBytes;
    if (needs.text && !text) {
      text = true;
      checkNoNul(data, 0, size, path);
      checked = size;
    }
  }
  if (size >= need) {
    data.resize(need);
    return data;
  }
  const std::size_t limit = std::min(need, memoryLimit);
  const auto tooLarge = [&](const std::string& what) {
    return IoError(path + ": cannot read: " + what + " is larger than this machine's memory (" +
                   megabytes(memoryLimit) + ")");
  };
  if (more && expected > memoryLimit && need > memoryLimit)
    throw tooLarge("the file (" + megabytes(expected) + ")");
  if (more && expected > size) {
    // A regular file: read the rest into one buffer of its size (+1 to see it has grown).
    data.reserve(std::min(expected, limit) + 1);
    adviseHugePages(data.data(), data.capacity());
  }
  while (more && size < limit) {
    std::size_t target = size + kChunkBytes;
    if (expected > size) target = std::min(target, expected + 1);
    more = readUpTo(std::min(target, limit));
  }
  if (more && size >= need) {
    data.resize(need);
    return data;
  }
  if (more) {
    // The memory limit is reached: one more byte tells whether anything remains.
    char extra = 0;
    ssize_t n;
    do n = ::read(fd, &extra, 1);
    while (n < 0 && errno == EINTR);
    if (n > 0) throw tooLarge("the input");
  }
  data.resize(size);
  return data;
}

std::string readTextFile(const std::string& path) {
  ReadChecks checks;
  checks.text = true;
  return readCheckedFile(path, checks);
}

}  // namespace gc
