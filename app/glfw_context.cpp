// GLFW window context.
#include "app/glfw_context.h"

#include <cstdlib>

#include <GLFW/glfw3.h>

namespace gc {

GlfwContext::GlfwContext(int width, int height, const std::string& title, bool visible) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw GlUnavailable("no display (DISPLAY is not set); for headless work use greencage render");
  if (!glfwInit()) throw GlUnavailable("GLFW could not initialise the display");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw GlUnavailable("GLFW could not open a window with OpenGL 3.3 core");
  }
}

GlfwContext::~GlfwContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::makeCurrent() { glfwMakeContextCurrent(window_); }

void* GlfwContext::procAddress(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

void GlfwContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void GlfwContext::swapBuffers() { glfwSwapBuffers(window_); }

void GlfwContext::setSwapInterval(int interval) { glfwSwapInterval(interval); }

void GlfwContext::wake() { glfwPostEmptyEvent(); }

void GlfwContext::pollEvents(double timeoutSeconds) {
  if (timeoutSeconds > 0.0)
    glfwWaitEventsTimeout(timeoutSeconds);
  else
    glfwPollEvents();
}

bool GlfwContext::closeRequested() const { return glfwWindowShouldClose(window_) != 0; }

void GlfwContext::clearCloseRequest() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

void GlfwContext::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

}  // namespace gc
