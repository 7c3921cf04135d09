// The editor's side column (its panels are in ui/panels/), the Stats and Log windows, the status
// bar, the prompts (unsaved changes, recovery) and the dialogs (box cage, checkerboard, help,
// files).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/cagegen/mesh_cage.h"
#include "core/deform/deformation_method.h"
#include "core/deform/distortion_scale.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"
#include "ui/number_text.h"
#include "ui/panels/panel.h"

namespace gc {

namespace {

/// A key press for the current window, ignored on the frame it appears (the key that opened it,
/// e.g. the Enter that confirmed a file, must not also answer it).
bool keyPressed(Key key) {
  return !ImGui::IsWindowAppearing() && ImGui::IsKeyPressed(int(key), false);
}

}  // namespace

std::string Editor::toolName() const {
  if (transform_) return transform_->describe();
  switch (tool_) {
    case Tool::Select:
      return "Select";
    case Tool::DrawLoop:
      return "Draw loop";
    case Tool::InsertVertex:
      return "Insert vertex";
    case Tool::ExitFaces:
      return "Exit faces";
  }
  return "";
}

void Editor::drawSidePanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float scale = options_.uiScale;
  const float menuH = ImGui::GetFrameHeight();
  const float statusH = ImGui::GetFrameHeight();
  const float width = std::min(340.0f * scale, io.DisplaySize.x * 0.45f);
  const float logH = showLog_ ? std::min(130.0f * scale, io.DisplaySize.y * 0.25f) : 0.0f;
  viewport_.x = 0;
  viewport_.y = int(menuH);
  viewport_.width = std::max(0, int(io.DisplaySize.x - width));
  viewport_.height = std::max(0, int(io.DisplaySize.y - menuH - statusH - logH));

  // The Stats window is apart from the others: its numbers change often, and only the window
  // whose drawing changed is drawn again (render/imgui_renderer.h).
  const float statsH = ImGui::GetTextLineHeightWithSpacing() * 5.0f + ImGui::GetFrameHeight() +
                       ImGui::GetStyle().WindowPadding.y * 2.0f;
  const float columnH = io.DisplaySize.y - menuH - statusH;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - width, menuH));
  ImGui::SetNextWindowSize(ImVec2(width, std::max(0.0f, columnH - statsH)));
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Panels", nullptr, fixed)) {
    for (const auto& panel : panels_)
      if (ImGui::CollapsingHeader(panel->title(), ImGuiTreeNodeFlags_DefaultOpen))
        panel->draw(*this);
  }
  ImGui::End();
  ImGui::SetNextWindowPos(
      ImVec2(io.DisplaySize.x - width, menuH + std::max(0.0f, columnH - statsH)));
  ImGui::SetNextWindowSize(ImVec2(width, std::min(statsH, columnH)));
  if (ImGui::Begin("Stats", nullptr, fixed & ~ImGuiWindowFlags_NoTitleBar)) drawStatsPanel();
  ImGui::End();
}

void Editor::drawStatsPanel() {
  const std::size_t faces =
      doc_.scene().dim == 2 ? doc_.scene().restCage2.numFaces() : doc_.scene().restCage3.numFaces();
  ImGui::Text("Model: %s vertices, %s triangles",
              formatCount(doc_.scene().model.positions.size()).c_str(),
              formatCount(doc_.scene().model.triangles.size()).c_str());
  ImGui::Text("Cage: %d vertices, %zu %s", editedVertexCount(), faces,
              doc_.scene().dim == 2 ? "edges" : "triangles");
  // What a shown method's kernel set up (harmonic: its interior mesh, factorisation, solves).
  for (const MethodSlot& s : session_.slots()) {
    if (!s.deformation || !DeformationSession::shown(doc_.scene(), s.method)) continue;
    const BindStats& stats = s.deformation->binding().bindStats();
    if (stats.setupFigures.empty()) continue;
    std::string line = methodInfo(s.method).shortLabel + ":";
    for (const auto& [name, value] : stats.setupFigures) {
      if (name.find("bytes") != std::string::npos)
        line += " " + formatFigure(std::round(value / 1048576.0)) + " MiB " +
                (name == "bytes" ? "in all" : name.substr(0, name.find(" bytes"))) + ",";
      else if (name.find("seconds") != std::string::npos)
        line += " " + name.substr(0, name.find(" seconds")) + " " +
                formatFigure(std::round(value * 1000.0) / 1000.0) + " s,";
      else
        line += " " + formatFigure(value) + " " + name + ",";
    }
    line.pop_back();
    ImGui::TextWrapped("%s", line.c_str());
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - shown_.at > std::chrono::milliseconds(500) || shown_.frame.total == 0.0) {
    std::vector<double> sorted = frameHistory_;
    std::sort(sorted.begin(), sorted.end());
    shown_.median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    shown_.worst = sorted.empty() ? 0.0 : sorted.back();
    shown_.frame = last_;
    shown_.at = now;
  }
  ImGui::Text("Frame %.1f ms (median %.1f, worst %.1f)", shown_.frame.total, shown_.median,
              shown_.worst);
  ImGui::Text("deform %.1f, draw %.1f, UI %.1f ms", shown_.frame.deform, shown_.frame.scene,
              shown_.frame.ui);
  ImGui::TextColored(kDimColour, "%s", options_.glRenderer.c_str());
}

void Editor::drawLogPanel() {
  if (!showLog_) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float statusH = ImGui::GetFrameHeight();
  const float y = float(viewport_.y + viewport_.height);
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(float(viewport_.width), io.DisplaySize.y - statusH - y));
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Log", nullptr, fixed)) {
    const auto& entries = log_.entries();
    // The last few hundred; the whole log is in entries().
    const std::size_t first = entries.size() > 300 ? entries.size() - 300 : 0;
    for (std::size_t i = first; i < entries.size(); ++i) {
      const LogEntry& e = entries[i];
      ImGui::TextColored(kDimColour, "%s", e.time.c_str());
      ImGui::SameLine();
      if (e.level == LogLevel::Error) ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
      if (e.level == LogLevel::Warning) ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
      ImGui::TextWrapped("%s", e.text.c_str());
      if (e.level != LogLevel::Info) ImGui::PopStyleColor();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 4.0f) ImGui::SetScrollHereY(1.0f);
  }
  ImGui::End();
}

void Editor::drawStatusBar() {
  const ImGuiIO& io = ImGui::GetIO();
  const float h = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, 3.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoScrollWithMouse |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("##status", nullptr, flags)) {
    ImGui::Text("%s | %s | %zu selected%s", toolName().c_str(),
                mode_ == EditMode::Rest ? "Rest cage" : "Deform", selection_.size(),
                doc_.dirty() ? " | unsaved" : "");
    if (tool_ == Tool::DrawLoop && !transform_) {
      ImGui::SameLine();
      ImGui::TextColored(
          kDimColour,
          "| %zu points: click the first to close, Enter closes, Backspace undoes a point",
          loopPoints_.size());
    }
    // The log's last line, but the command line's error stays here until its banner is
    // dismissed, over the routine lines logged after it (not over a newer warning or error).
    const bool pinned =
        !startupError_.title.empty() &&
        (log_.entries().size() <= startupError_.logged || log_.last().level == LogLevel::Info);
    const LogEntry& last =
        pinned ? LogEntry{LogLevel::Error, startupError_.message, ""} : log_.last();
    if (!last.text.empty()) {
      ImGui::SameLine();
      ImGui::TextUnformatted("|");
      ImGui::SameLine();
      const ImVec4 c = last.level == LogLevel::Error     ? kErrorColour
                       : last.level == LogLevel::Warning ? kWarningColour
                                                         : ImGui::GetStyleColorVec4(ImGuiCol_Text);
      ImGui::TextColored(c, "%s", last.text.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void Editor::drawPrompts() {
  if (prompt_ == Prompt::Unsaved) {
    if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      const std::string name = doc_.path().empty()
                                   ? doc_.scene().name
                                   : std::filesystem::path(doc_.path()).filename().string();
      ImGui::Text("Save the changes to %s before you %s?", name.c_str(), promptWhat_.c_str());
      ImGui::TextColored(kDimColour, "Enter: Save   D: Don't save   Escape: Cancel");
      ImGui::Spacing();
      const bool save = ImGui::Button("Save") || keyPressed(Key::Enter);
      ImGui::SameLine();
      const bool discard = ImGui::Button("Don't save") || keyPressed(Key::D);
      ImGui::SameLine();
      const bool cancel = ImGui::Button("Cancel") || keyPressed(Key::Escape);
      if (save || discard || cancel) {
        ImGui::CloseCurrentPopup();
        prompt_ = Prompt::None;
        std::function<void()> then = std::move(afterPrompt_);
        afterPrompt_ = nullptr;
        if (save) {
          if (!doc_.path().empty()) {
            if (saveTo(doc_.path())) then();
          } else if (!sceneHasCage(doc_.scene())) {
            log_.error("nothing to save yet: the scene has no cage; choose Don't save to go on");
          } else {
            askForPath("Save scene as", FileBrowserMode::Save, {{"Scenes (*.json)", {".json"}}},
                       doc_.fileStem() + ".json", [this, then](const std::string& p) {
                         if (saveTo(withDefaultExtension(p, {"Scenes (*.json)", {".json"}})))
                           then();
                       });
          }
        } else if (discard) {
          // The changes go only when `then` replaces the document (setScene): a file that fails
          // to open leaves them, their unsaved state and their autosave as they were.
          then();
        } else {
          log_.info("cancelled");
        }
      }
      ImGui::EndPopup();
    }
  }
}

float Editor::drawRecoveryBanner() {
  const float viewBottom = float(viewport_.y + viewport_.height);
  if (!doc_.recovery()) return viewBottom;
  const float scale = options_.uiScale;
  float top = viewBottom;
  // In the view's bottom-right corner: clear of the method labels along its top.
  ImGui::SetNextWindowPos(ImVec2(float(viewport_.x + viewport_.width) - 12.0f * scale,
                                 float(viewport_.y + viewport_.height) - 12.0f * scale),
                          ImGuiCond_Always, ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.97f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("Recover unsaved work?", nullptr, flags)) {
    ImGui::Text("GreenCage autosaved unsaved work at %s:", doc_.recovery()->savedAt.c_str());
    // The scene's name, and the file it came from when that says more (not the same path twice).
    const RecoveryInfo& info = *doc_.recovery();
    const bool fromFile = !info.originalPath.empty() && info.originalPath != info.sceneName;
    ImGui::Text("%s%s%s", info.sceneName.c_str(), fromFile ? " from " : "",
                fromFile ? info.originalPath.c_str() : "");
    if (ImGui::Button("Recover")) {
      guardUnsaved("recover the autosave", [this] { recoverFromAutosave(); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      if (discardRecoveryFile()) log_.info("the autosave was discarded");
    }
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    floatingRects_.push_back({p.x, p.y, s.x, s.y});
    top = p.y;
  }
  ImGui::End();
  return top;
}

void Editor::drawStartupErrorBanner(float above) {
  if (startupError_.title.empty()) return;
  const float scale = options_.uiScale;
  // Where the recovery banner is (bottom-right of the view), above it when both are shown.
  const float gap = 12.0f * scale;
  const float bottom = std::min(above, float(viewport_.y + viewport_.height)) - gap;
  ImGui::SetNextWindowPos(ImVec2(float(viewport_.x + viewport_.width) - gap, bottom),
                          ImGuiCond_Always, ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.97f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  bool open = true;
  const std::string title = startupError_.title + "###startup-error";
  if (ImGui::Begin(title.c_str(), &open, flags)) {
    ImGui::PushTextWrapPos(std::max(200.0f * scale, float(viewport_.width) * 0.6f));
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("%s", startupError_.message.c_str());
    ImGui::PopStyleColor();
    ImGui::TextWrapped("%s", startupError_.note.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Dismiss")) open = false;
    ImGui::SameLine();
    ImGui::TextColored(kDimColour, "(or Escape)");
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    floatingRects_.push_back({p.x, p.y, s.x, s.y});
  }
  ImGui::End();
  if (!open) dismissStartupError();
}

void Editor::drawCageGenerationDialog() {
  if (!cageDialog_) return;
  const ImGuiIO& io = ImGui::GetIO();
  const bool in3d = doc_.scene().dim == 3;
  if (!ImGui::IsPopupOpen("Generate cage")) ImGui::OpenPopup("Generate cage");
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Generate cage", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(in3d ? "A closed cage around the model, following its shape\n"
                                  "(limbs get their own parts), made in the background."
                                : "A polygon cage around the picture's shape (where it is opaque,\n"
                                  "or differs from the border's colour), with holes where it has them.");
    int& budget = in3d ? cageVertices_ : cageVertices2d_;
    ImGui::SliderInt("vertices", &budget, in3d ? kMinCageVertices : 4, in3d ? 2000 : 500);
    if (in3d)
      ImGui::SliderFloat("offset", &cageOffset_, 0.0f, 0.1f,
                         cageOffset_ == 0.0f ? "automatic" : "%.3f of the diagonal");
    else
      ImGui::SliderFloat("margin", &cageOffset_, 0.0f, 32.0f, cageOffset_ == 0.0f ? "automatic" : "%.0f pixels");
    const bool ok = ImGui::Button("Generate") || keyPressed(Key::Enter);
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel") || keyPressed(Key::Escape);
    if (ok || cancel) {
      ImGui::CloseCurrentPopup();
      cageDialog_ = false;
      if (ok) try {
          startCageGeneration(budget, double(cageOffset_));
        } catch (const std::exception& e) {
          reportError("could not generate a cage", e);
        }
    }
    ImGui::EndPopup();
  }
}

void Editor::drawDialogs() {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 centre(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f);
  if (boxCageDialog_) {
    if (!ImGui::IsPopupOpen("Generate box cage")) ImGui::OpenPopup("Generate box cage");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Generate box cage", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted("A box around the model, split into cells along each axis.");
      ImGui::InputInt3("cells x, y, z", boxCells_.data());
      for (int& n : boxCells_) n = std::clamp(n, 1, 64);
      ImGui::SliderFloat("margin", &boxMargin_, 0.01f, 0.5f, "%.2f of the diagonal");
      const bool ok = ImGui::Button("Generate") || keyPressed(Key::Enter);
      ImGui::SameLine();
      const bool cancel = ImGui::Button("Cancel") || keyPressed(Key::Escape);
      if (ok || cancel) {
        ImGui::CloseCurrentPopup();
        boxCageDialog_ = false;
        if (ok) generateBoxCage(boxCells_, double(boxMargin_));
      }
      ImGui::EndPopup();
    }
  }
  drawCageGenerationDialog();
  if (checkerDialog_) {
    if (!ImGui::IsPopupOpen("New checkerboard")) ImGui::OpenPopup("New checkerboard");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("New checkerboard", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::InputInt2("squares x, y", checkerSquares_.data());
      for (int& n : checkerSquares_) n = std::clamp(n, 1, 256);
      const bool ok = ImGui::Button("Create") || keyPressed(Key::Enter);
      ImGui::SameLine();
      const bool cancel = ImGui::Button("Cancel") || keyPressed(Key::Escape);
      if (ok || cancel) {
        ImGui::CloseCurrentPopup();
        checkerDialog_ = false;
        if (ok)
          newImageScene("checkerboard:" + std::to_string(checkerSquares_[0]) + "x" +
                        std::to_string(checkerSquares_[1]));
      }
      ImGui::EndPopup();
    }
  }
  if (showHelp_) {
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keys and mouse", &showHelp_,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
      // The view keys from the View menu: one per registered method, and side by side.
      std::vector<std::pair<std::string, std::string>> viewKeys;
      for (const EditorAction& a : actions_)
        if (a.item.rfind("View/", 0) == 0 && a.item.find('/', 5) == std::string::npos &&
            a.shortcut.size() == 1 && std::isdigit(static_cast<unsigned char>(a.shortcut[0])))
          viewKeys.emplace_back(a.shortcut,
                                a.item == "View/Side by side" ? "side by side" : a.item.substr(5));
      std::sort(viewKeys.begin(), viewKeys.end());
      std::string keys, names;
      for (const auto& [key, name] : viewKeys) {
        keys += (keys.empty() ? "" : " / ") + key;
        names += (names.empty() ? "" : " / ") + name;
      }
      const std::string viewLine =
          keys + ": " + names + "    D: distortion colours    H: histogram    W: wireframe";
      const char* lines[] = {
          "Left click: select a cage vertex    Shift+click: add/remove    drag on empty space: box "
          "select",
          "Drag a selected vertex: move it in the view plane",
          "G / R / S: grab, rotate, scale the selection; then X / Y / Z: axis, type a value,",
          "    Enter or click: confirm, Escape or right click: cancel",
          "Middle drag (or Alt+drag): orbit (3D) / pan (2D)    Right or Shift+middle drag: pan    "
          "wheel: zoom",
          "Tab: edit the rest cage / deform    A: select all    Alt+A: none    F: frame the model",
          "2D: P draw a loop (click the first vertex or Enter to close)    I insert a vertex on an "
          "edge",
          "    X or Delete: delete the selected vertices",
          "3D: X or Delete: delete the selected vertex (its hole filled); Cage menu: split an edge "
          "(2 selected),",
          "    split a face (3), collapse or flip an edge (2)",
          "E: mark / unmark exit faces (click edges in 2D, triangles in 3D)",
          viewLine.c_str(),
          "Ctrl+Z undo    Ctrl+Shift+Z or Ctrl+Y redo    Ctrl+S save    Ctrl+O open    F12 "
          "screenshot",
      };
      for (const char* l : lines) ImGui::TextUnformatted(l);
      const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
      floatingRects_.push_back({p.x, p.y, s.x, s.y});
    }
    ImGui::End();
  }
  if (browser_.isOpen()) {
    if (const std::optional<std::string> chosen = browser_.draw()) {
      auto then = std::move(browserThen_);
      browserThen_ = nullptr;
      if (then) {
        try {
          then(*chosen);
        } catch (const std::exception& e) {
          reportError(*chosen, e);
        }
      }
    }
  }
}

}  // namespace gc
