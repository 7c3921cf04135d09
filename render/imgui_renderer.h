// Dear ImGui's draw data drawn with OpenGL 3.3 core (the ImGui OpenGL 3 backend, loaded through
// glad), redrawing only the windows whose drawing changed since the last frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct ImDrawData;

namespace gc {

/// Owns the ImGui OpenGL 3 backend for the current ImGui context. Create it with a current GL
/// context (GL loaded) after ImGui::CreateContext(); destroy it before ImGui::DestroyContext().
///
/// Software GL spends most of a UI frame filling the panels' pixels, while a panel rarely changes
/// from one frame to the next. So render() can keep the target's pixels from the last frame: a
/// window (draw list) is drawn again only when its vertices, indices or commands changed, or when
/// it overlaps the `live` rectangle that the caller has redrawn this frame (the 3D view under the
/// panels). When the set of windows changes (a menu, popup or tooltip opens or closes), or a
/// changed window overlaps another one (its translucent parts would blend over what it drew
/// there last frame: a dialog's edges, a modal's dimming), everything is drawn, and the caller
/// must have cleared the target first (fullRedrawNeeded()).
class ImGuiRenderer {
 public:
  /// Throws GlError when the backend's shaders or font texture cannot be made.
  ImGuiRenderer();
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  /// Call before ImGui::NewFrame() (creates the device objects on first use).
  void newFrame();

  /// A pixel rectangle (x, y from the top-left, width, height).
  struct Rect {
    float x = 0, y = 0, width = 0, height = 0;
  };

  /// Whether `data` must be drawn whole onto a cleared target (its windows are not those of the
  /// last frame drawn into this target size, a changed window overlaps another, or forget() was
  /// called).
  bool fullRedrawNeeded(ImDrawData* data, int width, int height);

  /// Draws `data` into framebuffer object `framebuffer` (0: the default one) of width x height:
  /// all of it when `full`, else only the changed draw lists and those overlapping `live`.
  void render(ImDrawData* data, unsigned framebuffer, int width, int height, bool full,
              const Rect& live);

  /// The next frame is drawn whole (e.g. after the target was replaced).
  void forget() { lists_.clear(); }

 private:
  struct ListState {
    std::string owner;
    std::uint64_t hash = 0;
    Rect bounds;
  };
  std::vector<ListState> describe(ImDrawData* data) const;

  std::vector<ListState> lists_;
  /// fullRedrawNeeded()'s description of the frame it was given, for render() of the same frame.
  std::vector<ListState> described_;
  const ImDrawData* describedData_ = nullptr;
  int width_ = 0, height_ = 0;
};

}  // namespace gc
