// The Deformer panel: the shown method or compared set, the methods' options (the s_j blend, the
// interior mesh size, exit faces), and each shown method's bind (progress, phase, cancel, Bind
// now, outside-the-cage warnings).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/deform/deformation_method.h"
#include "core/scene/scene_from_files.h"
#include "ui/editor.h"
#include "ui/panels/panel.h"

namespace gc {

namespace {

class DeformerPanel final : public Panel {
 public:
  const char* title() const override { return "Deformer"; }
  void draw(Editor& e) override {
    // One radio button per registered method of this dimension, and one for the compared set; with
    // more than two methods, check boxes choose the compared set.
    ImGui::TextUnformatted("Method");
    std::vector<std::string> fitting;
    for (const MethodInfo& m : deformationMethods()) {
      if (!e.methodFitsScene(m.name)) continue;
      fitting.push_back(m.name);
      ImGui::SameLine();
      if (ImGui::RadioButton(m.shortLabel.c_str(),
                             e.document().scene().view == std::vector<std::string>{m.name}))
        e.showMethods({m.name});
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s: %s", m.label.c_str(), m.description.c_str());
    }
    if (fitting.size() <= 2) {
      ImGui::SameLine();
      if (ImGui::RadioButton("Both", e.document().scene().view.size() > 1))
        e.showMethods(e.comparedMethods());
    } else {
      // The compared set on a line of its own: the radio button shows it, the boxes choose it.
      if (ImGui::RadioButton("Compare", e.document().scene().view.size() > 1))
        e.showMethods(e.comparedMethods());
      for (const std::string& name : fitting) {
        ImGui::SameLine();
        bool in = e.inComparedSet(name);
        ImGui::PushID(name.c_str());
        if (ImGui::Checkbox(methodInfo(name).shortLabel.c_str(), &in)) e.toggleCompared(name);
        ImGui::PopID();
      }
    }
    float blend = float(e.document().scene().scaleBlend);
    ImGui::SetNextItemWidth(-90.0f * e.options().uiScale);
    if (ImGui::SliderFloat("s_j blend t", &blend, 0.0f, 1.0f, "%.2f")) {
      e.document().scene().scaleBlend = std::clamp(double(blend), 0.0, 1.0);
      e.document().markDirty();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Green's stretch factors s_j blended with 1 (paper fig. 7):\n"
          "t = 1 the conformal map with stretch, t = 0 no stretch");
    drawMeshSize(e);
    ImGui::Text("Exit faces: %zu", e.document().scene().exitFaces.size());
    ImGui::SameLine();
    if (ImGui::SmallButton(e.tool() == Tool::ExitFaces ? "Done marking" : "Mark (E)"))
      e.setTool(e.tool() == Tool::ExitFaces ? Tool::Select : Tool::ExitFaces);
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear") && !e.document().scene().exitFaces.empty()) {
      e.document().scene().exitFaces.clear();
      e.commitEdit("cleared the exit faces");
    }
    ImGui::Checkbox("Bind automatically (small models)", &e.session().autoBind);
    bool needsButton = false;
    const Scene& scene = e.document().scene();
    const float barWidth = -70.0f * e.options().uiScale;  // room for Cancel
    for (MethodSlot& s : e.session().slots()) {
      if (!DeformationSession::shown(scene, s.method) && !s.deformation && !s.job) continue;
      const char* name = methodInfo(s.method).shortLabel.c_str();
      const std::string estimate =
          bindEstimateText(e.session().estimatedBindSeconds(scene, e.wantsDistortion()));
      ImGui::PushID(s.method.c_str());
      char label[96];
      BindStatus status = e.session().status(s, scene, e.versions(), e.bindsMayStart());
      // Long binds start at the end of the frame being drawn (Editor::bindPending()).
      if (e.bindPending() && DeformationSession::shown(scene, s.method) &&
          status != BindStatus::Current && status != BindStatus::NoCage)
        status = BindStatus::Starting;
      switch (status) {
        case BindStatus::Binding: {
          // The setup phases of a kernel that has them (harmonic: meshing, factorisation, solves).
          const std::string phase = s.job->phase();
          if (phase.empty() || phase == "evaluation")
            std::snprintf(label, sizeof label, "%s: binding %.0f%%", name, 100.0 * s.job->progress());
          else
            std::snprintf(label, sizeof label, "%s: %s %.0f%%", name, phase.c_str(),
                          100.0 * s.job->progress());
          ImGui::ProgressBar(float(s.job->progress()), ImVec2(barWidth, 0.0f), label);
          ImGui::SameLine();
          if (ImGui::Button("Cancel")) s.job->cancel();
          break;
        }
        case BindStatus::Starting:
          // Automatic binding starts it with the next frame: the bar it will fill.
          std::snprintf(label, sizeof label, "%s: binding...", name);
          ImGui::ProgressBar(0.0f, ImVec2(barWidth, 0.0f), label);
          break;
        case BindStatus::Paused:
          ImGui::TextColored(kDimColour, "%s: binds when the rest cage is let go", name);
          break;
        case BindStatus::Failed:
          ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
          ImGui::TextWrapped("%s: %s", name, s.failure.c_str());
          ImGui::PopStyleColor();
          break;
        case BindStatus::NotShown:
          ImGui::TextColored(kDimColour, "%s: not shown", name);
          break;
        case BindStatus::NoCage:
          ImGui::TextColored(kDimColour, "%s: no cage yet", name);
          break;
        case BindStatus::Current:
          ImGui::TextColored(kDimColour, "%s: bound in %.2f s%s", name, s.bindSeconds,
                             s.deformation->onGpu() ? ", deforming on the GPU" : "");
          if (s.outside > 0) {
            ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
            ImGui::TextWrapped("%zu model points are outside the cage (%s)", s.outside,
                               methodInfo(s.method).outsideNote.c_str());
            ImGui::PopStyleColor();
          }
          break;
        case BindStatus::Cancelled:
          ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
          ImGui::TextWrapped("%s: bind cancelled, the previous binding is kept (a bind takes %s)",
                             name, estimate.c_str());
          ImGui::PopStyleColor();
          needsButton = true;
          break;
        case BindStatus::TooLarge:
          ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
          ImGui::TextWrapped("%s: needs a bind (%s, too long to start by itself)", name,
                             estimate.c_str());
          ImGui::PopStyleColor();
          needsButton = true;
          break;
        case BindStatus::Manual:
          ImGui::TextColored(kWarningColour, "%s: needs a bind (%s)", name, estimate.c_str());
          needsButton = true;
          break;
      }
      ImGui::PopID();
    }
    if (needsButton && !e.binding() && ImGui::Button("Bind now")) e.bindNow();
  }

 private:
  /// The interior mesh size of a shown method that has one (harmonic), applied when the slider
  /// is let go (each new size is a new bind).
  void drawMeshSize(Editor& e) {
    Scene& scene = e.document().scene();
    const MethodInfo* meshed = nullptr;
    for (const std::string& m : scene.view)
      if (methodInfo(m).supportsMeshSize) {
        meshed = &methodInfo(m);
        break;
      }
    if (!meshed) return;
    if (!editingMeshSize_)
      pendingMeshSize_ = float(scene.meshSize.value_or(meshed->defaultMeshSize(scene.dim)));
    const std::string label = meshed->shortLabel + " mesh size";
    ImGui::SetNextItemWidth(-90.0f * e.options().uiScale);
    ImGui::SliderFloat(label.c_str(), &pendingMeshSize_, 0.005f, 0.2f, "%.3f",
                       ImGuiSliderFlags_Logarithmic);
    editingMeshSize_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      scene.meshSize = std::clamp(double(pendingMeshSize_), kMinMeshSize, kMaxMeshSize);
      e.document().markDirty();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "%s: the interior mesh's cell size relative to the cage diameter\n"
          "(finer toward the cage vertices). Smaller is more exact and binds longer;\n"
          "a new size binds again when the slider is let go.",
          meshed->label.c_str());
  }

  float pendingMeshSize_ = 0.0f;
  bool editingMeshSize_ = false;
};

}  // namespace

std::unique_ptr<Panel> makeDeformerPanel() {
  return std::make_unique<DeformerPanel>();
}

}  // namespace gc
