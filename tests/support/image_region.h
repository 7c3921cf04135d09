// Shared by tests that compare pictures without GL: a rectangle of an image, and a per-pixel
// comparison with the golden-image rule (a channel tolerance, a small share of pixels beyond it).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/util/errors.h"
#include "core/io/image.h"

namespace gc::test {

/// A rectangle of an image in pixels, top-down like Image: columns [x, x + width), rows
/// [y, y + height).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The pixels of `rect` in `image` as an image of its own; InvalidInput when the rectangle does
/// not lie inside the image.
inline Image crop(const Image& image, const PixelRect& rect) {
  if (rect.x < 0 || rect.y < 0 || rect.width <= 0 || rect.height <= 0 ||
      rect.x + rect.width > image.width || rect.y + rect.height > image.height)
    throw InvalidInput("crop: the rectangle " + std::to_string(rect.width) + "x" +
                       std::to_string(rect.height) + "+" + std::to_string(rect.x) + "+" +
                       std::to_string(rect.y) + " is not inside the " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
  Image out(rect.width, rect.height);
  for (int y = 0; y < rect.height; ++y)
    std::copy_n(image.pixel(rect.x, rect.y + y), std::size_t(rect.width) * 4, out.pixel(0, y));
  return out;
}

/// How two images of the same size differ.
struct ImageDifference {
  std::size_t differing = 0;  ///< pixels with some channel off by more than the tolerance
  std::size_t pixels = 0;     ///< pixels compared
  int worst = 0;              ///< the largest channel difference, 0..255
  Image diff;                 ///< white where equal, greyer within the tolerance, red beyond it
  /// The share of pixels beyond the tolerance, in [0, 1].
  double differingFraction() const { return pixels ? double(differing) / double(pixels) : 0.0; }
};

/// Compares two RGBA8 images of the same size channel by channel (InvalidInput when the sizes
/// differ); `tolerance` in 0..255.
inline ImageDifference compareImages(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height)
    throw InvalidInput("compareImages: a " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + " image against a " + std::to_string(b.width) +
                       "x" + std::to_string(b.height) + " one");
  ImageDifference d;
  d.diff = Image(a.width, a.height);
  d.pixels = std::size_t(a.width) * std::size_t(a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int worst = 0;
      for (int k = 0; k < 4; ++k)
        worst = std::max(worst, std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])));
      d.worst = std::max(d.worst, worst);
      if (worst > tolerance) ++d.differing;
      std::uint8_t* p = d.diff.pixel(x, y);
      const std::uint8_t grey = std::uint8_t(255 - std::min(255, worst * 8));
      p[0] = worst > tolerance ? 255 : grey;
      p[1] = p[2] = worst > tolerance ? 0 : grey;
      p[3] = 255;
    }
  return d;
}

/// The golden-image rule of the render tests: per channel within 8/255, at most 0.2% of the
/// pixels beyond (edge rasterisation differs a little between GL implementations).
constexpr int kGoldenTolerance = 8;
constexpr double kGoldenMaxDifferingFraction = 0.002;

/// Whether two pictures are the same picture by the golden rule.
inline bool sameByGoldenRule(const ImageDifference& d) {
  return d.differingFraction() <= kGoldenMaxDifferingFraction;
}

}  // namespace gc::test
