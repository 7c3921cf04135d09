// EGL surfaceless headless context (EGL_PLATFORM_SURFACELESS_MESA), opened at run time.
#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "render/gl_context.h"

namespace gc {
namespace {

class EglContext final : public GlContext {
 public:
  EglContext() {
    lib_ = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) throw GlUnavailable("EGL: libEGL.so.1 not found (apt-get install libegl1)");
    getProc_ = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(lib_, "eglGetProcAddress"));
    if (!getProc_) fail("eglGetProcAddress missing");
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        getProc_("eglGetPlatformDisplayEXT"));
    auto initialize = load<PFNEGLINITIALIZEPROC>("eglInitialize");
    auto bindApi = load<PFNEGLBINDAPIPROC>("eglBindAPI");
    auto chooseConfig = load<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
    auto createContext = load<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
    makeCurrent_ = load<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
    destroyContext_ = load<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
    terminate_ = load<PFNEGLTERMINATEPROC>("eglTerminate");
    if (!getPlatformDisplay) fail("eglGetPlatformDisplayEXT missing");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !initialize(display_, &major, &minor))
      fail("no surfaceless display");
    if (!bindApi(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                    EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!chooseConfig(display_, configAttribs, &config, 1, &count) || count == 0) {
      const EGLint anyConfig[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      if (!chooseConfig(display_, anyConfig, &config, 1, &count) || count == 0)
        fail("no OpenGL config");
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = createContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
    if (context_ == EGL_NO_CONTEXT) fail("could not create a 3.3 core context");
  }
  ~EglContext() override {
    if (context_ != EGL_NO_CONTEXT) destroyContext_(display_, context_);
    if (display_ != EGL_NO_DISPLAY) terminate_(display_);
    dlclose(lib_);
  }
  void makeCurrent() override {
    if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlUnavailable("EGL: eglMakeCurrent failed");
  }
  void* procAddress(const char* name) override {
    return reinterpret_cast<void*>(getProc_(name));
  }
  std::string backend() const override { return "egl"; }

 private:
  template <typename F>
  F load(const char* name) {
    F f = reinterpret_cast<F>(dlsym(lib_, name));
    if (!f) fail(std::string(name) + " missing");
    return f;
  }
  [[noreturn]] void fail(const std::string& why) {
    if (terminate_ && display_ != EGL_NO_DISPLAY) terminate_(display_);
    dlclose(lib_);
    throw GlUnavailable("EGL: " + why);
  }
  void* lib_ = nullptr;
  PFNEGLGETPROCADDRESSPROC getProc_ = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent_ = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext_ = nullptr;
  PFNEGLTERMINATEPROC terminate_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace gc
