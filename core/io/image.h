// RGBA8 images: reading PNG (libspng) and JPEG (libjpeg-turbo), writing PNG (stb), downscaling.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gc {

/// Top-down RGBA8 pixels: pixel (x, y) at rgba[4 * (y * width + x)], row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) { return &rgba[4 * (std::size_t(y) * width + x)]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (std::size_t(y) * width + x)]; }
};

/// The most pixels a decoded picture may have (2^28: 1 GiB of RGBA8); larger ones are refused
/// from their header, before decoding.
constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 28;

/// Decodes PNG or JPEG bytes as RGBA8; `name` (a path) starts every message. InvalidInput when
/// the bytes are not a readable image or it has more than kMaxImagePixels pixels.
Image decodeImage(std::string_view bytes, const std::string& name);

/// Reads a PNG or JPEG file as RGBA8; IoError when unreadable, InvalidInput when not an image
/// (refused from its first block when the signature is wrong, so /dev/zero is not read on).
Image readImageFile(const std::string& path);

/// The whole factor downscaleImage scales by so that neither side is more than `maxSide` (>= 1).
int downscaleFactor(int width, int height, int maxSide);

/// The image scaled down by downscaleFactor(width, height, maxSide) with a box filter: each
/// output pixel averages a factor x factor block (clipped at the right and bottom edges), colour
/// weighted by alpha so that transparent pixels do not darken edges. A copy when it already fits.
Image downscaleImage(const Image& image, int maxSide);

/// PNG bytes of the image.
std::string encodePng(const Image& image);

/// Writes the image as PNG atomically.
void writePngFile(const std::string& path, const Image& image);

}  // namespace gc
