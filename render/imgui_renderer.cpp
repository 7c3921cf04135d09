// The ImGui OpenGL 3 backend behind a small class, with redraws limited to changed windows.
#include "render/imgui_renderer.h"

#include <imgui.h>
#include <imgui/backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstring>

#include "render/gl.h"
#include "render/gl_context.h"

namespace gc {

namespace {

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

/// Whether the rectangles share pixels (anti-aliasing fringes of up to a pixel do not count).
bool overlaps(const ImGuiRenderer::Rect& a, const ImGuiRenderer::Rect& b) {
  constexpr float f = 1.0f;
  return a.x + f < b.x + b.width && b.x + f < a.x + a.width && a.y + f < b.y + b.height &&
         b.y + f < a.y + a.height;
}

}  // namespace

ImGuiRenderer::ImGuiRenderer() {
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw GlError("the ImGui OpenGL 3 renderer could not start");
  if (!ImGui_ImplOpenGL3_CreateDeviceObjects()) {
    ImGui_ImplOpenGL3_Shutdown();
    throw GlError("the ImGui OpenGL 3 renderer could not create its shaders or font texture");
  }
}

ImGuiRenderer::~ImGuiRenderer() {
  ImGui_ImplOpenGL3_Shutdown();
}

void ImGuiRenderer::newFrame() {
  ImGui_ImplOpenGL3_NewFrame();
}

std::vector<ImGuiRenderer::ListState> ImGuiRenderer::describe(ImDrawData* data) const {
  std::vector<ListState> out;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    ListState s;
    s.owner = list->_OwnerName ? list->_OwnerName : "";
    std::uint64_t h = 1469598103934665603ull;
    h = fnv1a(h, list->VtxBuffer.Data, std::size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
    h = fnv1a(h, list->IdxBuffer.Data, std::size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const ImDrawCmd& c : list->CmdBuffer) {
      h = fnv1a(h, &c.ClipRect, sizeof c.ClipRect);
      h = fnv1a(h, &c.TextureId, sizeof c.TextureId);
      h = fnv1a(h, &c.ElemCount, sizeof c.ElemCount);
      h = fnv1a(h, &c.IdxOffset, sizeof c.IdxOffset);
      h = fnv1a(h, &c.VtxOffset, sizeof c.VtxOffset);
    }
    // What the list covers: its vertices' bounding box.
    for (const ImDrawVert& v : list->VtxBuffer) {
      x0 = std::min(x0, v.pos.x);
      y0 = std::min(y0, v.pos.y);
      x1 = std::max(x1, v.pos.x);
      y1 = std::max(y1, v.pos.y);
    }
    s.hash = h;
    if (x1 > x0 && y1 > y0) s.bounds = {x0, y0, x1 - x0, y1 - y0};
    out.push_back(std::move(s));
  }
  return out;
}

bool ImGuiRenderer::fullRedrawNeeded(ImDrawData* data, int width, int height) {
  if (width != width_ || height != height_ || int(lists_.size()) != data->CmdListsCount)
    return true;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const char* owner = data->CmdLists[n]->_OwnerName;
    if (lists_[std::size_t(n)].owner != (owner ? owner : "")) return true;
  }
  return false;
}

void ImGuiRenderer::render(ImDrawData* data, unsigned framebuffer, int width, int height, bool full,
                           const Rect& live) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  std::vector<ListState> now = describe(data);
  if (full) {
    ImGui_ImplOpenGL3_RenderDrawData(data);
  } else {
    // Only the lists that changed or lie over the freshly drawn view.
    std::vector<ImDrawList*> redraw;
    int vertices = 0, indices = 0;
    for (int n = 0; n < data->CmdListsCount; ++n) {
      const ListState& s = now[std::size_t(n)];
      const bool changed = s.hash != lists_[std::size_t(n)].hash;
      if (changed || overlaps(s.bounds, live)) {
        redraw.push_back(data->CmdLists[n]);
        vertices += data->CmdLists[n]->VtxBuffer.Size;
        indices += data->CmdLists[n]->IdxBuffer.Size;
      }
    }
    if (!redraw.empty()) {
      ImDrawData part = *data;
      part.CmdLists = redraw.data();
      part.CmdListsCount = int(redraw.size());
      part.TotalVtxCount = vertices;
      part.TotalIdxCount = indices;
      ImGui_ImplOpenGL3_RenderDrawData(&part);
    }
  }
  lists_ = std::move(now);
  width_ = width;
  height_ = height;
}

}  // namespace gc
