// Input events to ImGui's io state.
#include "ui/imgui_input.h"

#include <imgui.h>

namespace gc {

ImGuiInput::ImGuiInput() {
  ImGuiIO& io = ImGui::GetIO();
  const std::pair<ImGuiKey_, Key> map[] = {
      {ImGuiKey_Tab, Key::Tab},
      {ImGuiKey_LeftArrow, Key::Left},
      {ImGuiKey_RightArrow, Key::Right},
      {ImGuiKey_UpArrow, Key::Up},
      {ImGuiKey_DownArrow, Key::Down},
      {ImGuiKey_PageUp, Key::PageUp},
      {ImGuiKey_PageDown, Key::PageDown},
      {ImGuiKey_Home, Key::Home},
      {ImGuiKey_End, Key::End},
      {ImGuiKey_Insert, Key::Insert},
      {ImGuiKey_Delete, Key::Delete},
      {ImGuiKey_Backspace, Key::Backspace},
      {ImGuiKey_Space, Key::Space},
      {ImGuiKey_Enter, Key::Enter},
      {ImGuiKey_Escape, Key::Escape},
      {ImGuiKey_KeyPadEnter, Key::Enter},
      {ImGuiKey_A, Key::A},
      {ImGuiKey_C, Key::C},
      {ImGuiKey_V, Key::V},
      {ImGuiKey_X, Key::X},
      {ImGuiKey_Y, Key::Y},
      {ImGuiKey_Z, Key::Z},
  };
  for (const auto& [imguiKey, key] : map) io.KeyMap[imguiKey] = int(key);
}

void ImGuiInput::apply(const InputEvent& e) {
  ImGuiIO& io = ImGui::GetIO();
  const int b = int(e.button);
  const int k = int(e.key);
  switch (e.type) {
    case InputEvent::Type::MouseMove:
      io.MousePos = ImVec2(float(e.x), float(e.y));
      break;
    case InputEvent::Type::MouseDown:
      if (b >= 0 && b < 5) mouseDown_[b] = mouseLatch_[b] = true;
      modifiers_ = e.modifiers;
      break;
    case InputEvent::Type::MouseUp:
      if (b >= 0 && b < 5) mouseDown_[b] = false;
      modifiers_ = e.modifiers;
      break;
    case InputEvent::Type::Scroll:
      io.MouseWheelH += float(e.x);
      io.MouseWheel += float(e.y);
      break;
    case InputEvent::Type::KeyDown:
      if (k > 0 && k < int(Key::Count)) keyDown_[k] = keyLatch_[k] = true;
      modifiers_ = e.modifiers;
      break;
    case InputEvent::Type::KeyUp:
      if (k > 0 && k < int(Key::Count)) keyDown_[k] = false;
      modifiers_ = e.modifiers;
      break;
    case InputEvent::Type::Char:
      if (e.codepoint > 0 && e.codepoint < 0x10000) io.AddInputCharacter(e.codepoint);
      break;
    case InputEvent::Type::Drop:
      break;
  }
}

void ImGuiInput::beginFrame(int width, int height, double deltaSeconds) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = float(deltaSeconds > 1e-6 ? deltaSeconds : 1e-6);
  for (int b = 0; b < 5; ++b) {
    io.MouseDown[b] = mouseDown_[b] || mouseLatch_[b];
    mouseLatch_[b] = false;
  }
  for (int k = 0; k < int(Key::Count); ++k) {
    io.KeysDown[k] = keyDown_[k] || keyLatch_[k];
    keyLatch_[k] = false;
  }
  io.KeyShift = (modifiers_ & kModShift) != 0;
  io.KeyCtrl = (modifiers_ & kModCtrl) != 0;
  io.KeyAlt = (modifiers_ & kModAlt) != 0;
}

}  // namespace gc
