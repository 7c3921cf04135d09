// Feeds the editor's input events to Dear ImGui (1.86's io.MousePos / MouseDown / KeysDown API).
#pragma once

#include <array>

#include "ui/input_event.h"

namespace gc {

/// Keeps ImGui's input state from InputEvents. A press and release that arrive within one frame
/// still show ImGui one frame with the button (or key) down, so no click is lost.
class ImGuiInput {
 public:
  /// Sets the key map of the current ImGui context (Key values index io.KeysDown).
  ImGuiInput();
  void apply(const InputEvent& event);
  /// Call before ImGui::NewFrame(): the display size in pixels and the seconds since the last
  /// frame.
  void beginFrame(int width, int height, double deltaSeconds);

 private:
  std::array<bool, 5> mouseDown_{}, mouseLatch_{};
  std::array<bool, int(Key::Count)> keyDown_{}, keyLatch_{};
  unsigned modifiers_ = 0;
};

}  // namespace gc
