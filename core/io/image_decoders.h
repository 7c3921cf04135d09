// The PNG (libspng) and JPEG (libjpeg-turbo) decoders behind decodeImage.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/image.h"

namespace gc {

/// True when `bytes` start with the PNG signature.
bool isPng(std::string_view bytes);

/// True when `bytes` start with a JPEG start-of-image marker.
bool isJpeg(std::string_view bytes);

/// Throws InvalidInput ("name: W x H pixels is more than ...") unless a W x H RGBA8 image is within
/// kMaxImagePixels; called with the header's size before any pixel is decoded.
void checkImageSize(std::uint64_t width, std::uint64_t height, const std::string& name);

/// Decodes PNG bytes as RGBA8 (palette, grey, 16-bit and transparency converted like stb_image:
/// 16-bit samples keep their high byte, tRNS gives alpha, gamma is not applied).
Image decodePng(std::string_view bytes, const std::string& name);

/// Decodes JPEG bytes (baseline or progressive; grey, YCbCr or RGB) as RGBA8, opaque.
Image decodeJpeg(std::string_view bytes, const std::string& name);

}  // namespace gc
