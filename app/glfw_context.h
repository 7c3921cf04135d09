// The GLFW window as a GL context (the only place that knows GLFW): GL 3.3 core, for the editor and
// for windowed renders under a real display.
#pragma once

#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace gc {

class GlfwContext final : public GlContext {
 public:
  /// Opens a window of width x height (visible or hidden). Throws GlUnavailable when there is no
  /// display or no GL 3.3 core (the message points to `greencage render` for headless work).
  GlfwContext(int width, int height, const std::string& title, bool visible);
  ~GlfwContext() override;
  GlfwContext(const GlfwContext&) = delete;
  GlfwContext& operator=(const GlfwContext&) = delete;

  void makeCurrent() override;
  void* procAddress(const char* name) override;
  std::string backend() const override { return "glfw"; }

  GLFWwindow* window() const { return window_; }
  /// The window's framebuffer size in pixels (HiDPI aware).
  void framebufferSize(int& width, int& height) const;
  void swapBuffers();
  /// Vsync on (1) or off (0); call with the context current.
  void setSwapInterval(int interval);
  /// Processes pending window events, waiting up to `timeoutSeconds` for one (0: no wait).
  void pollEvents(double timeoutSeconds);
  /// Makes a waiting pollEvents() return now; may be called from any thread.
  static void wake();
  /// Whether the user asked to close the window (its close button); `clear` resets the request.
  bool closeRequested() const;
  void clearCloseRequest();
  void setTitle(const std::string& title);

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace gc
