// The editor's modal file browser (Dear ImGui): folder listing, typed-path rules and the window.
#include "ui/file_browser.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/util/errors.h"

namespace gc {
namespace {

namespace fs = std::filesystem;

const ImVec4 kErrorColour(1.0f, 0.35f, 0.3f, 1.0f);
const ImVec4 kFolderColour(0.95f, 0.8f, 0.45f, 1.0f);

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// ".obj" for "obj", ".obj", "*.obj"; "" for "", "*", "*.*".
std::string normalisedExtension(const std::string& ext) {
  std::string e = ext;
  if (!e.empty() && e.front() == '*') e.erase(0, 1);
  if (e.empty() || e == ".*") return "";
  if (e.front() != '.') e.insert(0, 1, '.');
  return e;
}

bool lessCaseInsensitive(const std::string& a, const std::string& b) {
  const std::string la = lower(a), lb = lower(b);
  return la != lb ? la < lb : a < b;
}

std::string parentOf(const std::string& folder) {
  const fs::path p(folder);
  return p.has_relative_path() ? p.parent_path().string() : folder;
}

std::string fileNameOf(const std::string& path) {
  return fs::path(path).filename().string();
}

bool keyPressed(ImGuiKey key) {
  const int index = ImGui::GetKeyIndex(key);
  return index >= 0 && ImGui::IsKeyPressed(index, false);
}

const FileFilter& allFiles() {
  static const FileFilter filter{"All files", {}};
  return filter;
}

}  // namespace

bool matchesFilter(const std::string& name, const FileFilter& filter) {
  bool any = false;
  const std::string lname = lower(name);
  for (const std::string& raw : filter.extensions) {
    const std::string ext = lower(normalisedExtension(raw));
    if (ext.empty()) return true;  // "*" or "*.*" among the extensions
    any = true;
    if (lname.size() > ext.size() && lname.compare(lname.size() - ext.size(), ext.size(), ext) == 0)
      return true;
  }
  return !any;
}

FolderListing listFolder(const std::string& folder, const FileFilter& filter) {
  FolderListing out;
  if (folder.empty()) {
    out.error = "No folder given";
    return out;
  }
  std::error_code ec;
  const fs::file_status status = fs::status(folder, ec);
  if (!fs::exists(status)) {
    out.error = "No folder " + folder;
    return out;
  }
  if (ec) {
    out.error = "Cannot read folder " + folder + ": " + ec.message();
    return out;
  }
  if (!fs::is_directory(status)) {
    out.error = folder + " is not a folder";
    return out;
  }
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    std::error_code entryError;
    if (it->is_directory(entryError)) {
      out.folders.push_back(name);
    } else if (it->is_regular_file(entryError) && matchesFilter(name, filter)) {
      out.files.push_back(name);
    }
  }
  if (ec) {
    out = FolderListing{};
    out.error = "Cannot read folder " + folder + ": " + ec.message();
    return out;
  }
  std::sort(out.folders.begin(), out.folders.end(), lessCaseInsensitive);
  std::sort(out.files.begin(), out.files.end(), lessCaseInsensitive);
  return out;
}

std::string resolveTypedPath(const std::string& folder, const std::string& typed) {
  const std::string t = trim(typed);
  fs::path p;
  if (t == "~" || t.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    if (home == nullptr || *home == '\0')
      throw InvalidInput("cannot expand \"~\" in \"" + t + "\": HOME is not set");
    p = fs::path(home) / t.substr(t.size() > 1 ? 2 : 1);
  } else {
    p = t;
  }
  if (p.is_relative()) {
    fs::path base = folder;
    if (base.is_relative()) {
      std::error_code ec;
      const fs::path cwd = fs::current_path(ec);
      if (ec) throw IoError("cannot find the current folder: " + ec.message());
      base = cwd / base;
    }
    p = base / p;
  }
  std::string s = p.lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

std::string withDefaultExtension(const std::string& path, const FileFilter& filter) {
  if (path.empty()) throw InvalidInput("no file name given");
  if (path.back() == '/') throw InvalidInput("no file name in \"" + path + "\"");
  if (matchesFilter(fileNameOf(path), filter)) return path;
  std::string ext;
  for (const std::string& raw : filter.extensions)
    if (!(ext = normalisedExtension(raw)).empty()) break;
  if (ext.empty()) return path;
  return path.back() == '.' ? path + ext.substr(1) : path + ext;
}

void FileBrowser::open(const std::string& title, FileBrowserMode mode,
                       std::vector<FileFilter> filters, const std::string& startFolder,
                       const std::string& defaultName) {
  title_ = title;
  mode_ = mode;
  filters_ = std::move(filters);
  if (filters_.empty()) filters_.push_back(allFiles());
  filterIndex_ = 0;

  std::error_code ec;
  std::string start = fs::current_path(ec).string();
  try {
    if (!startFolder.empty()) start = resolveTypedPath(start, startFolder);
  } catch (const Error&) {
    // "~" without HOME: start from the current folder.
  }
  while (!listFolder(start, currentFilter()).error.empty() && parentOf(start) != start)
    start = parentOf(start);
  folder_ = start;
  relist();

  typed_ = defaultName;
  selected_.clear();
  error_.clear();
  replacePath_.clear();
  openReplace_ = false;
  focusField_ = true;
  placeWindow_ = true;
  scrollToTop_ = true;
  openedFrame_ = -1;
  rows_.clear();
  ++session_;
  open_ = true;
}

bool FileBrowser::isOpen() const {
  return open_;
}

void FileBrowser::close() {
  open_ = false;
  replacePath_.clear();
  openReplace_ = false;
}

const std::string& FileBrowser::folder() const {
  return folder_;
}

const std::string& FileBrowser::errorLine() const {
  return error_.empty() ? listing_.error : error_;
}

std::optional<std::pair<float, float>> FileBrowser::entryPosition(const std::string& name) const {
  for (const EntryRow& row : rows_)
    if (row.name == name) return std::make_pair(row.x, row.y);
  return std::nullopt;
}

const FileFilter& FileBrowser::currentFilter() const {
  return filterIndex_ < filters_.size() ? filters_[filterIndex_] : allFiles();
}

void FileBrowser::relist() {
  listing_ = listFolder(folder_, currentFilter());
}

void FileBrowser::enterFolder(const std::string& path) {
  FolderListing listing = listFolder(path, currentFilter());
  if (!listing.error.empty()) {
    error_ = listing.error;
    return;
  }
  folder_ = path;
  listing_ = std::move(listing);
  error_.clear();
  selected_.clear();
  scrollToTop_ = true;
}

std::optional<std::string> FileBrowser::confirmTyped() {
  focusField_ = true;  // Enter leaves the field; whatever happens next, typing goes back there
  const std::string typed = trim(typed_);
  if (typed.empty()) {
    error_ = mode_ == FileBrowserMode::Save ? "Type a file name" : "Choose a file";
    return std::nullopt;
  }
  std::string path;
  try {
    path = resolveTypedPath(folder_, typed);
  } catch (const Error& e) {
    error_ = e.what();
    return std::nullopt;
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    enterFolder(path);
    if (error_.empty()) typed_.clear();
    return std::nullopt;
  }
  if (typed.back() == '/') {
    error_ = "No folder " + path;
    return std::nullopt;
  }
  if (mode_ == FileBrowserMode::Open) {
    if (!fs::exists(path, ec)) {
      error_ = "No file " + path;
      return std::nullopt;
    }
    if (!fs::is_regular_file(path, ec)) {
      error_ = path + " is not a regular file";
      return std::nullopt;
    }
    return path;
  }
  path = withDefaultExtension(path, currentFilter());
  const std::string parent = parentOf(path);
  if (!fs::is_directory(parent, ec)) {
    error_ = "No folder " + parent;
    return std::nullopt;
  }
  if (fs::is_directory(path, ec)) {
    error_ = path + " is a folder";
    return std::nullopt;
  }
  if (fs::exists(path, ec)) {
    replacePath_ = path;
    openReplace_ = true;
    return std::nullopt;
  }
  return path;
}

std::optional<std::string> FileBrowser::drawReplaceQuestion() {
  const char* id = "Replace file?###gc_file_browser_replace";
  if (openReplace_) {
    ImGui::OpenPopup(id);
    openReplace_ = false;
    replaceAskedFrame_ = ImGui::GetFrameCount();
  }
  if (replacePath_.empty()) return std::nullopt;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(
          id, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    replacePath_.clear();  // closed behind our back
    return std::nullopt;
  }
  std::optional<std::string> result;
  ImGui::Text("Replace %s?", fileNameOf(replacePath_).c_str());
  ImGui::TextDisabled("A file with that name already exists in %s.",
                      parentOf(replacePath_).c_str());
  ImGui::Spacing();
  const float width = ImGui::CalcTextSize("Yes").x * 3.0f + ImGui::GetStyle().FramePadding.x * 2;
  bool yes = ImGui::Button("Yes", ImVec2(width, 0));
  ImGui::SetItemDefaultFocus();
  ImGui::SameLine();
  bool no = ImGui::Button("No", ImVec2(width, 0));
  // The key that asked the question must not answer it.
  if (ImGui::GetFrameCount() > replaceAskedFrame_) {
    if (keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)) yes = true;
    if (keyPressed(ImGuiKey_Escape)) no = true;
  }
  if (yes) {
    result = replacePath_;
    replacePath_.clear();
    ImGui::CloseCurrentPopup();
  } else if (no) {
    replacePath_.clear();
    focusField_ = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return result;
}

std::optional<std::string> FileBrowser::draw() {
  // "###" keeps the ImGui id fixed while the title changes; one id per browser object.
  const std::string id =
      title_ + "###gc_file_browser_" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
  if (!open_) {
    if (popupShown_ && ImGui::BeginPopupModal(id.c_str())) {
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    popupShown_ = false;
    return std::nullopt;
  }

  const ImGuiIO& io = ImGui::GetIO();
  const ImGuiStyle& style = ImGui::GetStyle();
  if (!ImGui::IsPopupOpen(id.c_str())) ImGui::OpenPopup(id.c_str());
  if (placeWindow_) {
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x * 0.6f, io.DisplaySize.y * 0.7f),
                             ImGuiCond_Always);
    placeWindow_ = false;
  }
  bool keepOpen = true;
  if (!ImGui::BeginPopupModal(id.c_str(), &keepOpen, ImGuiWindowFlags_NoSavedSettings)) {
    // Closed by its title bar button (or by someone closing every popup).
    close();
    popupShown_ = false;
    return std::nullopt;
  }
  popupShown_ = true;
  ImGui::PushID(session_);  // an open() while open starts with fresh widgets (the field's text)
  if (openedFrame_ < 0) openedFrame_ = ImGui::GetFrameCount();
  // Keys are not for the window on the frame it appears, nor while a popup above it is open.
  const bool keysLive = ImGui::GetFrameCount() > openedFrame_ &&
                        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) && !askingReplace();
  const bool itemActiveAtStart = ImGui::IsAnyItemActive();

  bool confirm = false, cancel = false, goUp = false, doubleClicked = false;
  std::string folderClicked, fileClicked;
  int filterChosen = -1;

  // The current folder and Up.
  const std::string parent = parentOf(folder_);
  ImGui::BeginDisabled(parent == folder_);
  goUp = ImGui::Button("Up");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(folder_.c_str());

  // The entries: folders (trailing '/', tinted) then files.
  const float footerHeight =
      ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetTextLineHeightWithSpacing();
  rows_.clear();
  if (ImGui::BeginChild("entries", ImVec2(0.0f, -footerHeight), true)) {
    if (scrollToTop_) {
      ImGui::SetScrollY(0.0f);
      scrollToTop_ = false;
    }
    const int folderCount = static_cast<int>(listing_.folders.size());
    const int total = folderCount + static_cast<int>(listing_.files.size());
    if (total == 0)
      ImGui::TextDisabled("%s",
                          listing_.error.empty() ? "(no matching files)" : "(cannot read folder)");
    ImGuiListClipper clipper;
    clipper.Begin(total);
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const bool isFolder = i < folderCount;
        const std::string& name = isFolder ? listing_.folders[i] : listing_.files[i - folderCount];
        if (isFolder) ImGui::PushStyleColor(ImGuiCol_Text, kFolderColour);
        const std::string label = isFolder ? name + "/" : name;
        const bool pressed = ImGui::Selectable(
            label.c_str(), !isFolder && name == selected_,
            ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick);
        if (isFolder) ImGui::PopStyleColor();
        if (ImGui::IsItemVisible()) {
          const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
          rows_.push_back({name, 0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)});
        }
        if (!pressed) continue;
        if (isFolder) {
          folderClicked = name;
        } else {
          fileClicked = name;
          doubleClicked = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
        }
      }
    }
  }
  ImGui::EndChild();

  // The path field, the filter, OK and Cancel.
  const float labelWidth = std::max(ImGui::CalcTextSize("Name").x, ImGui::CalcTextSize("Type").x) +
                           style.ItemSpacing.x * 2.0f;
  const float buttonWidth =
      std::max(ImGui::CalcTextSize("Cancel").x + style.FramePadding.x * 4.0f, 80.0f);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Name");
  ImGui::SameLine(labelWidth);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (focusField_ && !askingReplace()) {
    ImGui::SetKeyboardFocusHere();
    focusField_ = false;
  }
  if (ImGui::InputText("##path", &typed_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
    confirm = true;
  if (ImGui::IsItemEdited()) error_.clear();

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Type");
  ImGui::SameLine(labelWidth);
  ImGui::SetNextItemWidth(std::max(
      ImGui::GetContentRegionAvail().x - 2.0f * (buttonWidth + style.ItemSpacing.x), 80.0f));
  if (ImGui::BeginCombo("##filter", currentFilter().label.c_str())) {
    for (std::size_t i = 0; i < filters_.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable(filters_[i].label.c_str(), i == filterIndex_))
        filterChosen = static_cast<int>(i);
      if (i == filterIndex_) ImGui::SetItemDefaultFocus();
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("OK", ImVec2(buttonWidth, 0.0f))) confirm = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(buttonWidth, 0.0f))) cancel = true;

  if (!errorLine().empty()) ImGui::TextColored(kErrorColour, "%s", errorLine().c_str());

  if (keysLive) {
    if (keyPressed(ImGuiKey_Escape))
      cancel = true;
    else if ((keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)) && !itemActiveAtStart)
      confirm = true;  // Enter with the field not focused (e.g. after clicking the list)
  }

  // Act on what happened this frame.
  std::optional<std::string> result;
  if (!cancel) {
    if (!folderClicked.empty()) {
      enterFolder((fs::path(folder_) / folderClicked).lexically_normal().string());
      focusField_ = true;
    } else if (goUp) {
      enterFolder(parent);
      focusField_ = true;
    } else if (filterChosen >= 0) {
      const FileFilter& before = currentFilter();
      const FileFilter& after = filters_[static_cast<std::size_t>(filterChosen)];
      // Save: a name with the old filter's extension takes the new one's.
      if (mode_ == FileBrowserMode::Save && !before.extensions.empty() &&
          !after.extensions.empty()) {
        for (const std::string& raw : before.extensions) {
          const std::string ext = normalisedExtension(raw);
          if (!ext.empty() && matchesFilter(typed_, FileFilter{"", {ext}})) {
            typed_ = typed_.substr(0, typed_.size() - ext.size()) +
                     normalisedExtension(after.extensions.front());
            break;
          }
        }
      }
      filterIndex_ = static_cast<std::size_t>(filterChosen);
      relist();
    } else if (!fileClicked.empty()) {
      typed_ = fileClicked;
      selected_ = fileClicked;
      error_.clear();
      if (doubleClicked)
        confirm = true;
      else
        focusField_ = true;
    }
    if (confirm) result = confirmTyped();
  }
  if (auto answer = drawReplaceQuestion()) result = answer;

  if (result || cancel) {
    ImGui::CloseCurrentPopup();
    close();
    popupShown_ = false;
  }
  ImGui::PopID();
  ImGui::EndPopup();
  return result;
}

}  // namespace gc
