// The small GL-context interface (GLFW window, OSMesa, EGL surfaceless) and headless creation.
#pragma once

#include <memory>
#include <string>

#include "core/util/errors.h"

namespace gc {

/// No OpenGL context could be created; the message says what to install (exit status 3).
class GlUnavailable : public Error {
 public:
  using Error::Error;
};

/// A GL failure after a context exists (shader compile error, incomplete framebuffer, ...).
class GlError : public Error {
 public:
  using Error::Error;
};

/// An OpenGL 3.3 core context. The renderer draws into its own framebuffer objects, so a context
/// needs no default framebuffer of a particular size.
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  /// The address of a GL entry point (for the loader).
  virtual void* procAddress(const char* name) = 0;
  /// "osmesa", "egl" or "glfw".
  virtual std::string backend() const = 0;
};

/// Makes `context` current and loads every GL entry point through it; returns the renderer string
/// (GL_RENDERER, GL_VERSION). Throws GlUnavailable when GL 3.3 core is not available.
std::string loadGl(GlContext& context);

/// Blocks until the current context has finished every GL command given so far (glFinish), so
/// that CPU timings of a frame's parts include their GPU work.
void waitForGl();

/// Opens a headless context: backend "osmesa", "egl" or "auto" (OSMesa first, then EGL). Throws
/// GlUnavailable naming what to install when none works, InvalidInput for an unknown backend.
std::unique_ptr<GlContext> createHeadlessContext(const std::string& backend);

/// Backend constructors (throw GlUnavailable with the reason).
std::unique_ptr<GlContext> createOsMesaContext();
std::unique_ptr<GlContext> createEglContext();

}  // namespace gc
