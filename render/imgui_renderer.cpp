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

/// Whether the rectangles share more than `fringe` pixels across (anti-aliasing fringes do not
/// count).
bool overlaps(const ImGuiRenderer::Rect& a, const ImGuiRenderer::Rect& b, float fringe = 1.0f) {
  const float f = fringe;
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
    // What the list covers: each command's triangles within its clip rectangle (a window's items
    // scrolled partly out of it have vertices beyond it), united.
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const ImDrawCmd& c : list->CmdBuffer) {
      h = fnv1a(h, &c.ClipRect, sizeof c.ClipRect);
      h = fnv1a(h, &c.TextureId, sizeof c.TextureId);
      h = fnv1a(h, &c.ElemCount, sizeof c.ElemCount);
      h = fnv1a(h, &c.IdxOffset, sizeof c.IdxOffset);
      h = fnv1a(h, &c.VtxOffset, sizeof c.VtxOffset);
      if (c.UserCallback || c.ElemCount == 0) continue;
      float cx0 = 1e30f, cy0 = 1e30f, cx1 = -1e30f, cy1 = -1e30f;
      for (unsigned i = c.IdxOffset; i < c.IdxOffset + c.ElemCount; ++i) {
        const ImDrawVert& v = list->VtxBuffer[int(c.VtxOffset + list->IdxBuffer[int(i)])];
        cx0 = std::min(cx0, v.pos.x);
        cy0 = std::min(cy0, v.pos.y);
        cx1 = std::max(cx1, v.pos.x);
        cy1 = std::max(cy1, v.pos.y);
      }
      cx0 = std::max(cx0, c.ClipRect.x);
      cy0 = std::max(cy0, c.ClipRect.y);
      cx1 = std::min(cx1, c.ClipRect.z);
      cy1 = std::min(cy1, c.ClipRect.w);
      if (cx1 <= cx0 || cy1 <= cy0) continue;
      x0 = std::min(x0, cx0);
      y0 = std::min(y0, cy0);
      x1 = std::max(x1, cx1);
      y1 = std::max(y1, cy1);
    }
    s.hash = h;
    if (x1 > x0 && y1 > y0) s.bounds = {x0, y0, x1 - x0, y1 - y0};
    out.push_back(std::move(s));
  }
  return out;
}

bool ImGuiRenderer::fullRedrawNeeded(ImDrawData* data, int width, int height) {
  described_ = describe(data);
  describedData_ = data;
  if (width != width_ || height != height_ || lists_.size() != described_.size()) return true;
  for (std::size_t n = 0; n < described_.size(); ++n)
    if (lists_[n].owner != described_[n].owner) return true;
  // A changed list drawn again over the kept pixels of another (a dialog over the panels) would
  // blend its translucent parts over what it drew there last frame: everything is drawn afresh.
  // Neighbours sharing an anti-aliased edge (a pixel on each side) do not count.
  for (std::size_t n = 0; n < described_.size(); ++n) {
    if (described_[n].hash == lists_[n].hash) continue;
    for (std::size_t m = 0; m < described_.size(); ++m)
      if (m != n && overlaps(described_[n].bounds, described_[m].bounds, 2.0f)) return true;
  }
  return false;
}

void ImGuiRenderer::render(ImDrawData* data, unsigned framebuffer, int width, int height, bool full,
                           const Rect& live) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  std::vector<ListState> now = data == describedData_ ? std::move(described_) : describe(data);
  describedData_ = nullptr;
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
