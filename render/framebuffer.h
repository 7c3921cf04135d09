// An offscreen framebuffer object (RGBA8 colour + 24-bit depth) that every frame is drawn into.
#pragma once

#include "core/io/image.h"

namespace gc {

class Framebuffer {
 public:
  /// Creates a width x height target; throws InvalidInput for a size of 0 or over the GL limit,
  /// GlError when incomplete. Needs a current context with GL loaded.
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind() const;
  int width() const { return width_; }
  int height() const { return height_; }
  unsigned handle() const { return fbo_; }
  /// The pixels, top row first.
  Image read() const;
  /// Copies the whole picture into framebuffer object `target` (0: the default one), which is
  /// `targetHeight` pixels high, with its top-left corner at (x, yTop) counted from the top.
  void blitTo(unsigned target, int x, int yTop, int targetHeight) const;
  /// The depth buffer's value (window depth in [0, 1]) at pixel (x, yTop) counted from the top;
  /// 1 outside the picture.
  float depthAt(int x, int yTop) const;
  /// Fills the colour with (r, g, b, a) in [0, 1] and the depth with 1.
  void clear(float r, float g, float b, float a) const;

 private:
  int width_, height_;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace gc
