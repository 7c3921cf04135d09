// GLFW window events turned into the editor's InputEvents (keys, mouse in framebuffer pixels,
// scrolling, characters, dropped files).
#pragma once

#include <vector>

#include "ui/input_event.h"

struct GLFWwindow;

namespace gc {

/// Installs callbacks on `window` that queue InputEvents; take() hands them over once per frame.
class GlfwInput {
 public:
  explicit GlfwInput(GLFWwindow* window);
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  std::vector<InputEvent> take();
  /// The window content scale (HiDPI), for the UI's size.
  float contentScale() const;

  // Used by the GLFW callbacks.
  void push(const InputEvent& e) { events_.push_back(e); }
  GLFWwindow* window() const { return window_; }

 private:
  GLFWwindow* window_;
  std::vector<InputEvent> events_;
};

/// The editor's key for a GLFW key code (Key::Unknown when it has none).
Key keyFromGlfw(int glfwKey);

}  // namespace gc
