// A fresh temporary folder for one test, removed with everything in it when the test ends.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"

namespace gc::test {

/// The bytes of a file ("" when it cannot be read, for tests that check a file is there apart).
inline std::string readFileText(const std::string& path) {
  try {
    return readFileBytes(path);
  } catch (const IoError&) {
    return "";
  }
}

/// A fresh, empty folder under the system temporary folder, removed (with its contents) on
/// destruction. Its name, greencage_<area>_<pid>_<n>, is unique within and across test runs.
struct TempFolder {
  /// The folder itself.
  std::filesystem::path path;

  /// Creates the folder; area names the tests that use it (as in "greencage_cage_...").
  explicit TempFolder(const std::string& area) {
    static int counter = 0;
    path =
        std::filesystem::temp_directory_path() /
        ("greencage_" + area + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  /// Removes the folder and its contents, ignoring any failure.
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  /// The path of name (which may hold sub-folders) inside the folder; nothing is created.
  std::string file(const std::string& name) const { return (path / name).string(); }

  /// Writes text as the file name inside the folder (creating any sub-folders), returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  /// The bytes of the file `name` inside the folder ("" when it cannot be read).
  std::string read(const std::string& name) const { return readFileText(file(name)); }

  bool exists(const std::string& name) const { return std::filesystem::exists(file(name)); }

  /// The names of the entries directly in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

}  // namespace gc::test
