// The editor's panels (Deformer, Cage, Selection, Distortion, Stats, Log), the status bar, the
// prompts (unsaved changes, recovery) and the dialogs (box cage, checkerboard, help, files).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/deform/deformation_method.h"
#include "core/deform/distortion_scale.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"

namespace gc {

namespace {

const ImVec4 kErrorColour(0.80f, 0.10f, 0.08f, 1.0f);
const ImVec4 kWarningColour(0.70f, 0.42f, 0.00f, 1.0f);
const ImVec4 kDimColour(0.40f, 0.42f, 0.46f, 1.0f);

std::string formatCount(std::size_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

/// Median and maximum of finite values (0, 0 when none).
std::pair<double, double> medianAndMax(const std::vector<float>& values) {
  std::vector<float> v;
  v.reserve(values.size());
  for (float x : values)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) return {0.0, 0.0};
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return {double(*mid), double(*std::max_element(v.begin(), v.end()))};
}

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
    if (ImGui::CollapsingHeader("Deformer", ImGuiTreeNodeFlags_DefaultOpen)) drawDeformerPanel();
    if (ImGui::CollapsingHeader("Cage", ImGuiTreeNodeFlags_DefaultOpen)) drawToolsPanel();
    if (ImGui::CollapsingHeader("Distortion", ImGuiTreeNodeFlags_DefaultOpen))
      drawDistortionPanel();
  }
  ImGui::End();
  ImGui::SetNextWindowPos(
      ImVec2(io.DisplaySize.x - width, menuH + std::max(0.0f, columnH - statsH)));
  ImGui::SetNextWindowSize(ImVec2(width, std::min(statsH, columnH)));
  if (ImGui::Begin("Stats", nullptr, fixed & ~ImGuiWindowFlags_NoTitleBar)) drawStatsPanel();
  ImGui::End();
}

void Editor::drawDeformerPanel() {
  // One radio button per registered method of this dimension, and one for the compared set; with
  // more than two methods, check boxes choose the compared set.
  ImGui::TextUnformatted("Method");
  std::vector<std::string> fitting;
  for (const MethodInfo& m : deformationMethods()) {
    if (!methodFitsScene(m.name)) continue;
    fitting.push_back(m.name);
    ImGui::SameLine();
    if (ImGui::RadioButton(m.shortLabel.c_str(), doc_.scene().view == std::vector<std::string>{m.name}))
      showMethods({m.name});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", m.label.c_str(), m.description.c_str());
  }
  if (fitting.size() <= 2) {
    ImGui::SameLine();
    if (ImGui::RadioButton("Both", doc_.scene().view.size() > 1)) showMethods(comparedMethods());
  } else {
    // The compared set on a line of its own: the radio button shows it, the boxes choose it.
    if (ImGui::RadioButton("Compare", doc_.scene().view.size() > 1)) showMethods(comparedMethods());
    for (const std::string& name : fitting) {
      ImGui::SameLine();
      bool in = inComparedSet(name);
      ImGui::PushID(name.c_str());
      if (ImGui::Checkbox(methodInfo(name).shortLabel.c_str(), &in)) toggleCompared(name);
      ImGui::PopID();
    }
  }
  float blend = float(doc_.scene().scaleBlend);
  ImGui::SetNextItemWidth(-90.0f * options_.uiScale);
  if (ImGui::SliderFloat("s_j blend t", &blend, 0.0f, 1.0f, "%.2f")) {
    doc_.scene().scaleBlend = std::clamp(double(blend), 0.0, 1.0);
    doc_.markDirty();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Green's stretch factors s_j blended with 1 (paper fig. 7):\n"
        "t = 1 the conformal map with stretch, t = 0 no stretch");
  ImGui::Text("Exit faces: %zu", doc_.scene().exitFaces.size());
  ImGui::SameLine();
  if (ImGui::SmallButton(tool_ == Tool::ExitFaces ? "Done marking" : "Mark (E)"))
    tool_ = tool_ == Tool::ExitFaces ? Tool::Select : Tool::ExitFaces;
  ImGui::SameLine();
  if (ImGui::SmallButton("Clear") && !doc_.scene().exitFaces.empty()) {
    doc_.scene().exitFaces.clear();
    commitEdit("cleared the exit faces");
  }
  ImGui::Checkbox("Bind automatically (small models)", &session_.autoBind);
  bool needsButton = false;
  for (MethodSlot& s : session_.slots()) {
    if (!DeformationSession::shown(doc_.scene(), s.method) && !s.deformation && !s.job) continue;
    const char* name = methodInfo(s.method).shortLabel.c_str();
    ImGui::PushID(s.method.c_str());
    if (s.job) {
      char label[64];
      std::snprintf(label, sizeof label, "%s %.0f%%", name, 100.0 * s.job->progress());
      ImGui::ProgressBar(float(s.job->progress()), ImVec2(-70.0f * options_.uiScale, 0.0f), label);
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) {
        s.job->cancel();
      }
    } else if (!s.failure.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
      ImGui::TextWrapped("%s: %s", name, s.failure.c_str());
      ImGui::PopStyleColor();
    } else if (!sceneHasCage(doc_.scene())) {
      ImGui::TextColored(kDimColour, "%s: no cage yet", name);
    } else if (session_.current(s, doc_.scene(), versions())) {
      ImGui::TextColored(kDimColour, "%s: bound in %.2f s%s", name, s.bindSeconds,
                         s.deformation->onGpu() ? ", deforming on the GPU" : "");
      if (s.outside > 0) {
        ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
        ImGui::TextWrapped("%zu model points are outside the cage (%s)", s.outside,
                           methodInfo(s.method).outsideNote.c_str());
        ImGui::PopStyleColor();
      }
    } else {
      ImGui::TextColored(kWarningColour, "%s: needs a bind (about %.1f s)", name,
                         session_.estimatedBindSeconds(doc_.scene(), wantsDistortion()));
      needsButton = true;
    }
    ImGui::PopID();
  }
  if (needsButton && !binding() && ImGui::Button("Bind now")) updateBinds(true);
}

void Editor::drawToolsPanel() {
  int mode = int(mode_);
  if (ImGui::RadioButton("Deform", mode == int(EditMode::Deform))) setMode(EditMode::Deform);
  ImGui::SameLine();
  if (ImGui::RadioButton("Edit rest cage (Tab)", mode == int(EditMode::Rest)))
    setMode(EditMode::Rest);
  auto toolButton = [this](const char* label, Tool tool) {
    const bool active = tool_ == tool;
    if (active)
      ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(label)) tool_ = tool;
    if (active) ImGui::PopStyleColor();
  };
  toolButton("Select", Tool::Select);
  if (doc_.scene().dim == 2) {
    ImGui::SameLine();
    toolButton(sceneHasCage(doc_.scene()) ? "Add loop (P)" : "Draw cage (P)", Tool::DrawLoop);
    ImGui::SameLine();
    toolButton("Insert (I)", Tool::InsertVertex);
    if (tool_ == Tool::DrawLoop) {
      ImGui::Text("%zu points clicked", loopPoints_.size());
      ImGui::SameLine();
      if (ImGui::SmallButton("Close loop (Enter)")) closeLoop();
    }
  } else {
    ImGui::SameLine();
    if (ImGui::Button("Box cage...")) boxCageDialog_ = true;
    ImGui::SameLine();
    if (ImGui::Button("Open cage...")) runMenuItem("File/Open cage", "");
  }
  if (sceneHasCage(doc_.scene())) {
    ImGui::SameLine();
    if (ImGui::Button("Reset")) resetCage();
  }
  // Selection and numeric entry.
  const int count = editedVertexCount();
  ImGui::Text("Cage vertices: %d, selected: %zu", count, selection_.size());
  if (selection_.size() == 1 && !transform_) {
    const int v = selection_.indices()[0];
    if (v < count) {
      glm::dvec3 p = editedCageVertices()[std::size_t(v)];
      double xyz[3] = {p.x, p.y, p.z};
      ImGui::SetNextItemWidth(-70.0f * options_.uiScale);
      const bool changed = doc_.scene().dim == 2 ? ImGui::InputScalarN("Position", ImGuiDataType_Double,
                                                                 xyz, 2, nullptr, nullptr, "%.4f")
                                           : ImGui::InputScalarN("Position", ImGuiDataType_Double,
                                                                 xyz, 3, nullptr, nullptr, "%.4f");
      if (changed && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]))
        setEditedVertices({v}, {glm::dvec3(xyz[0], xyz[1], doc_.scene().dim == 2 ? 0.0 : xyz[2])});
      if (ImGui::IsItemDeactivatedAfterEdit())
        commitEdit("moved vertex " + std::to_string(v) + " to a typed position");
    }
  }
}

void Editor::drawDistortionPanel() {
  ImGui::Checkbox("Colours", &doc_.scene().display.distortion);
  ImGui::SameLine();
  ImGui::Checkbox("Histogram", &doc_.scene().display.histogram);
  float top = float(doc_.scene().display.distortionMax);
  ImGui::SetNextItemWidth(-90.0f * options_.uiScale);
  if (ImGui::SliderFloat("scale top", &top, 1.5f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic))
    doc_.scene().display.distortionMax = DistortionScale::clampTop(double(top));
  // The legend: the scale's colours from position 0 to 1.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 12.0f * options_.uiScale;
  const int steps = 48;
  for (int i = 0; i < steps; ++i) {
    const glm::vec3 c = viridis(double(i) / (steps - 1));
    draw->AddRectFilled(ImVec2(origin.x + w * i / steps, origin.y),
                        ImVec2(origin.x + w * (i + 1) / steps, origin.y + h),
                        ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1.0f)));
  }
  ImGui::Dummy(ImVec2(w, h));
  ImGui::TextColored(kDimColour, "1 (conformal)");
  ImGui::SameLine(std::max(0.0f, w - 60.0f * options_.uiScale));
  ImGui::TextColored(kDimColour, "%.0f+", doc_.scene().display.distortionMax);
  if (!wantsDistortion()) {
    ImGui::TextColored(kDimColour, "sigma_max / sigma_min per vertex: turn on Colours");
    return;
  }
  for (const std::string& method : doc_.scene().view) {
    const MethodSlot& s = session_.slot(method);
    if (s.model().distortion.empty()) {
      ImGui::TextColored(kDimColour,
                         s.job ? "%s: binding gradients..." : "%s: needs a bind with gradients",
                         methodInfo(s.method).shortLabel.c_str());
      continue;
    }
    const auto [median, maximum] = medianAndMax(s.model().distortion);
    ImGui::Text("%s: median %.3f, max %.3f", methodInfo(s.method).shortLabel.c_str(), median,
                maximum);
  }
  ImGui::Text("Under the cursor: %s", cursorValue_.empty() ? "-" : cursorValue_.c_str());
}

void Editor::drawStatsPanel() {
  const std::size_t faces =
      doc_.scene().dim == 2 ? doc_.scene().restCage2.numFaces() : doc_.scene().restCage3.numFaces();
  ImGui::Text("Model: %s vertices, %s triangles",
              formatCount(doc_.scene().model.positions.size()).c_str(),
              formatCount(doc_.scene().model.triangles.size()).c_str());
  ImGui::Text("Cage: %d vertices, %zu %s", editedVertexCount(), faces,
              doc_.scene().dim == 2 ? "edges" : "triangles");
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
    const LogEntry& last = log_.last();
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
      const std::string name =
          doc_.path().empty() ? doc_.scene().name : std::filesystem::path(doc_.path()).filename().string();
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
                       "untitled.json", [this, then](const std::string& p) {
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

void Editor::drawRecoveryBanner() {
  if (!doc_.recovery()) return;
  const float scale = options_.uiScale;
  ImGui::SetNextWindowPos(
      ImVec2(float(viewport_.x) + 12.0f * scale, float(viewport_.y) + 12.0f * scale));
  ImGui::SetNextWindowBgAlpha(0.97f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("Recover unsaved work?", nullptr, flags)) {
    ImGui::Text("GreenCage autosaved unsaved work at %s:", doc_.recovery()->savedAt.c_str());
    ImGui::Text("%s%s%s", doc_.recovery()->sceneName.c_str(),
                doc_.recovery()->originalPath.empty() ? "" : " from ", doc_.recovery()->originalPath.c_str());
    if (ImGui::Button("Recover")) {
      guardUnsaved("recover the autosave", [this] { recoverFromAutosave(); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      if (discardRecoveryFile()) log_.info("the autosave was discarded");
    }
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    floatingRects_.push_back({p.x, p.y, s.x, s.y});
  }
  ImGui::End();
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
          viewKeys.emplace_back(a.shortcut, a.item == "View/Side by side" ? "side by side"
                                                                           : a.item.substr(5));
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
