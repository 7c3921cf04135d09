// RGBA8 images: reading PNG/JPEG and writing PNG (through stb), for 2D scenes and screenshots.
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

/// Decodes PNG or JPEG bytes as RGBA8; `name` (a path) starts every message. InvalidInput when
/// the bytes are not a readable image.
Image decodeImage(std::string_view bytes, const std::string& name);

/// Reads a PNG or JPEG file as RGBA8; IoError when unreadable, InvalidInput when not an image.
Image readImageFile(const std::string& path);

/// PNG bytes of the image.
std::string encodePng(const Image& image);

/// Writes the image as PNG atomically.
void writePngFile(const std::string& path, const Image& image);

}  // namespace gc
