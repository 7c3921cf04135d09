// GLFW callbacks to InputEvents.
#include "app/glfw_input.h"

#include <GLFW/glfw3.h>

namespace gc {

namespace {

GlfwInput* owner(GLFWwindow* w) {
  return static_cast<GlfwInput*>(glfwGetWindowUserPointer(w));
}

unsigned modifiersFromGlfw(int mods) {
  unsigned m = 0;
  if (mods & GLFW_MOD_SHIFT) m |= kModShift;
  if (mods & GLFW_MOD_CONTROL) m |= kModCtrl;
  if (mods & GLFW_MOD_ALT) m |= kModAlt;
  return m;
}

unsigned currentModifiers(GLFWwindow* w) {
  unsigned m = 0;
  if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
      glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    m |= kModShift;
  if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
      glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
    m |= kModCtrl;
  if (glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS ||
      glfwGetKey(w, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS)
    m |= kModAlt;
  return m;
}

/// Window coordinates to framebuffer pixels (they differ on HiDPI screens).
void toPixels(GLFWwindow* w, double& x, double& y) {
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  if (ww > 0 && wh > 0) {
    x *= double(fw) / ww;
    y *= double(fh) / wh;
  }
}

}  // namespace

Key keyFromGlfw(int k) {
  if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z) return Key(int(Key::A) + (k - GLFW_KEY_A));
  if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) return Key(int(Key::Num0) + (k - GLFW_KEY_0));
  if (k >= GLFW_KEY_KP_0 && k <= GLFW_KEY_KP_9) return Key(int(Key::Num0) + (k - GLFW_KEY_KP_0));
  if (k >= GLFW_KEY_F1 && k <= GLFW_KEY_F12) return Key(int(Key::F1) + (k - GLFW_KEY_F1));
  switch (k) {
    case GLFW_KEY_SPACE:
      return Key::Space;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      return Key::Enter;
    case GLFW_KEY_ESCAPE:
      return Key::Escape;
    case GLFW_KEY_TAB:
      return Key::Tab;
    case GLFW_KEY_BACKSPACE:
      return Key::Backspace;
    case GLFW_KEY_DELETE:
      return Key::Delete;
    case GLFW_KEY_LEFT:
      return Key::Left;
    case GLFW_KEY_RIGHT:
      return Key::Right;
    case GLFW_KEY_UP:
      return Key::Up;
    case GLFW_KEY_DOWN:
      return Key::Down;
    case GLFW_KEY_HOME:
      return Key::Home;
    case GLFW_KEY_END:
      return Key::End;
    case GLFW_KEY_PAGE_UP:
      return Key::PageUp;
    case GLFW_KEY_PAGE_DOWN:
      return Key::PageDown;
    case GLFW_KEY_INSERT:
      return Key::Insert;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      return Key::Minus;
    case GLFW_KEY_EQUAL:
      return Key::Equal;
    case GLFW_KEY_PERIOD:
    case GLFW_KEY_KP_DECIMAL:
      return Key::Period;
    case GLFW_KEY_COMMA:
      return Key::Comma;
    case GLFW_KEY_SLASH:
      return Key::Slash;
    case GLFW_KEY_LEFT_SHIFT:
      return Key::LeftShift;
    case GLFW_KEY_RIGHT_SHIFT:
      return Key::RightShift;
    case GLFW_KEY_LEFT_CONTROL:
      return Key::LeftControl;
    case GLFW_KEY_RIGHT_CONTROL:
      return Key::RightControl;
    case GLFW_KEY_LEFT_ALT:
      return Key::LeftAlt;
    case GLFW_KEY_RIGHT_ALT:
      return Key::RightAlt;
    default:
      return Key::Unknown;
  }
}

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    toPixels(w, x, y);
    InputEvent e;
    e.type = InputEvent::Type::MouseMove;
    e.x = x;
    e.y = y;
    e.modifiers = currentModifiers(w);
    owner(w)->push(e);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    InputEvent e;
    e.type = action == GLFW_PRESS ? InputEvent::Type::MouseDown : InputEvent::Type::MouseUp;
    e.button = button == GLFW_MOUSE_BUTTON_RIGHT    ? MouseButton::Right
               : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                                                    : MouseButton::Left;
    e.modifiers = modifiersFromGlfw(mods);
    owner(w)->push(e);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double dx, double dy) {
    InputEvent e;
    e.type = InputEvent::Type::Scroll;
    e.x = dx;
    e.y = dy;
    owner(w)->push(e);
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    const Key k = keyFromGlfw(key);
    if (k == Key::Unknown) return;
    InputEvent e;
    e.type = action == GLFW_RELEASE ? InputEvent::Type::KeyUp : InputEvent::Type::KeyDown;
    e.key = k;
    e.modifiers = modifiersFromGlfw(mods);
    owner(w)->push(e);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned codepoint) {
    InputEvent e;
    e.type = InputEvent::Type::Char;
    e.codepoint = codepoint;
    owner(w)->push(e);
  });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    InputEvent e;
    e.type = InputEvent::Type::Drop;
    for (int i = 0; i < count; ++i) e.paths.emplace_back(paths[i]);
    owner(w)->push(e);
  });
}

GlfwInput::~GlfwInput() {
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetKeyCallback(window_, nullptr);
  glfwSetCharCallback(window_, nullptr);
  glfwSetDropCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

std::vector<InputEvent> GlfwInput::take() {
  std::vector<InputEvent> out;
  out.swap(events_);
  return out;
}

float GlfwInput::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0.0f ? x : 1.0f;
}

}  // namespace gc
