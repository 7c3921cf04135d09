// The shape in a picture, for the cage generated around it: the pixels whose alpha reaches a
// threshold or, in a picture without transparency, whose colour differs from the border's.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/io/image.h"

namespace gc {

/// Where a picture's shape comes from.
enum class PictureShapeSource {
  Automatic,  ///< Alpha when some pixel has alpha below 255, else Colour
  Alpha,      ///< pixels whose alpha is at least the threshold
  Colour,     ///< pixels whose colour differs from the border's by more than the tolerance
};

/// How the shape is told from the background.
struct PictureShapeOptions {
  PictureShapeSource source = PictureShapeSource::Automatic;
  int alphaThreshold = 128;  ///< 1..255: a pixel with alpha >= this is shape (Alpha)
  /// 0..254: a pixel is shape when one of its red, green, blue differs from the border colour's by
  /// more than this (Colour); 32 passes over JPEG noise and soft shadows of a plain background.
  int colourTolerance = 32;
};

/// The shape of a picture as a mask over its pixels.
struct PictureShape {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> mask;  ///< width * height, 1 for shape, row 0 at the top (as Image)
  bool fromAlpha = false;          ///< the shape came from alpha (else from colour)
  /// The border colour (Colour only): per channel, the median over the picture's outermost pixels.
  std::array<int, 3> borderColour{{0, 0, 0}};
  std::size_t pixelCount = 0;  ///< pixels in the shape

  bool at(int x, int y) const { return mask[std::size_t(y) * width + x] != 0; }
};

/// The shape of `picture` as `options` tell it. InvalidInput for an empty or inconsistent
/// picture or options out of range; an empty or all-covering shape is not an error here.
PictureShape pictureShape(const Image& picture, const PictureShapeOptions& options);

}  // namespace gc
