// Input events reach ImGui's io state; a press and release within one frame still show ImGui one
// frame with the button or key down, so fast clicks (and scripted ones) are not lost.
#include <imgui.h>

#include <catch2/catch.hpp>

#include "ui/imgui_input.h"

namespace {

/// An ImGui context for the test's lifetime (no renderer needed: frames are never drawn).
struct Context {
  Context() {
    ImGui::CreateContext();
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~Context() { ImGui::DestroyContext(); }
};

gc::InputEvent event(gc::InputEvent::Type type) {
  gc::InputEvent e;
  e.type = type;
  return e;
}

}  // namespace

TEST_CASE("a click within one frame is seen by ImGui for one frame", "[ui][imgui-input]") {
  Context context;
  gc::ImGuiInput input;
  ImGuiIO& io = ImGui::GetIO();
  gc::InputEvent move = event(gc::InputEvent::Type::MouseMove);
  move.x = 12.5;
  move.y = 40.0;
  input.apply(move);
  input.apply(event(gc::InputEvent::Type::MouseDown));
  input.apply(event(gc::InputEvent::Type::MouseUp));
  input.beginFrame(640, 480, 1.0 / 60.0);
  CHECK(io.MousePos.x == 12.5f);
  CHECK(io.MousePos.y == 40.0f);
  CHECK(io.MouseDown[0]);
  CHECK(io.DisplaySize.x == 640.0f);
  input.beginFrame(640, 480, 1.0 / 60.0);
  CHECK_FALSE(io.MouseDown[0]);
}

TEST_CASE("keys, modifiers and characters reach ImGui", "[ui][imgui-input]") {
  Context context;
  gc::ImGuiInput input;
  ImGuiIO& io = ImGui::GetIO();
  CHECK(io.KeyMap[ImGuiKey_Enter] == int(gc::Key::Enter));
  CHECK(io.KeyMap[ImGuiKey_Z] == int(gc::Key::Z));
  gc::InputEvent down = event(gc::InputEvent::Type::KeyDown);
  down.key = gc::Key::Z;
  down.modifiers = gc::kModCtrl | gc::kModShift;
  input.apply(down);
  input.beginFrame(100, 100, 0.0);
  CHECK(io.KeysDown[int(gc::Key::Z)]);
  CHECK(io.KeyCtrl);
  CHECK(io.KeyShift);
  CHECK_FALSE(io.KeyAlt);
  CHECK(io.DeltaTime > 0.0f);  // never zero, which ImGui refuses
  gc::InputEvent up = event(gc::InputEvent::Type::KeyUp);
  up.key = gc::Key::Z;
  input.apply(up);
  input.beginFrame(100, 100, 0.0);
  CHECK_FALSE(io.KeysDown[int(gc::Key::Z)]);
  CHECK_FALSE(io.KeyCtrl);
  // A key pressed and released between two frames is down for one.
  input.apply(down);
  input.apply(up);
  input.beginFrame(100, 100, 0.0);
  CHECK(io.KeysDown[int(gc::Key::Z)]);
  input.beginFrame(100, 100, 0.0);
  CHECK_FALSE(io.KeysDown[int(gc::Key::Z)]);
  // Characters go to ImGui's input queue.
  gc::InputEvent ch = event(gc::InputEvent::Type::Char);
  ch.codepoint = 'g';
  input.apply(ch);
  REQUIRE(io.InputQueueCharacters.Size == 1);
  CHECK(io.InputQueueCharacters[0] == 'g');
}
