// The ImGui renderer's partial redraws: a frame drawn over the kept pixels of the last one must
// look as the same frame drawn whole, and a window that changes alone is still drawn alone.
#include <imgui.h>

#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "render/framebuffer.h"
#include "render/imgui_renderer.h"
#include "support/headless_gl.h"

using namespace gc;

namespace {

constexpr int kW = 240, kH = 160;

/// A headless GL context, an ImGui context and the renderer, for the frames of one test.
struct ImGuiFrames {
  std::unique_ptr<GlContext> gl = test::headlessContextOrSkip();
  ImGuiContext* context = nullptr;
  std::unique_ptr<ImGuiRenderer> renderer;
  std::unique_ptr<Framebuffer> target;

  ImGuiFrames() {
    if (!gl) return;
    context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.Fonts->AddFontDefault();
    renderer = std::make_unique<ImGuiRenderer>();
    target = std::make_unique<Framebuffer>(kW, kH);
  }
  ~ImGuiFrames() {
    renderer.reset();
    target.reset();
    if (context) ImGui::DestroyContext(context);
  }

  /// Builds one ImGui frame with `windows`, then draws it as the editor does: whole onto a
  /// cleared target when fullRedrawNeeded() (or `whole`), else only what changed. Returns whether
  /// it was drawn whole.
  bool draw(const std::function<void()>& windows, bool whole = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(kW), float(kH));
    io.DeltaTime = 1.0f / 60.0f;
    renderer->newFrame();
    ImGui::NewFrame();
    windows();
    ImGui::Render();
    ImDrawData* data = ImGui::GetDrawData();
    if (whole) renderer->forget();
    const bool full = renderer->fullRedrawNeeded(data, kW, kH);
    if (full) target->clear(0.5f, 0.6f, 0.7f, 1.0f);
    renderer->render(data, target->handle(), kW, kH, full, {});
    return full;
  }
};

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                    ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoFocusOnAppearing;

void window(const char* name, ImVec2 pos, ImVec2 size, float alpha, const std::string& text) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::SetNextWindowBgAlpha(alpha);
  ImGui::Begin(name, nullptr, kFixed);
  ImGui::TextUnformatted(text.c_str());
  ImGui::End();
}

}  // namespace

TEST_CASE("a changed translucent window over another is drawn as the whole frame would be",
          "[render][imgui]") {
  ImGuiFrames f;
  if (!f.gl) return;
  // A dialog (half transparent, as a modal's dimming or a window's anti-aliased edges are) over a
  // panel, its text changing every frame as a typed name does.
  auto frame = [](int n) {
    return [n] {
      window("panel", ImVec2(0, 0), ImVec2(float(kW), float(kH)), 1.0f, "a panel that stays");
      window("dialog", ImVec2(40, 30), ImVec2(160, 90), 0.5f, "typed " + std::to_string(n));
    };
  };
  f.draw(frame(0));
  for (int n = 1; n <= 12; ++n) f.draw(frame(n));
  const Image kept = f.target->read();
  f.draw(frame(12), true);
  const Image whole = f.target->read();
  // Drawn again over its own last pixels, the dialog darkened frame by frame.
  CHECK(test::differingPixels(kept, whole, 2) == 0);
}

TEST_CASE("a window that changes apart from the others is drawn alone", "[render][imgui]") {
  ImGuiFrames f;
  if (!f.gl) return;
  auto frame = [](int n) {
    return [n] {
      window("left", ImVec2(0, 0), ImVec2(120, float(kH)), 1.0f, "static");
      window("right", ImVec2(120, 0), ImVec2(120, float(kH)), 1.0f, "count " + std::to_string(n));
    };
  };
  CHECK(f.draw(frame(0)));  // the first frame: everything
  f.draw(frame(0));
  for (int n = 1; n <= 3; ++n) CHECK_FALSE(f.draw(frame(n)));  // only "right" changes
  const Image kept = f.target->read();
  f.draw(frame(3), true);
  CHECK(test::differingPixels(kept, f.target->read(), 2) == 0);
}
