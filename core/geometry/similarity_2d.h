// A 2D similarity without rotation, p -> scale * p + offset: a uniform scale and a translation
// (fitting cages to pictures and placing pictures in the world).
#pragma once

#include <glm/glm.hpp>

namespace gc {

/// p -> scale * p + offset, scale > 0.
struct Similarity2 {
  double scale = 1.0;
  glm::dvec2 offset{0.0};

  glm::dvec2 apply(const glm::dvec2& p) const { return scale * p + offset; }
  /// The similarity that undoes this one: inverse().apply(apply(p)) == p up to rounding.
  Similarity2 inverse() const { return {1.0 / scale, -offset / scale}; }
  /// This one after `first`: p -> apply(first.apply(p)).
  Similarity2 after(const Similarity2& first) const {
    return {scale * first.scale, scale * first.offset + offset};
  }
  bool isIdentity() const { return scale == 1.0 && offset == glm::dvec2(0.0); }
  bool operator==(const Similarity2& o) const { return scale == o.scale && offset == o.offset; }
  bool operator!=(const Similarity2& o) const { return !(*this == o); }
};

}  // namespace gc
