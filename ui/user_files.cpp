// The editor's config/state folders (XDG or GREENCAGE_HOME), recent-files list and autosave
// recovery info.
#include "ui/user_files.h"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <system_error>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "core/io/text_lines.h"

namespace gc {
namespace fs = std::filesystem;
namespace {

/// The variable's value, or "" when it is unset.
std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

fs::path homeFolder() {
  std::string home = env("HOME");
  if (home.empty()) {
    if (const passwd* pw = ::getpwuid(::getuid()); pw && pw->pw_dir) home = pw->pw_dir;
  }
  if (home.empty()) throw IoError("cannot find the home folder: HOME is not set");
  return fs::path(home);
}

/// $GREENCAGE_HOME/sub, else $xdgVar/greencage (when absolute), else ~/fallback/greencage.
std::string userFolder(const char* sub, const char* xdgVar, const char* fallback) {
  const std::string portable = env("GREENCAGE_HOME");
  if (!portable.empty()) return (fs::path(portable) / sub).string();
  const std::string xdg = env(xdgVar);
  if (!xdg.empty() && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "greencage").string();
  return (homeFolder() / fallback / "greencage").string();
}

void createFolder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw IoError(folder + ": cannot create folder: " + ec.message());
}

/// Absolute and lexically normal, without a trailing separator (but for the root).
std::string normalised(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) p = path;
  p = p.lexically_normal();
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

bool storable(const std::string& path) {
  return !path.empty() && path.find_first_of("\r\n") == std::string::npos;
}

std::string escape(const std::string& v) {
  std::string s;
  for (const char c : v) {
    if (c == '\\')
      s += "\\\\";
    else if (c == '\n')
      s += "\\n";
    else if (c == '\r')
      s += "\\r";
    else
      s += c;
  }
  return s;
}

std::string unescape(std::string_view v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == '\\' && i + 1 < v.size()) {
      const char n = v[++i];
      s += n == 'n' ? '\n' : n == 'r' ? '\r' : n;
    } else {
      s += v[i];
    }
  }
  return s;
}

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace

std::string configFolder() {
  return userFolder("config", "XDG_CONFIG_HOME", ".config");
}

std::string stateFolder() {
  return userFolder("state", "XDG_STATE_HOME", ".local/state");
}

std::string RecentFiles::filePath() {
  return (fs::path(configFolder()) / "recent-files.txt").string();
}

void RecentFiles::load() {
  paths_.clear();
  std::string text;
  try {
    text = readFileBytes(filePath());
  } catch (const Error&) {
    return;
  }
  forEachLine(text, [this](int, const char* b, const char* e) {
    if (b == e || paths_.size() >= kMaxPaths) return;
    const std::string p = normalised(std::string(b, e));
    if (std::find(paths_.begin(), paths_.end(), p) == paths_.end()) paths_.push_back(p);
  });
}

void RecentFiles::add(const std::string& path) {
  if (!storable(path)) return;
  const std::string p = normalised(path);
  paths_.erase(std::remove(paths_.begin(), paths_.end(), p), paths_.end());
  paths_.insert(paths_.begin(), p);
  if (paths_.size() > kMaxPaths) paths_.resize(kMaxPaths);
  save();
}

void RecentFiles::remove(const std::string& path) {
  if (path.empty()) return;
  const std::string p = normalised(path);
  const auto it = std::remove(paths_.begin(), paths_.end(), p);
  if (it == paths_.end()) return;
  paths_.erase(it, paths_.end());
  save();
}

const std::vector<std::string>& RecentFiles::paths() const {
  return paths_;
}

void RecentFiles::save() const {
  const std::string file = filePath();
  createFolder(configFolder());
  std::string text;
  for (const std::string& p : paths_) text += p + "\n";
  writeFileAtomically(file, text);
}

std::string recoveryFolder() {
  return (fs::path(stateFolder()) / "recovery").string();
}

std::string recoveryScenePath() {
  return (fs::path(recoveryFolder()) / "autosave.json").string();
}

std::string recoveryInfoPath() {
  return (fs::path(recoveryFolder()) / "autosave-info.txt").string();
}

std::string localTimeNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  ::localtime_r(&now, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &local);
  return buf;
}

void writeRecoveryInfo(const RecoveryInfo& info) {
  const std::string path = recoveryInfoPath();
  createFolder(recoveryFolder());
  const std::string savedAt = info.savedAt.empty() ? localTimeNow() : info.savedAt;
  writeFileAtomically(
      path, "# GreenCage autosave recovery\noriginal-path=" + escape(info.originalPath) +
                "\nscene-name=" + escape(info.sceneName) + "\nsaved-at=" + escape(savedAt) + "\n");
}

std::optional<RecoveryInfo> findRecovery() {
  try {
    if (!isFile(recoveryScenePath())) return std::nullopt;
    const std::string text = readFileBytes(recoveryInfoPath());
    RecoveryInfo info;
    forEachLine(text, [&info](int, const char* b, const char* e) {
      const std::string_view line(b, static_cast<std::size_t>(e - b));
      const std::size_t eq = line.find('=');
      if (line.empty() || line[0] == '#' || eq == std::string_view::npos) return;
      const std::string_view key = line.substr(0, eq);
      const std::string value = unescape(line.substr(eq + 1));
      if (key == "original-path")
        info.originalPath = value;
      else if (key == "scene-name")
        info.sceneName = value;
      else if (key == "saved-at")
        info.savedAt = value;
    });
    return info;
  } catch (const Error&) {
    return std::nullopt;
  }
}

void discardRecovery() {
  const std::string folder = recoveryFolder();
  std::error_code ec;
  fs::remove_all(folder, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw IoError(folder + ": cannot remove: " + ec.message());
}

/// A file's folder, made when missing (a path typed into Save as may name a new folder).
void createParentFolder(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::exists(parent, ec) && !fs::create_directories(parent, ec))
    throw IoError(parent.string() + ": cannot create the folder (" + ec.message() + ")");
}

}  // namespace gc
