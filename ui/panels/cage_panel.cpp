// The Cage panel: deform or edit the rest cage, the cage tools, and the selected vertex's position
// typed in.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/scene/scene_from_files.h"
#include "core/scene/scene_models.h"
#include "ui/editor.h"
#include "ui/panels/panel.h"

namespace gc {

namespace {

class CagePanel final : public Panel {
 public:
  const char* title() const override { return "Cage"; }
  void draw(Editor& e) override {
    int mode = int(e.mode());
    if (ImGui::RadioButton("Deform", mode == int(EditMode::Deform))) e.setMode(EditMode::Deform);
    ImGui::SameLine();
    if (ImGui::RadioButton("Edit rest cage (Tab)", mode == int(EditMode::Rest)))
      e.setMode(EditMode::Rest);
    auto toolButton = [&e](const char* label, Tool tool) {
      const bool active = e.tool() == tool;
      if (active)
        ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::Button(label)) e.setTool(tool);
      if (active) ImGui::PopStyleColor();
    };
    toolButton("Select", Tool::Select);
    if (e.document().scene().dim == 2) {
      ImGui::SameLine();
      toolButton(sceneHasCage(e.document().scene()) ? "Add loop (P)" : "Draw cage (P)",
                 Tool::DrawLoop);
      ImGui::SameLine();
      toolButton("Insert (I)", Tool::InsertVertex);
      if (e.document().scene().model.texture) {
        ImGui::SameLine();
        if (ImGui::Button("Generate...") && !e.generatingCage()) e.openCageGenerationDialog();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Generate a cage around the picture's shape");
      }
      if (e.tool() == Tool::DrawLoop) {
        ImGui::Text("%zu points clicked", e.loopPointCount());
        ImGui::SameLine();
        if (ImGui::SmallButton("Close loop (Enter)")) e.closeLoop();
      }
    } else {
      ImGui::SameLine();
      if (ImGui::Button("Generate cage...") && !e.generatingCage()) e.openCageGenerationDialog();
      if (ImGui::Button("Box cage...")) e.openBoxCageDialog();  // a second row: the column is narrow
      ImGui::SameLine();
      if (ImGui::Button("Open cage...")) e.runMenuItem("File/Open cage", "");
    }
    if (sceneHasCage(e.document().scene())) {
      ImGui::SameLine();
      if (ImGui::Button("Reset")) e.resetCage();
    }
    // A cage being generated: its phase, progress and cancel.
    if (const CageGenerationJob* job = e.cageGenerationJob()) {
      char label[96];
      const std::string phase = job->phase();
      std::snprintf(label, sizeof label, "%s %.0f%%", phase.empty() ? "starting" : phase.c_str(),
                    100.0 * job->progress());
      ImGui::ProgressBar(float(job->progress()), ImVec2(-70.0f * e.options().uiScale, 0.0f), label);
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) e.cancelCageGeneration();
    }
    // Selection and numeric entry.
    const int count = e.editedVertexCount();
    ImGui::Text("Cage vertices: %d, selected: %zu", count, e.selection().size());
    if (e.selection().size() == 1 && !e.transforming()) {
      const int v = e.selection().indices()[0];
      if (v < count) {
        glm::dvec3 p = e.editedCageVertices()[std::size_t(v)];
        double xyz[3] = {p.x, p.y, p.z};
        ImGui::SetNextItemWidth(-70.0f * e.options().uiScale);
        const bool changed = e.document().scene().dim == 2
                                 ? ImGui::InputScalarN("Position", ImGuiDataType_Double, xyz, 2,
                                                       nullptr, nullptr, "%.4f")
                                 : ImGui::InputScalarN("Position", ImGuiDataType_Double, xyz, 3,
                                                       nullptr, nullptr, "%.4f");
        if (changed && std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]))
          e.setEditedVertices(
              {v}, {glm::dvec3(xyz[0], xyz[1], e.document().scene().dim == 2 ? 0.0 : xyz[2])});
        if (ImGui::IsItemDeactivatedAfterEdit())
          e.commitEdit("moved vertex " + std::to_string(v) + " to a typed position");
      }
    }
    // A picture: deformed where the cage is, or whole (a partial cage with exit faces).
    Scene& scene = e.document().scene();
    if (scene.dim == 2 && scene.model.texture &&
        (scene.model.clippedToCage || isImageGrid(scene.model))) {
      bool clip = scene.clipPicture;
      if (ImGui::Checkbox("Clip the picture to the cage", &clip)) {
        scene.clipPicture = clip;
        e.document().markDirty();
        e.pictureFollowsCage();
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "On: the model is the part of the picture inside the cage.\n"
            "Off: the whole picture (points outside need exit faces).");
    }
  }
};

}  // namespace

std::unique_ptr<Panel> makeCagePanel() {
  return std::make_unique<CagePanel>();
}

}  // namespace gc
