// The editor's own files under GREENCAGE_HOME / XDG folders: recent files (order, dedupe, limit,
// persistence) and the autosave recovery (write, find, discard), also with missing folders.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/util/errors.h"
#include "support/temp_folder.h"
#include "ui/user_files.h"

namespace fs = std::filesystem;

namespace {

/// Sets (or, with nullptr, unsets) an environment variable for one scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("user folders follow GREENCAGE_HOME, then XDG, then HOME", "[ui][user-files]") {
  gc::test::TempFolder dir("user_files");
  const std::string home = dir.path.string();
  {
    ScopedEnv portable("GREENCAGE_HOME", home.c_str());
    ScopedEnv xdg("XDG_CONFIG_HOME", "/xdg/config");
    CHECK(gc::configFolder() == home + "/config");
    CHECK(gc::stateFolder() == home + "/state");
    CHECK(gc::recoveryFolder() == home + "/state/recovery");
    CHECK(gc::recoveryScenePath() == home + "/state/recovery/autosave.json");
    CHECK(gc::RecentFiles::filePath() == home + "/config/recent-files.txt");
    CHECK_FALSE(fs::exists(gc::configFolder()));  // not created by asking
  }
  {
    ScopedEnv portable("GREENCAGE_HOME", nullptr);
    ScopedEnv xdgConfig("XDG_CONFIG_HOME", "/xdg/config");
    ScopedEnv xdgState("XDG_STATE_HOME", "/xdg/state");
    CHECK(gc::configFolder() == "/xdg/config/greencage");
    CHECK(gc::stateFolder() == "/xdg/state/greencage");
  }
  {
    ScopedEnv portable("GREENCAGE_HOME", "");
    ScopedEnv xdgConfig("XDG_CONFIG_HOME", "relative/ignored");
    ScopedEnv xdgState("XDG_STATE_HOME", nullptr);
    ScopedEnv homeVar("HOME", "/home/someone");
    CHECK(gc::configFolder() == "/home/someone/.config/greencage");
    CHECK(gc::stateFolder() == "/home/someone/.local/state/greencage");
  }
}

TEST_CASE("recent files: order, dedupe, limit and persistence", "[ui][user-files]") {
  gc::test::TempFolder dir("user_files");
  const std::string home = dir.file("home");  // does not exist yet
  ScopedEnv portable("GREENCAGE_HOME", home.c_str());
  const std::string base = dir.path.string();

  gc::RecentFiles recent;
  recent.load();  // no folder, no file
  CHECK(recent.paths().empty());

  recent.add(base + "/a.json");
  recent.add(base + "/b.json");
  recent.add(base + "/sub/../a.json");  // the same file as the first: moves to the front
  CHECK(recent.paths() == std::vector<std::string>{base + "/a.json", base + "/b.json"});
  REQUIRE(fs::is_regular_file(home + "/config/recent-files.txt"));
  CHECK(gc::readFileBytes(home + "/config/recent-files.txt") ==
        base + "/a.json\n" + base + "/b.json\n");

  // Relative paths are stored absolute.
  recent.add("relative.json");
  CHECK(recent.paths().front() == (fs::current_path() / "relative.json").string());
  recent.remove("./relative.json");
  CHECK(recent.paths().size() == 2);
  recent.add("");           // ignored
  recent.add("bad\nname");  // cannot be stored: ignored
  CHECK(recent.paths().size() == 2);

  for (int i = 0; i < 12; ++i) recent.add(base + "/f" + std::to_string(i) + ".json");
  REQUIRE(recent.paths().size() == 10);
  CHECK(recent.paths().front() == base + "/f11.json");
  CHECK(recent.paths().back() == base + "/f2.json");

  recent.remove(base + "/f5.json");
  recent.remove(base + "/never-there.json");
  CHECK(recent.paths().size() == 9);

  gc::RecentFiles again;
  again.load();
  CHECK(again.paths() == recent.paths());

  // A hand-edited file: CRLF, blank lines, duplicates and more than 10 entries.
  std::string text = "/x/one\r\n\r\n/x/./one\n/x/two/\n";
  for (int i = 0; i < 20; ++i) text += "/y/" + std::to_string(i) + "\n";
  gc::writeFileAtomically(home + "/config/recent-files.txt", text);
  again.load();
  REQUIRE(again.paths().size() == 10);
  CHECK(again.paths()[0] == "/x/one");
  CHECK(again.paths()[1] == "/x/two");
  CHECK(again.paths()[2] == "/y/0");
  CHECK(again.paths()[9] == "/y/7");
}

TEST_CASE("recent files: a folder that cannot be created is an IoError", "[ui][user-files]") {
  gc::test::TempFolder dir("user_files");
  const std::string blocker = dir.write("file", "x");  // a file where the folder should be
  ScopedEnv portable("GREENCAGE_HOME", blocker.c_str());
  gc::RecentFiles recent;
  recent.load();
  CHECK(recent.paths().empty());
  CHECK_THROWS_AS(recent.add("/some/scene.json"), gc::IoError);
  CHECK(recent.paths().size() == 1);  // kept in memory for this run
  CHECK_THROWS_AS(recent.save(), gc::IoError);
  CHECK_THROWS_AS(gc::writeRecoveryInfo({"/a", "b", ""}), gc::IoError);
  CHECK_FALSE(gc::findRecovery().has_value());
}

TEST_CASE("recovery: write, find, discard", "[ui][user-files]") {
  gc::test::TempFolder dir("user_files");
  const std::string home = dir.file("portable");
  ScopedEnv portable("GREENCAGE_HOME", home.c_str());

  // Nothing yet, not even the folder.
  CHECK_FALSE(gc::findRecovery().has_value());
  CHECK_NOTHROW(gc::discardRecovery());

  gc::writeRecoveryInfo({"/scenes/my scene.json", "line one\nback\\slash", "2024-05-06 07:08:09"});
  CHECK(fs::is_directory(gc::recoveryFolder()));
  CHECK_FALSE(gc::findRecovery().has_value());  // the info alone is no recovery

  gc::writeFileAtomically(gc::recoveryScenePath(), "{}\n");
  gc::writeFileAtomically(gc::recoveryFolder() + "/autosave-part0.obj", "v 0 0 0\n");
  auto found = gc::findRecovery();
  REQUIRE(found.has_value());
  CHECK(found->originalPath == "/scenes/my scene.json");
  CHECK(found->sceneName == "line one\nback\\slash");
  CHECK(found->savedAt == "2024-05-06 07:08:09");

  // An empty savedAt is filled with the local time now; a never-saved scene has no path.
  gc::writeRecoveryInfo({"", "demo:bar-twist", ""});
  found = gc::findRecovery();
  REQUIRE(found.has_value());
  CHECK(found->originalPath == "");
  CHECK(found->sceneName == "demo:bar-twist");
  REQUIRE(found->savedAt.size() == 19);
  CHECK(found->savedAt[4] == '-');
  CHECK(found->savedAt[10] == ' ');
  CHECK(found->savedAt[13] == ':');
  CHECK(found->savedAt.substr(0, 4) == gc::localTimeNow().substr(0, 4));

  gc::discardRecovery();
  CHECK_FALSE(fs::exists(gc::recoveryScenePath()));
  CHECK_FALSE(fs::exists(gc::recoveryFolder() + "/autosave-part0.obj"));
  CHECK_FALSE(fs::exists(gc::recoveryInfoPath()));
  CHECK_FALSE(gc::findRecovery().has_value());
  CHECK_NOTHROW(gc::discardRecovery());  // again: nothing there
}

TEST_CASE("recovery: the scene without its info is no recovery", "[ui][user-files]") {
  gc::test::TempFolder dir("user_files");
  ScopedEnv portable("GREENCAGE_HOME", dir.path.string().c_str());
  fs::create_directories(gc::recoveryFolder());
  gc::writeFileAtomically(gc::recoveryScenePath(), "{}\n");
  CHECK_FALSE(gc::findRecovery().has_value());
  // An info file with unknown and malformed lines: the known fields are read, the rest ignored.
  gc::writeFileAtomically(gc::recoveryInfoPath(),
                          "# comment\r\nscene-name=x=y\r\nfuture-field=1\r\ngarbage\r\n");
  const auto found = gc::findRecovery();
  REQUIRE(found.has_value());
  CHECK(found->sceneName == "x=y");
  CHECK(found->originalPath == "");
  CHECK(found->savedAt == "");
}
