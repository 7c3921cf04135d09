// GL loading through the current context, and the headless backend choice.
#include "render/gl_context.h"

#include "render/gl.h"

namespace gc {

std::string loadGl(GlContext& context) {
  context.makeCurrent();
  const int version = gladLoadGLUserPtr(
      [](void* ctx, const char* name) {
        return reinterpret_cast<GLADapiproc>(static_cast<GlContext*>(ctx)->procAddress(name));
      },
      &context);
  if (version == 0) throw GlUnavailable("could not load the OpenGL entry points (" + context.backend() + ")");
  if (GLAD_VERSION_MAJOR(version) < 3 || (GLAD_VERSION_MAJOR(version) == 3 && GLAD_VERSION_MINOR(version) < 3))
    throw GlUnavailable("OpenGL 3.3 core is needed; " + context.backend() + " offers " +
                        std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                        std::to_string(GLAD_VERSION_MINOR(version)));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* ver = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", " + (ver ? ver : "?");
}

std::unique_ptr<GlContext> createHeadlessContext(const std::string& backend) {
  if (backend == "osmesa") return createOsMesaContext();
  if (backend == "egl") return createEglContext();
  if (backend != "auto")
    throw InvalidInput("--gl-backend: unknown backend '" + backend + "' (auto, osmesa, egl)");
  std::string reasons;
  try {
    return createOsMesaContext();
  } catch (const GlUnavailable& e) {
    reasons = e.what();
  }
  try {
    return createEglContext();
  } catch (const GlUnavailable& e) {
    reasons += "; ";
    reasons += e.what();
  }
  throw GlUnavailable("no OpenGL 3.3 context could be created (" + reasons +
                      "); install libosmesa6 or libegl1 with Mesa: apt-get install libosmesa6 "
                      "libegl-mesa0");
}

void waitForGl() { glFinish(); }

}  // namespace gc
