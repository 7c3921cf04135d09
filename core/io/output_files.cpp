// Output transactions: temporaries beside the targets, direct writes to special files and
// standard output, every error checked before anything is renamed.
#include "core/io/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "core/util/errors.h"
#include "core/io/fd_stream_buf.h"
#include "core/io/temporary_files.h"

namespace gc {

struct OutputFiles::Output {
  std::string path;     ///< the target, as given
  std::string tmpPath;  ///< empty for a direct output
  int fd = -1;
  bool isStdout = false;
  bool committed = false;
  std::unique_ptr<FdStreamBuf> buf;
  std::unique_ptr<std::ostream> stream;
  std::string name() const { return isStdout ? "standard output" : path; }
};

namespace {

[[noreturn]] void failWrite(const std::string& name, int err) {
  throw IoError(name + ": cannot write: " + std::strerror(err));
}

/// fsync()s the folder holding `path` so the rename is durable; failures are ignored (some file
/// systems refuse to sync folders).
void syncFolderOf(const std::string& path) {
  std::string folder, base;
  splitPath(path, folder, base);
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string outputName(const std::string& path) {
  return path == "-" ? "standard output" : path;
}

OutputFiles::OutputFiles() = default;

OutputFiles::~OutputFiles() {
  discard();
}

std::ostream& OutputFiles::open(const std::string& path) {
  return openOutput(path, true);
}

std::ostream& OutputFiles::openFile(const std::string& path) {
  return openOutput(path, false);
}

std::ostream& OutputFiles::openOutput(const std::string& path, bool dashIsStdout) {
  if (path.empty()) throw InvalidInput("an output path is empty");
  for (const auto& o : outputs_)
    if (o->path == path)
      throw InvalidInput((dashIsStdout ? outputName(path) : path) + ": named as two outputs");
  auto out = std::make_unique<Output>();
  out->path = path;
  if (dashIsStdout && path == "-") {
    // What the program printed before goes first.
    std::cout.flush();
    std::fflush(stdout);
    out->isStdout = true;
    out->fd = STDOUT_FILENO;
  } else {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;  // follows symbolic links
    if (exists && S_ISDIR(st.st_mode)) failWrite(path, EISDIR);
    if (exists && !S_ISREG(st.st_mode)) {
      // A FIFO, a device, a socket: write into it, never replace it.
      out->fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (out->fd < 0) failWrite(path, errno);
    } else {
      out->fd = createTemporaryBeside(path, out->tmpPath);
      if (exists) (void)::fchmod(out->fd, st.st_mode & 07777);
    }
  }
  out->buf = std::make_unique<FdStreamBuf>(out->fd);
  out->stream = std::make_unique<std::ostream>(out->buf.get());
  outputs_.push_back(std::move(out));
  return *outputs_.back()->stream;
}

void OutputFiles::commit() {
  try {
    for (auto& o : outputs_) {
      if (o->committed) continue;
      o->stream->flush();
      if (o->buf->error() != 0) failWrite(o->name(), o->buf->error());
      if (!*o->stream) throw IoError(o->name() + ": cannot write: output stream failed");
      if (!o->tmpPath.empty() && ::fsync(o->fd) != 0) failWrite(o->name(), errno);
      if (!o->isStdout) {
        const int result = ::close(o->fd);
        o->fd = -1;
        if (result != 0) failWrite(o->name(), errno);
      }
    }
    for (auto& o : outputs_) {
      if (o->committed || o->tmpPath.empty()) continue;
      if (::rename(o->tmpPath.c_str(), o->path.c_str()) != 0) failWrite(o->name(), errno);
      forgetTemporary(o->tmpPath);
      o->committed = true;
    }
  } catch (...) {
    discard();
    throw;
  }
  for (auto& o : outputs_) {
    o->committed = true;
    if (!o->tmpPath.empty()) syncFolderOf(o->path);
  }
}

void OutputFiles::discard() {
  for (auto& o : outputs_) {
    if (o->committed) continue;
    if (o->fd >= 0 && !o->isStdout) ::close(o->fd);
    o->fd = -1;
    if (!o->tmpPath.empty()) removeTemporary(o->tmpPath);
    o->committed = true;  // nothing left to do for it
  }
}

}  // namespace gc
