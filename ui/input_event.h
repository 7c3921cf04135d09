// Input events of the editor (mouse, keys, text, dropped files), independent of the window system:
// GLFW callbacks and input scripts both produce them, and the editor reacts to them one way.
#pragma once

#include <string>
#include <vector>

namespace gc {

/// Keys the editor knows. Letters and digits map to themselves so that key names stay readable.
enum class Key : int {
  Unknown = 0,
  // 'A'..'Z' and '0'..'9' are their ASCII codes.
  A = 'A', B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
  Num0 = '0', Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
  Space = ' ',
  Enter = 256, Escape, Tab, Backspace, Delete, Left, Right, Up, Down, Home, End, PageUp, PageDown,
  Insert, Minus, Equal, Period, Comma, Slash,
  F1 = 300, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
  LeftShift = 340, RightShift, LeftControl, RightControl, LeftAlt, RightAlt,
  Count = 360,
};

/// Modifier bits.
enum Modifier : unsigned { kModShift = 1u, kModCtrl = 2u, kModAlt = 4u };

enum class MouseButton : int { Left = 0, Right = 1, Middle = 2 };

struct InputEvent {
  enum class Type { MouseMove, MouseDown, MouseUp, Scroll, KeyDown, KeyUp, Char, Drop };
  Type type = Type::MouseMove;
  double x = 0.0, y = 0.0;      ///< MouseMove: window pixels from the top-left; Scroll: offsets
  MouseButton button = MouseButton::Left;
  Key key = Key::Unknown;
  unsigned modifiers = 0;       ///< Modifier bits held (mouse and key events)
  unsigned codepoint = 0;       ///< Char: the Unicode character typed
  std::vector<std::string> paths;  ///< Drop: the files dropped
};

}  // namespace gc
