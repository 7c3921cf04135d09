// Shared by the render tests: a headless GL context (or a skip message), and pixel comparison.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/io/image.h"
#include "render/gl_context.h"

namespace gc::test {

/// A headless context with GL loaded (`rendererString` receives what loadGl returned), or null
/// after a WARN saying why; a test then returns (render tests skip only without any context).
inline std::unique_ptr<GlContext> headlessContextOrSkip(std::string* rendererString = nullptr) {
  std::unique_ptr<GlContext> ctx;
  try {
    ctx = createHeadlessContext("auto");
  } catch (const GlUnavailable& e) {
    WARN("skipped: no GL context can be created: " << e.what());
    return nullptr;
  }
  const std::string renderer = loadGl(*ctx);
  if (rendererString) *rendererString = renderer;
  return ctx;
}

/// The largest channel difference of pixel (x, y) between two images of the same size.
inline int pixelDifference(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])));
  return d;
}

/// How many pixels differ by more than `tolerance` in some channel.
inline std::size_t differingPixels(const Image& a, const Image& b, int tolerance) {
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += pixelDifference(a, b, x, y) > tolerance ? 1 : 0;
  return n;
}

}  // namespace gc::test
