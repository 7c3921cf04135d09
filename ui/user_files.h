// The editor's own files: its config and state folders, the recent-files list and the autosave
// recovery left by a previous run.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gc {

/// Folders: config = $XDG_CONFIG_HOME/greencage (default ~/.config/greencage), state =
/// $XDG_STATE_HOME/greencage (default ~/.local/state/greencage). When GREENCAGE_HOME is set (tests,
/// portable use) they are $GREENCAGE_HOME/config and $GREENCAGE_HOME/state. Not created here.
/// Empty variables count as unset, and a relative XDG_* value is ignored (as the XDG spec says).
/// The home folder is $HOME, else the user's entry in the password database; IoError when there is
/// none.
std::string configFolder();
std::string stateFolder();

/// Recently opened files, most recent first, at most 10, no duplicates (compared as absolute,
/// lexically normalised paths), stored one per line in configFolder()/recent-files.txt.
class RecentFiles {
 public:
  /// The most paths kept.
  static constexpr std::size_t kMaxPaths = 10;

  /// The list file, configFolder()/recent-files.txt.
  static std::string filePath();

  /// Reads the list file (blank lines skipped, paths normalised, duplicates and any beyond
  /// kMaxPaths dropped); a missing or unreadable file (or no config folder): empty list.
  void load();
  /// Moves/inserts the absolute, normalised `path` to the front, drops the oldest beyond
  /// kMaxPaths, and saves (IoError as save). An empty path, or one holding a line break, is
  /// ignored (it cannot be stored).
  void add(const std::string& path);
  /// Removes `path` (compared normalised) and saves when it was in the list (IoError as save).
  void remove(const std::string& path);
  /// The paths, absolute and normalised, most recent first.
  const std::vector<std::string>& paths() const;
  /// save() writes atomically, creating the folder; IoError on failure (callers log it).
  void save() const;

 private:
  std::vector<std::string> paths_;
};

/// The autosave recovery: the scene is saved to recoveryScenePath() (its generated parts beside
/// it, by saveScene) and a small info file records what it was and when.
std::string recoveryFolder();     ///< stateFolder()/recovery
std::string recoveryScenePath();  ///< recoveryFolder()/autosave.json
std::string recoveryInfoPath();   ///< recoveryFolder()/autosave-info.txt

struct RecoveryInfo {
  std::string originalPath;  ///< the scene's own file ("" when never saved)
  std::string sceneName;     ///< Scene::name at the time
  std::string savedAt;       ///< local time "YYYY-MM-DD HH:MM:SS"
};

/// The local time now as "YYYY-MM-DD HH:MM:SS".
std::string localTimeNow();

/// Writes recoveryInfoPath(): one "key=value" line per field (line breaks and backslashes escaped);
/// an empty savedAt is written as localTimeNow(). Atomic; creates the folder; IoError.
void writeRecoveryInfo(const RecoveryInfo& info);
/// The recovery left by a previous run, when autosave.json and its info exist (fields missing
/// from the info are ""); nullopt otherwise, also when they cannot be read. Never throws.
std::optional<RecoveryInfo> findRecovery();
/// Deletes the recovery folder's files, and the folder (no error when there are none); IoError
/// when something there cannot be removed.
void discardRecovery();

/// Makes the folder of `path` when it is missing (a path typed into Save as may name a new
/// folder); IoError when it cannot be made.
void createParentFolder(const std::string& path);

}  // namespace gc
