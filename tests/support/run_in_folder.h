// Runs a shell command line in a folder and captures its exit status, standard output and error.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/temp_folder.h"

namespace gc::test {

struct CommandResult {
  int status = -1;  ///< the exit status (-1 when it did not exit normally)
  std::string out, err;
};

/// Runs `commandLine` with `folder` as the working folder and no standard input; the output is
/// caught in two files in the folder, read back and removed.
inline CommandResult runInFolder(const std::filesystem::path& folder,
                                 const std::string& commandLine) {
  const std::string out = (folder / ".stdout").string(), err = (folder / ".stderr").string();
  const std::string cmd = "cd '" + folder.string() + "' && " + commandLine + " > '" + out +
                          "' 2> '" + err + "' < /dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFileText(out), readFileText(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace gc::test
