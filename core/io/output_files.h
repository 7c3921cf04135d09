// An output transaction: several output files written to temporaries and renamed over their
// targets only when every one of them was written completely ("all or nothing").
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace gc {

/// Collects the outputs of one job. Each regular-file output is written to a new temporary
/// `.NAME.tmpPID-...` in its target's folder (removed on SIGINT/SIGTERM); commit() renames them
/// all over their targets once every output was flushed, synced and closed without error. An
/// OutputFiles destroyed (or discarded) before commit() removes its temporaries, so a job that
/// throws leaves no new file and every existing target untouched.
///
/// A target that exists and is not a regular file nor a folder (a FIFO, a character device, or a
/// symbolic link resolving to one) is opened and written directly, as is standard output ("-" in
/// open()): those cannot be taken back, so callers open them after their checks.
class OutputFiles {
 public:
  OutputFiles();
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Opens the output `path`; "-" is standard output. The stream stays valid until the
  /// OutputFiles is destroyed. Throws IoError "path: cannot write: reason" when it cannot be
  /// opened (a missing folder, a folder at `path`) and InvalidInput when `path` is already one
  /// of this transaction's outputs.
  std::ostream& open(const std::string& path);

  /// open() for a path taken literally: "-" is a file named "-".
  std::ostream& openFile(const std::string& path);

  /// Flushes and checks every output (write, fsync and close errors included), then renames the
  /// temporaries over their targets. Throws IoError naming the first output that failed; the
  /// temporaries are then removed and no target is replaced (but for a rename that fails after
  /// earlier ones succeeded: renames within a folder fail only when the target became a folder).
  void commit();

  /// Removes every temporary not yet committed (the destructor does this too).
  void discard();

 private:
  struct Output;
  std::ostream& openOutput(const std::string& path, bool dashIsStdout);
  std::vector<std::unique_ptr<Output>> outputs_;
};

/// "standard output" for "-", else `path`: how messages name an output.
std::string outputName(const std::string& path);

}  // namespace gc
