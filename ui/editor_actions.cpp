// The editor's menu commands: one list that the main menu, the keyboard shortcuts and input
// scripts (`menu "File/Save scene as" PATH`) all run through.
#include <imgui.h>

#include <filesystem>
#include <optional>

#include "core/scene/demo_scenes.h"
#include "core/util/errors.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"
#include "ui/key_names.h"

namespace gc {

namespace fs = std::filesystem;

namespace {

const FileFilter kScenes{"Scenes (*.json)", {".json"}};
const FileFilter kModels{"Models (*.obj *.gltf *.glb)", {".obj", ".gltf", ".glb"}};
const FileFilter kImages{"Images (*.png *.jpg *.jpeg)", {".png", ".jpg", ".jpeg"}};
const FileFilter kCages{"Cages (*.obj *.cage2 *.gltf *.glb)", {".obj", ".cage2", ".gltf", ".glb"}};
const FileFilter kOpenable{"Scenes, models, images, cages",
                           {".json", ".obj", ".gltf", ".glb", ".png", ".jpg", ".jpeg", ".cage2"}};
const FileFilter kAll{"All files", {}};
const FileFilter kObj{"Wavefront OBJ (*.obj)", {".obj"}};
const FileFilter kGltf{"glTF (*.gltf *.glb)", {".gltf", ".glb"}};
const FileFilter kPng{"PNG images (*.png)", {".png"}};
const FileFilter kCage2{"2D cages (*.cage2)", {".cage2"}};

std::string absolute(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

}  // namespace

void Editor::buildActions() {
  // One line per menu item, so that the table reads as the menu does.
  // clang-format off
  auto add = [this](EditorAction a) { actions_.push_back(std::move(a)); };
  auto has2dCage = [this] { return doc_.scene().dim == 2; };
  auto hasCage = [this] { return sceneHasCage(doc_.scene()); };
  auto flag = [this](bool DisplayOptions::*member) {
    return std::make_pair(std::function<bool()>([this, member] { return doc_.scene().display.*member; }),
                          [this, member](const std::string&) {
                            doc_.scene().display.*member = !(doc_.scene().display.*member);
                            doc_.markDirty();
                          });
  };

  // File
  add({"File/New 2D scene from image", "", true, FileBrowserMode::Open, {kImages, kAll}, false, nullptr,
       nullptr, [this](const std::string& p) { newImageScene(absolute(p)); }});
  add({"File/New 2D scene from checkerboard", "", false, {}, {}, false, nullptr, nullptr,
       [this](const std::string& p) {
         if (p.empty()) checkerDialog_ = true;
         else newImageScene("checkerboard:" + p);
       }});
  add({"File/New 3D scene from mesh", "", true, FileBrowserMode::Open, {kModels, kAll}, false, nullptr,
       nullptr, [this](const std::string& p) { newMeshScene(absolute(p)); }});
  add({"File/Open", "Ctrl+O", true, FileBrowserMode::Open, {kOpenable, kScenes, kModels, kImages, kCages, kAll},
       true, nullptr, nullptr, [this](const std::string& p) { openPath(absolute(p)); }});
  add({"File/Open model", "", true, FileBrowserMode::Open, {kModels, kImages, kAll}, false, nullptr, nullptr,
       [this](const std::string& p) {
         const std::string a = absolute(p);
         if (fileRoleOf(a) == FileRole::Picture) newImageScene(a);
         else newMeshScene(a);
       }});
  add({"File/Open image", "", true, FileBrowserMode::Open, {kImages, kAll}, false, nullptr, nullptr,
       [this](const std::string& p) { newImageScene(absolute(p)); }});
  add({"File/Open cage", "", true, FileBrowserMode::Open, {kCages, kAll}, false, nullptr, nullptr,
       [this](const std::string& p) { loadCageFile(absolute(p)); }});
  add({"File/Open scene", "", true, FileBrowserMode::Open, {kScenes, kAll}, false, nullptr, nullptr,
       [this](const std::string& p) { openPath(absolute(p)); }});
  for (const std::string& name : demoSceneNames())
    add({"File/Open demo/" + name, "", false, {}, {}, false, nullptr, nullptr,
         [this, name](const std::string&) { openPath("demo:" + name); }});
  add({"File/Save scene", "Ctrl+S", false, FileBrowserMode::Save, {kScenes}, true, hasCage, nullptr,
       [this](const std::string& p) {
         if (!p.empty()) saveTo(withDefaultExtension(absolute(p), kScenes));
         else if (!doc_.path().empty()) saveTo(doc_.path());
         else runMenuItem("File/Save scene as", "");
       }});
  add({"File/Save scene as", "Ctrl+Shift+S", true, FileBrowserMode::Save, {kScenes}, false, hasCage, nullptr,
       [this](const std::string& p) { saveTo(withDefaultExtension(absolute(p), kScenes)); }});
  add({"File/Export deformed model as OBJ", "", true, FileBrowserMode::Save, {kObj}, true, nullptr, nullptr,
       [this](const std::string& p) { exportModel(withDefaultExtension(absolute(p), kObj)); }});
  add({"File/Export deformed model as glTF", "", true, FileBrowserMode::Save, {kGltf}, false, nullptr,
       nullptr, [this](const std::string& p) { exportModel(withDefaultExtension(absolute(p), kGltf)); }});
  add({"File/Export deformed model", "", true, FileBrowserMode::Save, {kModels}, false, nullptr, nullptr,
       [this](const std::string& p) { exportModel(withDefaultExtension(absolute(p), kModels)); }});
  add({"File/Export cage", "", true, FileBrowserMode::Save, {kObj, kCage2}, false, hasCage, nullptr,
       [this](const std::string& p) {
         exportCage(withDefaultExtension(absolute(p), doc_.scene().dim == 2 ? kCage2 : kObj));
       }});
  add({"File/Save screenshot", "F12", true, FileBrowserMode::Save, {kPng}, false, nullptr, nullptr,
       [this](const std::string& p) {
         // Of the next frame without the menu or the file browser over the scene.
         pendingScreenshot_ = withDefaultExtension(absolute(p), kPng);
       }});
  add({"File/Recover autosave", "", false, {}, {}, true, [this] { return doc_.recovery().has_value(); }, nullptr,
       [this](const std::string&) { guardUnsaved("recover the autosave", [this] { recoverFromAutosave(); }); }});
  add({"File/Discard autosave", "", false, {}, {}, false, [this] { return doc_.recovery().has_value(); }, nullptr,
       [this](const std::string&) {
         if (discardRecoveryFile()) log_.info("the autosave was discarded");
       }});
  add({"File/Quit", "Ctrl+Q", false, {}, {}, true, nullptr, nullptr,
       [this](const std::string&) { requestQuit(); }});

  // Edit
  add({"Edit/Undo", "Ctrl+Z", false, {}, {}, false, [this] { return doc_.canUndo(); },
       nullptr, [this](const std::string&) { undo(); }});
  add({"Edit/Redo", "Ctrl+Shift+Z", false, {}, {}, false, [this] { return doc_.canRedo(); },
       nullptr, [this](const std::string&) { redo(); }});
  add({"Edit/Select all", "A", false, {}, {}, true, hasCage, nullptr,
       [this](const std::string&) { selection_.selectAll(editedVertexCount()); }});
  add({"Edit/Select none", "Alt+A", false, {}, {}, false, nullptr, nullptr,
       [this](const std::string&) { selection_.clear(); }});
  add({"Edit/Delete vertices", "X", false, {}, {}, true, hasCage, nullptr,
       [this](const std::string&) { deleteSelected(); }});
  add({"Edit/Reset cage", "", false, {}, {}, false, hasCage, nullptr,
       [this](const std::string&) { resetCage(); }});

  // Cage
  add({"Cage/Select and move", "", false, {}, {}, false, nullptr, [this] { return tool_ == Tool::Select; },
       [this](const std::string&) { tool_ = Tool::Select; }});
  add({"Cage/Draw loop", "P", false, {}, {}, false, has2dCage, [this] { return tool_ == Tool::DrawLoop; },
       [this](const std::string&) {
         tool_ = Tool::DrawLoop;
         log_.info(sceneHasCage(doc_.scene()) ? "click a loop inside the cage to add a hole, outside for an island"
                                        : "click the cage's vertices; click the first one to close");
       }});
  add({"Cage/Insert vertex", "I", false, {}, {}, false, has2dCage,
       [this] { return tool_ == Tool::InsertVertex; },
       [this](const std::string&) { tool_ = Tool::InsertVertex; }});
  add({"Cage/Mark exit faces", "E", false, {}, {}, false, hasCage, [this] { return tool_ == Tool::ExitFaces; },
       [this](const std::string&) { tool_ = tool_ == Tool::ExitFaces ? Tool::Select : Tool::ExitFaces; }});
  add({"Cage/Edit rest cage", "TAB", false, {}, {}, true, hasCage, [this] { return mode_ == EditMode::Rest; },
       [this](const std::string&) { setMode(mode_ == EditMode::Rest ? EditMode::Deform : EditMode::Rest); }});
  add({"Cage/Generate box cage", "", false, {}, {}, true, [this] { return doc_.scene().dim == 3; }, nullptr,
       [this](const std::string& p) {
         if (p.empty()) {
           boxCageDialog_ = true;
           return;
         }
         int a = 0, b = 0, c = 0;
         double margin = 0.05;
         const int n = std::sscanf(p.c_str(), "%dx%dx%d %lf", &a, &b, &c, &margin);
         if (n < 3) throw InvalidInput("Generate box cage takes \"NXxNYxNZ [MARGIN]\", e.g. \"2x2x2 0.05\"");
         generateBoxCage({a, b, c}, margin);
       }});
  add({"Cage/Generate cage", "", false, {}, {}, false,
       [this] {
         return !generatingCage() && !doc_.scene().model.positions.empty() &&
                (doc_.scene().dim == 3 || doc_.scene().model.texture);
       },
       nullptr,
       [this](const std::string& p) {
         if (p.empty()) {
           cageDialog_ = true;
           return;
         }
         int vertices = 0;
         double offset = 0.0;
         if (std::sscanf(p.c_str(), "%d %lf", &vertices, &offset) < 1)
           throw InvalidInput("Generate cage takes \"VERTICES [OFFSET]\", e.g. \"150\" or \"150 0.02\"");
         startCageGeneration(vertices, offset);
       }});
  add({"Cage/Cancel cage generation", "", false, {}, {}, false, [this] { return generatingCage(); }, nullptr,
       [this](const std::string&) { cancelCageGeneration(); }});
  // 3D topology edits of the selection: two vertices of an edge, three of a face, one vertex.
  const auto has3dCage = [this] { return doc_.scene().dim == 3 && sceneHasCage(doc_.scene()); };
  add({"Cage/Split edge", "", false, {}, {}, true, has3dCage, nullptr,
       [this](const std::string&) { editCage3(Cage3Op::SplitEdge); }});
  add({"Cage/Split face", "", false, {}, {}, false, has3dCage, nullptr,
       [this](const std::string&) { editCage3(Cage3Op::SplitFace); }});
  add({"Cage/Collapse edge", "", false, {}, {}, false, has3dCage, nullptr,
       [this](const std::string&) { editCage3(Cage3Op::CollapseEdge); }});
  add({"Cage/Delete vertex", "", false, {}, {}, false, has3dCage, nullptr,
       [this](const std::string&) { editCage3(Cage3Op::DeleteVertex); }});
  add({"Cage/Flip edge", "", false, {}, {}, false, has3dCage, nullptr,
       [this](const std::string&) { editCage3(Cage3Op::FlipEdge); }});
  add({"Cage/Flip cage vertically", "", false, {}, {}, false, has2dCage, nullptr,
       [this](const std::string&) { flipCageVertically(); }});
  const auto pictureWithCage = [this] {
    return doc_.scene().dim == 2 && doc_.scene().model.texture && sceneHasCage(doc_.scene());
  };
  add({"Cage/Fit cage to picture", "", false, {}, {}, false, pictureWithCage, nullptr,
       [this](const std::string&) { fitCageToPicture(); }});
  add({"Cage/Fit picture to cage", "", false, {}, {}, false, pictureWithCage, nullptr,
       [this](const std::string&) { fitPictureToCage(); }});
  add({"Cage/Open cage", "", true, FileBrowserMode::Open, {kCages, kAll}, false, nullptr, nullptr,
       [this](const std::string& p) { loadCageFile(absolute(p)); }});
  add({"Cage/Bind now", "", false, {}, {}, true, hasCage, nullptr,
       [this](const std::string&) { updateBinds(true); }});
  add({"Cage/Cancel bind", "", false, {}, {}, false, [this] { return binding(); }, nullptr,
       [this](const std::string&) {
         cancelBinds();
         log_.info("binding cancelled; the previous binding is kept (Cage > Bind now binds again)");
       }});

  // View
  // One item per registered method (keys 1, 2, then 4-9), the compared set (3) and its choice.
  const std::vector<MethodInfo>& methods = deformationMethods();
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const std::string name = methods[k].name;
    const std::string key = k < 2 ? std::to_string(k + 1) : k < 8 ? std::to_string(k + 2) : "";
    add({"View/" + methods[k].shortLabel, key, false, {}, {}, false,
         [this, name] { return methodFitsScene(name); },
         [this, name] { return doc_.scene().view == std::vector<std::string>{name}; },
         [this, name](const std::string&) { showMethods({name}); }});
  }
  add({"View/Side by side", "3", false, {}, {}, false, nullptr,
       [this] { return doc_.scene().view.size() > 1; },
       [this](const std::string&) { showMethods(comparedMethods()); }});
  for (const MethodInfo& m : methods) {
    const std::string name = m.name;
    add({"View/Compare/" + m.shortLabel, "", false, {}, {}, false,
         [this, name] { return methodFitsScene(name); },
         [this, name] { return inComparedSet(name); },
         [this, name](const std::string&) { toggleCompared(name); }});
  }
  {
    auto [checked, run] = flag(&DisplayOptions::showCage);
    add({"View/Cage", "C", false, {}, {}, true, nullptr, checked, run});
  }
  {
    auto [checked, run] = flag(&DisplayOptions::showRestCage);
    add({"View/Rest-cage ghost", "", false, {}, {}, false, nullptr, checked, run});
  }
  add({"View/Cage intersections", "", false, {}, {}, false, nullptr, [this] { return showIntersections_; },
       [this](const std::string&) { showIntersections_ = !showIntersections_; }});
  {
    auto [checked, run] = flag(&DisplayOptions::wireframe);
    add({"View/Wireframe", "W", false, {}, {}, false, nullptr, checked, run});
  }
  {
    auto [checked, run] = flag(&DisplayOptions::distortion);
    add({"View/Distortion colours", "D", false, {}, {}, false, nullptr, checked, run});
  }
  {
    auto [checked, run] = flag(&DisplayOptions::histogram);
    add({"View/Histogram", "H", false, {}, {}, false, nullptr, checked, run});
  }
  add({"View/Frame model", "F", false, {}, {}, true, nullptr, nullptr,
       [this](const std::string&) { frameModel(); }});
  add({"View/Log", "", false, {}, {}, false, nullptr, [this] { return showLog_; },
       [this](const std::string&) { showLog_ = !showLog_; }});

  // Help
  add({"Help/Keys and mouse", "F1", false, {}, {}, false, nullptr, [this] { return showHelp_; },
       [this](const std::string&) { showHelp_ = !showHelp_; }});
  // clang-format on
}

namespace {

/// A menu path as scripts may write it: any case, "colors" for "colours", with or without the
/// articles a / an / the and a trailing "...".
std::string normalisedItem(const std::string& item) {
  std::string lower;
  for (char c : item) lower += char(std::tolower(static_cast<unsigned char>(c)));
  std::string out, word;
  auto flush = [&] {
    if (word.size() >= 3 && word.compare(word.size() - 3, 3, "...") == 0)
      word.resize(word.size() - 3);
    if (word == "colors") word = "colours";
    if (!word.empty() && word != "a" && word != "an" && word != "the") {
      if (!out.empty() && out.back() != '/') out += ' ';
      out += word;
    }
    word.clear();
  };
  for (char c : lower) {
    if (c == ' ' || c == '\t') {
      flush();
    } else if (c == '/') {
      flush();
      out += '/';
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

}  // namespace

const EditorAction* Editor::findAction(const std::string& item) const {
  for (const auto& a : actions_)
    if (a.item == item) return &a;
  const std::string wanted = normalisedItem(item);
  for (const auto& a : actions_)
    if (normalisedItem(a.item) == wanted) return &a;
  return nullptr;
}

void Editor::runAction(const EditorAction& action, const std::string& path) {
  try {
    if (action.takesPath && path.empty()) {
      const std::string name = action.item.substr(action.item.rfind('/') + 1);
      std::string defaultName;
      if (action.browseMode == FileBrowserMode::Save) {
        const std::string stem = doc_.fileStem();
        const FileFilter& f = action.filters.front();
        defaultName = stem + (f.extensions.empty() ? "" : f.extensions.front());
      }
      auto run = action.run;
      askForPath(name, action.browseMode, action.filters, defaultName,
                 [run](const std::string& p) { run(p); });
      return;
    }
    action.run(path);
  } catch (const std::exception& e) {
    reportError(action.item, e);
  }
}

void Editor::openRecent(std::size_t index) {
  if (index >= recent_.paths().size())
    throw InvalidInput("no recent file " + std::to_string(index + 1) + " (the list has " +
                       std::to_string(recent_.paths().size()) + ")");
  const std::string path = recent_.paths()[index];  // a copy: opening reorders the list
  openPath(path);
}

void Editor::runMenuItem(const std::string& item, const std::string& path) {
  // The Recent submenu lists files, not actions: "File/Recent/N" is its N-th (1: the newest).
  const std::string normal = normalisedItem(item);
  const std::string recent = "file/recent/";
  if (normal.rfind(recent, 0) == 0) {
    const std::string n = normal.substr(recent.size());
    if (n.empty() || n.size() > 3 || n.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(n) < 1)
      throw InvalidInput("'" + item + "': File/Recent/N takes N = 1 for the newest file");
    openRecent(std::size_t(std::stoi(n) - 1));
    return;
  }
  const EditorAction* action = findAction(item);
  if (!action) throw InvalidInput("no menu item '" + item + "'");
  if (action->enabled && !action->enabled())
    throw InvalidInput("the menu item '" + item + "' is disabled now");
  runAction(*action, path);
}

bool Editor::shortcut(const InputEvent& e) {
  std::string name;
  if (e.modifiers & kModCtrl) name += "Ctrl+";
  if (e.modifiers & kModShift) name += "Shift+";
  if (e.modifiers & kModAlt) name += "Alt+";
  name += keyName(e.key);
  if (name == "Ctrl+Y") name = "Ctrl+Shift+Z";
  if (name == "DELETE") name = "X";
  for (const auto& a : actions_) {
    if (a.shortcut != name) continue;
    if (a.enabled && !a.enabled()) return true;
    runAction(a, "");
    return true;
  }
  return false;
}

void Editor::askForPath(const std::string& title, FileBrowserMode mode,
                        std::vector<FileFilter> filters, const std::string& defaultName,
                        std::function<void(const std::string&)> then) {
  const std::string start = doc_.path().empty() ? fs::current_path().string()
                                                : fs::path(doc_.path()).parent_path().string();
  browser_.open(title, mode, std::move(filters), start, defaultName);
  browserThen_ = std::move(then);
}

void Editor::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  for (const char* top : {"File", "Edit", "Cage", "View", "Help"}) {
    if (!ImGui::BeginMenu(top)) continue;
    const std::string prefix = std::string(top) + "/";
    std::string openSub;
    bool subOpen = false;
    for (const auto& a : actions_) {
      if (a.item.rfind(prefix, 0) != 0) continue;
      std::string rest = a.item.substr(prefix.size());
      const auto slash = rest.find('/');
      const std::string sub = slash == std::string::npos ? "" : rest.substr(0, slash);
      if (sub != openSub) {
        if (subOpen) ImGui::EndMenu();
        subOpen = false;
        openSub = sub;
        if (!sub.empty()) subOpen = ImGui::BeginMenu(sub.c_str());
      }
      if (!sub.empty() && !subOpen) continue;
      if (a.separatorBefore && sub.empty()) ImGui::Separator();
      if (std::string(top) == "File" && a.item == "File/Save scene") {
        // Recent files, before saving.
        if (ImGui::BeginMenu("Recent", !recent_.paths().empty())) {
          // Opened after the loop: opening a file reorders the list being drawn.
          std::optional<std::size_t> chosen;
          for (std::size_t k = 0; k < recent_.paths().size(); ++k)
            if (ImGui::MenuItem(recent_.paths()[k].c_str())) chosen = k;
          ImGui::EndMenu();
          if (chosen) openRecent(*chosen);
        }
      }
      const std::string label =
          (sub.empty() ? rest : rest.substr(slash + 1)) + (a.takesPath ? "..." : "");
      const bool enabled = !a.enabled || a.enabled();
      const bool checked = a.checked && a.checked();
      if (ImGui::MenuItem(label.c_str(), a.shortcut.empty() ? nullptr : a.shortcut.c_str(), checked,
                          enabled))
        runAction(a, "");
    }
    if (subOpen) ImGui::EndMenu();
    // Escape closes the open menu with its submenus (the editor ignores keys while a menu is
    // open, so the same press does nothing else).
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::CloseCurrentPopup();
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace gc
