// Dear ImGui's draw data drawn with OpenGL 3.3 core (the ImGui OpenGL 3 backend, loaded through glad).
#pragma once

struct ImDrawData;

namespace gc {

/// Owns the ImGui OpenGL 3 backend for the current ImGui context. Create it with a current GL
/// context (GL loaded) after ImGui::CreateContext(); destroy it before ImGui::DestroyContext().
class ImGuiRenderer {
 public:
  /// Throws GlError when the backend's shaders or font texture cannot be made.
  ImGuiRenderer();
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  /// Call before ImGui::NewFrame() (creates the device objects on first use).
  void newFrame();
  /// Draws `data` into framebuffer object `framebuffer` (0: the default one) of width x height.
  void render(ImDrawData* data, unsigned framebuffer, int width, int height);
};

}  // namespace gc
