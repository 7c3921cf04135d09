// Whole-file reading that checks the first block before reading the rest, and reads in chunks.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace gc {

/// What a file's first block says about the rest (see ReadChecks::first).
struct FileNeeds {
  /// The most bytes the whole file can need (e.g. the length its header declares); bytes after
  /// that are not read.
  std::size_t maxBytes = static_cast<std::size_t>(-1);
  /// Check the file as text from here on (see ReadChecks::text).
  bool text = false;
};

/// What readCheckedFile checks while it reads.
struct ReadChecks {
  /// Text: every chunk is checked for NUL bytes as it arrives, so binary data (a picture, a sparse
  /// file of zeros, /dev/zero) is refused after its first chunk with InvalidInput
  /// "path:LINE: binary data, not a text file" (the message of checkTextFile).
  bool text = false;
  /// Called once with the first block (the whole file when it is shorter) before anything more is
  /// read; it may throw to refuse the file (a wrong signature), and says what the rest needs.
  std::function<FileNeeds(std::string_view firstBlock)> first;
};

/// Bytes read before `ReadChecks::first` is called (64 KiB).
constexpr std::size_t kFirstBlockBytes = std::size_t{1} << 16;

/// The most bytes any file read may take: this machine's physical memory (a file larger than that
/// cannot be held, let alone parsed).
std::size_t maxFileBytes();

/// Reads the file at `path` (regular or special: a FIFO, a character device) in chunks, applying
/// `checks`. IoError "path: cannot open: reason" / "path: cannot read: reason" when it cannot be
/// read (missing, a folder, no permission), and also when it is larger than maxFileBytes() (a
/// regular file is refused before its rest is read, a stream once it has gone past that).
std::string readCheckedFile(const std::string& path, const ReadChecks& checks);

/// Reads a text file: readCheckedFile with ReadChecks::text.
std::string readTextFile(const std::string& path);

}  // namespace gc
