// The shape mask of a picture: alpha against a threshold, or colour against the border's median.
#include "core/cagegen/picture_shape.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/util/errors.h"

namespace gc {

namespace {

/// Per channel, the median of the picture's outermost pixels (each counted once).
std::array<int, 3> medianBorderColour(const Image& picture) {
  std::array<std::array<std::size_t, 256>, 3> histogram{};
  std::size_t count = 0;
  const auto add = [&](int x, int y) {
    const std::uint8_t* p = picture.pixel(x, y);
    for (int k = 0; k < 3; ++k) ++histogram[k][p[k]];
    ++count;
  };
  const int w = picture.width, h = picture.height;
  for (int x = 0; x < w; ++x) {
    add(x, 0);
    if (h > 1) add(x, h - 1);
  }
  for (int y = 1; y + 1 < h; ++y) {
    add(0, y);
    if (w > 1) add(w - 1, y);
  }
  std::array<int, 3> median{};
  for (int k = 0; k < 3; ++k) {
    std::size_t below = 0;
    int value = 0;
    while (value < 255 && (below + histogram[k][std::size_t(value)]) * 2 <= count)
      below += histogram[k][std::size_t(value++)];
    median[k] = value;
  }
  return median;
}

}  // namespace

PictureShape pictureShape(const Image& picture, const PictureShapeOptions& options) {
  if (picture.width <= 0 || picture.height <= 0)
    throw InvalidInput("picture cage: the picture has no pixels (" +
                       std::to_string(picture.width) + " x " + std::to_string(picture.height) +
                       ")");
  if (picture.rgba.size() != std::size_t(picture.width) * std::size_t(picture.height) * 4)
    throw InvalidInput("picture cage: the picture's pixel data does not match its size");
  if (options.alphaThreshold < 1 || options.alphaThreshold > 255)
    throw InvalidInput("picture cage: the alpha threshold must be 1..255, got " +
                       std::to_string(options.alphaThreshold));
  if (options.colourTolerance < 0 || options.colourTolerance > 254)
    throw InvalidInput("picture cage: the colour tolerance must be 0..254, got " +
                       std::to_string(options.colourTolerance));

  PictureShape shape;
  shape.width = picture.width;
  shape.height = picture.height;
  const std::size_t n = std::size_t(picture.width) * std::size_t(picture.height);
  shape.mask.assign(n, 0);
  bool alpha = options.source == PictureShapeSource::Alpha;
  if (options.source == PictureShapeSource::Automatic)
    for (std::size_t i = 0; i < n && !alpha; ++i) alpha = picture.rgba[4 * i + 3] < 255;
  shape.fromAlpha = alpha;
  if (alpha) {
    const int threshold = options.alphaThreshold;
    for (std::size_t i = 0; i < n; ++i) shape.mask[i] = picture.rgba[4 * i + 3] >= threshold;
  } else {
    shape.borderColour = medianBorderColour(picture);
    const int tolerance = options.colourTolerance;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* p = &picture.rgba[4 * i];
      int difference = 0;
      for (int k = 0; k < 3; ++k)
        difference = std::max(difference, std::abs(int(p[k]) - shape.borderColour[std::size_t(k)]));
      shape.mask[i] = difference > tolerance;
    }
  }
  shape.pixelCount = std::size_t(std::count(shape.mask.begin(), shape.mask.end(), 1));
  return shape;
}

}  // namespace gc
