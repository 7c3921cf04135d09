// Whole-file reading and atomic file writing (temporary name in the same folder, fsync, rename).
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace gc {

/// Writes the file at `path` atomically: `writer` fills a stream bound to a new temporary file in
/// the same folder, which is flushed, fsync'ed and renamed over `path`. On any failure (the
/// temporary cannot be created, a write fails, the rename fails, or `writer` throws) the temporary
/// is removed and `path` is left as it was: an IoError is thrown for IO failures, and an exception
/// thrown by `writer` propagates unchanged. An existing file's permission bits are kept; a symbolic
/// link at `path` to a regular file (or to nothing) is replaced by the new file (not followed).
/// A target that is not a regular file (a FIFO, a character device, or a link to one) is written
/// directly, never replaced. The temporary is removed on SIGINT/SIGTERM, and stale temporaries of
/// dead processes in the folder are swept first (see core/temporary_files.h, core/output_files.h).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Writes `bytes` to `path` atomically (see the stream overload).
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// Reads the whole file at `path`; throws IoError ("path: cannot open: reason") when it cannot be
/// opened or read (a missing file, a folder, no permission).
std::string readFileBytes(const std::string& path);

/// Hints the kernel to back the whole pages inside [p, p + bytes) with transparent huge pages
/// (Linux madvise; ignored elsewhere or when refused). Call it on a large buffer before first
/// touching it: on virtual machines where page faults are slow this makes big parses much faster.
void adviseHugePages(const void* p, std::size_t bytes);

}  // namespace gc
