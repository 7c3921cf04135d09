// The Distortion panel: colours and histogram on or off, the top of the scale with its colour bar,
// and each shown method's median and maximum sigma_max/sigma_min.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/deform/deformation_method.h"
#include "core/deform/distortion_scale.h"
#include "core/deform/distortion_summary.h"
#include "ui/editor.h"
#include "ui/panels/panel.h"

namespace gc {

namespace {

class DistortionPanel final : public Panel {
 public:
  const char* title() const override { return "Distortion"; }
  void draw(Editor& e) override {
    ImGui::Checkbox("Colours", &e.document().scene().display.distortion);
    ImGui::SameLine();
    ImGui::Checkbox("Histogram", &e.document().scene().display.histogram);
    float top = float(e.document().scene().display.distortionMax);
    ImGui::SetNextItemWidth(-90.0f * e.options().uiScale);
    if (ImGui::SliderFloat("scale top", &top, 1.5f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic))
      e.document().scene().display.distortionMax = DistortionScale::clampTop(double(top));
    // The legend: the scale's colours from position 0 to 1.
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x, h = 12.0f * e.options().uiScale;
    const int steps = 48;
    for (int i = 0; i < steps; ++i) {
      const glm::vec3 c = viridis(double(i) / (steps - 1));
      draw->AddRectFilled(ImVec2(origin.x + w * i / steps, origin.y),
                          ImVec2(origin.x + w * (i + 1) / steps, origin.y + h),
                          ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1.0f)));
    }
    ImGui::Dummy(ImVec2(w, h));
    ImGui::TextColored(kDimColour, "1 (conformal)");
    ImGui::SameLine(std::max(0.0f, w - 60.0f * e.options().uiScale));
    ImGui::TextColored(kDimColour, "%.0f+", e.document().scene().display.distortionMax);
    if (!e.wantsDistortion()) {
      ImGui::TextColored(kDimColour, "sigma_max / sigma_min per vertex: turn on Colours");
      return;
    }
    for (const std::string& method : e.document().scene().view) {
      const MethodSlot& s = e.session().slot(method);
      if (s.model().distortion.empty()) {
        ImGui::TextColored(kDimColour,
                           s.job ? "%s: binding gradients..." : "%s: needs a bind with gradients",
                           methodInfo(s.method).shortLabel.c_str());
        continue;
      }
      const DistortionSummary d = summarizeDistortion(s.model().distortion);
      ImGui::Text("%s: median %.3f, max %.3f", methodInfo(s.method).shortLabel.c_str(), d.median,
                  d.max);
    }
    ImGui::Text("Under the cursor: %s", e.cursorValue().empty() ? "-" : e.cursorValue().c_str());
  }
};

}  // namespace

std::unique_ptr<Panel> makeDistortionPanel() {
  return std::make_unique<DistortionPanel>();
}

}  // namespace gc
