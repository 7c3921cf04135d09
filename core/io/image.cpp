// Image reading (libspng, libjpeg-turbo), PNG writing through Debian's stb, box-filter downscaling.
#include "core/io/image.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>

#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/util/errors.h"
#include "core/io/image_decoders.h"

namespace gc {

void checkImageSize(std::uint64_t width, std::uint64_t height, const std::string& name) {
  if (width == 0 || height == 0) throw InvalidInput(name + ": the picture has no pixels");
  // Each side below 2^31 keeps int sizes valid; the product is then exact in 64 bits.
  if (width >= (std::uint64_t{1} << 31) || height >= (std::uint64_t{1} << 31) ||
      width * height > kMaxImagePixels)
    throw InvalidInput(name + ": the picture is " + std::to_string(width) + " x " +
                       std::to_string(height) + " pixels, more than the " +
                       std::to_string(kMaxImagePixels) + " (" +
                       std::to_string(kMaxImagePixels * 4 >> 20) + " MiB of RGBA) GreenCage reads");
}

Image decodeImage(std::string_view bytes, const std::string& name) {
  if (isPng(bytes)) return decodePng(bytes, name);
  if (isJpeg(bytes)) return decodeJpeg(bytes, name);
  throw InvalidInput(name + ": not a PNG or JPEG image");
}

Image readImageFile(const std::string& path) {
  ReadChecks checks;
  checks.first = [&](std::string_view first) {
    if (!isPng(first) && !isJpeg(first)) throw InvalidInput(path + ": not a PNG or JPEG image");
    return FileNeeds{};
  };
  return decodeImage(readCheckedFile(path, checks), path);
}

int downscaleFactor(int width, int height, int maxSide) {
  if (maxSide < 1) maxSide = 1;
  const int side = std::max(width, height);
  return side <= maxSide ? 1 : (side + maxSide - 1) / maxSide;
}

Image downscaleImage(const Image& image, int maxSide) {
  const int k = downscaleFactor(image.width, image.height, maxSide);
  if (k == 1) return image;
  Image out((image.width + k - 1) / k, (image.height + k - 1) / k);
  for (int oy = 0; oy < out.height; ++oy) {
    const int y0 = oy * k, y1 = std::min(y0 + k, image.height);
    for (int ox = 0; ox < out.width; ++ox) {
      const int x0 = ox * k, x1 = std::min(x0 + k, image.width);
      std::uint64_t colour[3] = {0, 0, 0}, plain[3] = {0, 0, 0}, alpha = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const std::uint8_t* p = image.pixel(x, y);
          for (int c = 0; c < 3; ++c) {
            colour[c] += std::uint64_t(p[c]) * p[3];
            plain[c] += p[c];
          }
          alpha += p[3];
        }
      const std::uint64_t n = std::uint64_t(x1 - x0) * std::uint64_t(y1 - y0);
      std::uint8_t* q = out.pixel(ox, oy);
      for (int c = 0; c < 3; ++c)
        q[c] = std::uint8_t(alpha > 0 ? (colour[c] + alpha / 2) / alpha : (plain[c] + n / 2) / n);
      q[3] = std::uint8_t((alpha + n / 2) / n);
    }
  }
  return out;
}

std::string encodePng(const Image& image) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
      },
      &out, image.width, image.height, 4, image.rgba.data(), image.width * 4);
  if (out.empty()) throw IoError("PNG encoding failed");
  return out;
}

void writePngFile(const std::string& path, const Image& image) {
  writeFileAtomically(path, encodePng(image));
}

}  // namespace gc
