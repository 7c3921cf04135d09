// FileBrowser: folder listing, typed-path rules, and the ImGui window driven headless (no GL).
#include <imgui.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/error_message.h"
#include "support/temp_folder.h"
#include "ui/file_browser.h"
#include "ui/input_event.h"

namespace {

namespace fs = std::filesystem;
using gc::FileBrowser;
using gc::FileBrowserMode;
using gc::FileFilter;
using gc::Key;

const FileFilter kModels{"Models (*.obj *.gltf *.glb)", {".obj", ".gltf", ".glb"}};
const FileFilter kAll{"All files", {}};

/// Sets an environment variable for one scope and puts the old value back.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const std::string& n, const char* value) : name(n) {
    if (const char* v = std::getenv(n.c_str())) old = v;
    if (value)
      ::setenv(n.c_str(), value, 1);
    else
      ::unsetenv(n.c_str());
  }
  ~ScopedEnv() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

/// A folder the widget tests browse: two sub-folders (one nested file), models, a text file.
struct Tree {
  gc::test::TempFolder temp{"file_browser"};
  std::string root = temp.path.string();
  Tree() {
    temp.write("A.obj", "o");
    temp.write("b.OBJ", "o");
    temp.write("notes.txt", "t");
    temp.write("alpha/inner.obj", "o");
    fs::create_directories(temp.path / "Beta");
  }
};

/// A headless ImGui context (no renderer: the font atlas is built on the CPU and never uploaded)
/// with the editor's key map, running whole frames around FileBrowser::draw().
class Ui {
 public:
  Ui() {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(1280.0f, 800.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    io.KeyMap[ImGuiKey_Tab] = int(Key::Tab);
    io.KeyMap[ImGuiKey_LeftArrow] = int(Key::Left);
    io.KeyMap[ImGuiKey_RightArrow] = int(Key::Right);
    io.KeyMap[ImGuiKey_UpArrow] = int(Key::Up);
    io.KeyMap[ImGuiKey_DownArrow] = int(Key::Down);
    io.KeyMap[ImGuiKey_PageUp] = int(Key::PageUp);
    io.KeyMap[ImGuiKey_PageDown] = int(Key::PageDown);
    io.KeyMap[ImGuiKey_Home] = int(Key::Home);
    io.KeyMap[ImGuiKey_End] = int(Key::End);
    io.KeyMap[ImGuiKey_Insert] = int(Key::Insert);
    io.KeyMap[ImGuiKey_Delete] = int(Key::Delete);
    io.KeyMap[ImGuiKey_Backspace] = int(Key::Backspace);
    io.KeyMap[ImGuiKey_Space] = int(Key::Space);
    io.KeyMap[ImGuiKey_Enter] = int(Key::Enter);
    io.KeyMap[ImGuiKey_Escape] = int(Key::Escape);
    io.KeyMap[ImGuiKey_A] = int(Key::A);
    io.KeyMap[ImGuiKey_C] = int(Key::C);
    io.KeyMap[ImGuiKey_V] = int(Key::V);
    io.KeyMap[ImGuiKey_X] = int(Key::X);
    io.KeyMap[ImGuiKey_Y] = int(Key::Y);
    io.KeyMap[ImGuiKey_Z] = int(Key::Z);
  }
  ~Ui() { ImGui::DestroyContext(context_); }
  Ui(const Ui&) = delete;
  Ui& operator=(const Ui&) = delete;

  /// One frame; a path the browser returns is kept in results.
  void frame() {
    ImGui::NewFrame();
    if (auto chosen = browser.draw()) results.push_back(*chosen);
    ImGui::Render();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }
  /// Types text, one character a frame, then lets the field settle.
  void type(const std::string& text) {
    for (char c : text) {
      ImGui::GetIO().AddInputCharacter(static_cast<unsigned char>(c));
      frame();
    }
    frame();
  }
  /// Presses key: down for one frame, up the next, then two quiet frames (refocusing).
  void press(Key key) {
    ImGui::GetIO().KeysDown[int(key)] = true;
    frame();
    ImGui::GetIO().KeysDown[int(key)] = false;
    frames(3);
  }
  /// Clicks (twice for a double-click) the left button at the middle of the entry name.
  void click(const std::string& name, int clicks = 1) {
    const auto at = browser.entryPosition(name);
    REQUIRE(at);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(at->first, at->second);
    frame();
    for (int i = 0; i < clicks; ++i) {
      io.MouseDown[0] = true;
      frame();
      io.MouseDown[0] = false;
      frame();
    }
    frames(2);
  }
  /// Runs a frame; whether any ImGui popup (the browser's modal included) is open after draw().
  bool anyPopupOpen() {
    ImGui::NewFrame();
    if (auto chosen = browser.draw()) results.push_back(*chosen);
    const bool open = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopup);
    ImGui::Render();
    return open;
  }

  FileBrowser browser;
  std::vector<std::string> results;

 private:
  ImGuiContext* context_ = nullptr;
};

std::string join(const std::string& a, const std::string& b) {
  return (fs::path(a) / b).string();
}

}  // namespace

TEST_CASE("listFolder lists folders then matching files, sorted, hidden left out",
          "[ui][file-browser]") {
  gc::test::TempFolder temp("file_browser");
  temp.write("b.OBJ", "");
  temp.write("A.obj", "");
  temp.write("c.gltf", "");
  temp.write("e.Glb", "");
  temp.write("d.txt", "");
  temp.write("obj", "");  // "obj" is not an extension of it
  temp.write(".hidden.obj", "");
  temp.write("Beta/x.obj", "");
  temp.write("alpha/deeper/y.obj", "");
  temp.write(".git/config", "");
  fs::create_symlink(temp.path / "alpha", temp.path / "link_to_alpha");
  fs::create_symlink(temp.path / "A.obj", temp.path / "link.obj");
  fs::create_symlink(temp.path / "missing.obj", temp.path / "broken.obj");

  const gc::FolderListing models = gc::listFolder(temp.path.string(), kModels);
  CHECK(models.error.empty());
  CHECK(models.folders == std::vector<std::string>{"alpha", "Beta", "link_to_alpha"});
  CHECK(models.files == std::vector<std::string>{"A.obj", "b.OBJ", "c.gltf", "e.Glb", "link.obj"});

  const gc::FolderListing all = gc::listFolder(temp.path.string(), kAll);
  CHECK(all.folders == models.folders);
  CHECK(all.files ==
        std::vector<std::string>{"A.obj", "b.OBJ", "c.gltf", "d.txt", "e.Glb", "link.obj", "obj"});

  // Extensions given without the dot or upper-case match the same way.
  const gc::FolderListing text = gc::listFolder(temp.path.string(), FileFilter{"Text", {"TXT"}});
  CHECK(text.files == std::vector<std::string>{"d.txt"});

  const gc::FolderListing nested = gc::listFolder(temp.file("alpha"), kModels);
  CHECK(nested.folders == std::vector<std::string>{"deeper"});
  CHECK(nested.files.empty());
  CHECK(nested.error.empty());
}

TEST_CASE("listFolder reports folders it cannot read", "[ui][file-browser]") {
  gc::test::TempFolder temp("file_browser");
  temp.write("file.obj", "");

  const gc::FolderListing missing = gc::listFolder(temp.file("nope"), kModels);
  CHECK(missing.error == "No folder " + temp.file("nope"));
  CHECK(missing.folders.empty());
  CHECK(missing.files.empty());

  const gc::FolderListing notFolder = gc::listFolder(temp.file("file.obj"), kModels);
  CHECK(notFolder.error == temp.file("file.obj") + " is not a folder");
  CHECK(notFolder.files.empty());

  CHECK(gc::listFolder("", kModels).error == "No folder given");

  const gc::FolderListing empty = gc::listFolder(temp.path.string(), FileFilter{"Text", {".txt"}});
  CHECK(empty.error.empty());
  CHECK(empty.files.empty());

  // A folder without read permission (root reads it anyway, so only checked as another user).
  temp.write("locked/secret.obj", "");
  ::chmod(temp.file("locked").c_str(), 0);
  const gc::FolderListing locked = gc::listFolder(temp.file("locked"), kModels);
  ::chmod(temp.file("locked").c_str(), 0755);
  if (::geteuid() != 0) {
    CHECK(locked.error.rfind("Cannot read folder " + temp.file("locked") + ": ", 0) == 0);
    CHECK(locked.files.empty());
  } else {
    CHECK(locked.files == std::vector<std::string>{"secret.obj"});
  }
}

TEST_CASE("resolveTypedPath resolves against the folder, expands ~ and normalises",
          "[ui][file-browser]") {
  using gc::resolveTypedPath;
  CHECK(resolveTypedPath("/x/y", "a/b.obj") == "/x/y/a/b.obj");
  CHECK(resolveTypedPath("/x/y", "../z") == "/x/z");
  CHECK(resolveTypedPath("/x/y", "./a/./b/../c/") == "/x/y/a/c");
  CHECK(resolveTypedPath("/x/y/", "") == "/x/y");
  CHECK(resolveTypedPath("/x/y", "  name.obj ") == "/x/y/name.obj");
  CHECK(resolveTypedPath("/x/y", "/p/./q//r/") == "/p/q/r");
  CHECK(resolveTypedPath("/x/y", "/..") == "/");
  CHECK(resolveTypedPath("/x/y", "../../../..") == "/");
  CHECK(resolveTypedPath("/x/y", "~user") == "/x/y/~user");
  CHECK(resolveTypedPath("rel", "m.obj") == (fs::current_path() / "rel" / "m.obj").string());
  CHECK(resolveTypedPath("", "m.obj") == (fs::current_path() / "m.obj").string());
  {
    ScopedEnv home("HOME", "/home/tester");
    CHECK(resolveTypedPath("/x", "~") == "/home/tester");
    CHECK(resolveTypedPath("/x", "~/") == "/home/tester");
    CHECK(resolveTypedPath("/x", "~/models/../m.obj") == "/home/tester/m.obj");
  }
  {
    ScopedEnv home("HOME", nullptr);
    CHECK(gc::test::invalidInputMessage([] { resolveTypedPath("/x", "~/m.obj"); }) ==
          "cannot expand \"~\" in \"~/m.obj\": HOME is not set");
  }
}

TEST_CASE("withDefaultExtension appends the filter's first extension when none is there",
          "[ui][file-browser]") {
  using gc::withDefaultExtension;
  CHECK(withDefaultExtension("/a/model", kModels) == "/a/model.obj");
  CHECK(withDefaultExtension("/a/model.OBJ", kModels) == "/a/model.OBJ");
  CHECK(withDefaultExtension("/a/model.glb", kModels) == "/a/model.glb");
  CHECK(withDefaultExtension("/a/model.txt", kModels) == "/a/model.txt.obj");
  CHECK(withDefaultExtension("/a/model.", kModels) == "/a/model.obj");
  CHECK(withDefaultExtension("/a.obj/model", kModels) == "/a.obj/model.obj");
  CHECK(withDefaultExtension("/a/model", FileFilter{"Cages", {"json"}}) == "/a/model.json");
  CHECK(withDefaultExtension("/a/model", kAll) == "/a/model");
  CHECK(gc::test::invalidInputMessage([] { withDefaultExtension("", kModels); }) ==
        "no file name given");
  CHECK(gc::test::invalidInputMessage([] { withDefaultExtension("/a/", kModels); }) ==
        "no file name in \"/a/\"");
}

TEST_CASE("file browser: typing a file name and Enter confirms that path once",
          "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels, kAll}, tree.root);
  ui.frames(3);
  REQUIRE(ui.browser.isOpen());
  CHECK(ui.browser.folder() == tree.root);
  CHECK(ui.anyPopupOpen());
  ui.type("A.obj");
  CHECK(ui.browser.typedPath() == "A.obj");
  CHECK(ui.results.empty());
  ui.press(Key::Enter);
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "A.obj")});
  CHECK_FALSE(ui.browser.isOpen());
  ui.frames(3);
  CHECK(ui.results.size() == 1);
  CHECK_FALSE(ui.anyPopupOpen());
}

TEST_CASE("file browser: a typed folder and Enter enters it", "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, tree.root);
  ui.frames(3);
  ui.type("alpha");
  ui.press(Key::Enter);
  CHECK(ui.results.empty());
  REQUIRE(ui.browser.isOpen());
  CHECK(ui.browser.folder() == join(tree.root, "alpha"));
  CHECK(ui.browser.typedPath().empty());
  CHECK(ui.browser.listing().files == std::vector<std::string>{"inner.obj"});
  // The field has the focus again: the next name typed is taken from the new folder.
  ui.type("inner.obj");
  ui.press(Key::Enter);
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "alpha/inner.obj")});

  // "..", typed, goes up.
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, join(tree.root, "alpha"));
  ui.frames(3);
  ui.type("..");
  ui.press(Key::Enter);
  CHECK(ui.browser.folder() == tree.root);
  CHECK(ui.browser.isOpen());
}

TEST_CASE("file browser: Open of a missing file shows an error and does not confirm",
          "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, tree.root);
  ui.frames(3);
  ui.type("nope.obj");
  ui.press(Key::Enter);
  CHECK(ui.results.empty());
  CHECK(ui.browser.isOpen());
  CHECK(ui.browser.errorLine() == "No file " + join(tree.root, "nope.obj"));
  // A typed folder path that does not exist is an error too.
  ui.type("nowhere/");
  ui.press(Key::Enter);
  CHECK(ui.results.empty());
  CHECK(ui.browser.errorLine() == "No folder " + join(tree.root, "nowhere"));
  // The field keeps the focus: a correct name then confirms (typing replaces the selected text).
  ui.type("b.OBJ");
  CHECK(ui.browser.typedPath() == "b.OBJ");
  CHECK(ui.browser.errorLine().empty());
  ui.press(Key::Enter);
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "b.OBJ")});
}

TEST_CASE("file browser: Save of an existing file asks before confirming", "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Save model", FileBrowserMode::Save, {kModels}, tree.root, "A");
  ui.frames(3);
  CHECK(ui.browser.typedPath() == "A");
  ui.press(Key::Enter);
  // "A" became A.obj, which exists: the question shows, the Enter that asked does not answer it.
  CHECK(ui.results.empty());
  REQUIRE(ui.browser.askingReplace());
  CHECK(ui.browser.replacePath() == join(tree.root, "A.obj"));
  ui.frames(2);
  CHECK(ui.browser.askingReplace());
  // Escape = No: back in the browser, still open.
  ui.press(Key::Escape);
  CHECK_FALSE(ui.browser.askingReplace());
  CHECK(ui.browser.isOpen());
  CHECK(ui.results.empty());
  // Asked again, Enter = Yes.
  ui.press(Key::Enter);
  CHECK(ui.browser.askingReplace());
  ui.press(Key::Enter);
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "A.obj")});
  CHECK_FALSE(ui.browser.isOpen());
  CHECK_FALSE(ui.anyPopupOpen());
}

TEST_CASE("file browser: Save of a new name appends the extension and confirms at once",
          "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Save model", FileBrowserMode::Save, {kModels}, tree.root, "untitled");
  ui.frames(3);
  // The default name is selected when the field takes the focus: typing replaces it.
  ui.type("fresh");
  CHECK(ui.browser.typedPath() == "fresh");
  ui.press(Key::Enter);
  CHECK_FALSE(ui.browser.askingReplace());
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "fresh.obj")});

  // Into a folder that does not exist: an error, nothing chosen.
  ui.browser.open("Save model", FileBrowserMode::Save, {kModels}, tree.root);
  ui.frames(3);
  ui.type("nowhere/m");
  ui.press(Key::Enter);
  CHECK(ui.results.size() == 1);
  CHECK(ui.browser.errorLine() == "No folder " + join(tree.root, "nowhere"));
  // An empty name is an error, not a choice.
  ui.browser.open("Save model", FileBrowserMode::Save, {kModels}, tree.root);
  ui.frames(3);
  ui.press(Key::Enter);
  CHECK(ui.results.size() == 1);
  CHECK(ui.browser.errorLine() == "Type a file name");
  CHECK(ui.browser.isOpen());
}

TEST_CASE("file browser: Escape closes without a result", "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, tree.root);
  ui.frames(3);
  ui.type("A.obj");
  ui.press(Key::Escape);
  CHECK_FALSE(ui.browser.isOpen());
  ui.frames(3);
  CHECK(ui.results.empty());
  CHECK_FALSE(ui.anyPopupOpen());

  // close() from outside takes the modal away on the next frame too.
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, tree.root);
  ui.frames(3);
  CHECK(ui.anyPopupOpen());
  ui.browser.close();
  ui.frames(1);
  CHECK_FALSE(ui.anyPopupOpen());
  CHECK(ui.results.empty());
}

TEST_CASE("file browser: clicks enter folders, pick files, a double-click confirms",
          "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {kModels}, tree.root);
  ui.frames(3);
  // Rows are laid out top-down in listing order: folders first.
  const auto alpha = ui.browser.entryPosition("alpha");
  const auto beta = ui.browser.entryPosition("Beta");
  const auto a = ui.browser.entryPosition("A.obj");
  REQUIRE(alpha);
  REQUIRE(beta);
  REQUIRE(a);
  CHECK(alpha->second < beta->second);
  CHECK(beta->second < a->second);
  CHECK_FALSE(ui.browser.entryPosition("notes.txt"));  // filtered out

  ui.click("b.OBJ");
  CHECK(ui.browser.typedPath() == "b.OBJ");
  CHECK(ui.results.empty());
  ui.click("alpha");
  CHECK(ui.browser.folder() == join(tree.root, "alpha"));
  CHECK(ui.results.empty());
  ui.click("inner.obj", 2);
  CHECK(ui.results == std::vector<std::string>{join(tree.root, "alpha/inner.obj")});
  CHECK_FALSE(ui.browser.isOpen());
}

TEST_CASE("file browser: a start folder that cannot be read falls back to its parent",
          "[ui][file-browser]") {
  Tree tree;
  Ui ui;
  ui.browser.open("Open model", FileBrowserMode::Open, {}, join(tree.root, "gone/deeper"));
  CHECK(ui.browser.folder() == tree.root);
  // No filters given: all files.
  CHECK(ui.browser.listing().files == std::vector<std::string>{"A.obj", "b.OBJ", "notes.txt"});
  CHECK(ui.browser.listing().folders == std::vector<std::string>{"alpha", "Beta"});
  ui.frames(2);
  CHECK(ui.browser.errorLine().empty());
}
