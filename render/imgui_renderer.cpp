// The ImGui OpenGL 3 backend behind a small class.
#include "render/imgui_renderer.h"

#include <imgui.h>
#include <imgui/backends/imgui_impl_opengl3.h>

#include "render/gl.h"
#include "render/gl_context.h"

namespace gc {

ImGuiRenderer::ImGuiRenderer() {
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw GlError("the ImGui OpenGL 3 renderer could not start");
  if (!ImGui_ImplOpenGL3_CreateDeviceObjects()) {
    ImGui_ImplOpenGL3_Shutdown();
    throw GlError("the ImGui OpenGL 3 renderer could not create its shaders or font texture");
  }
}

ImGuiRenderer::~ImGuiRenderer() { ImGui_ImplOpenGL3_Shutdown(); }

void ImGuiRenderer::newFrame() { ImGui_ImplOpenGL3_NewFrame(); }

void ImGuiRenderer::render(ImDrawData* data, unsigned framebuffer, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace gc
