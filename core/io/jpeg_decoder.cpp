// JPEG decoding through libjpeg-turbo's TurboJPEG API, with the size checked before decoding.
#include <turbojpeg.h>

#include <memory>
#include <new>

#include "core/util/errors.h"
#include "core/io/image_decoders.h"

namespace gc {
namespace {

struct TjFree {
  void operator()(void* handle) const { tjDestroy(static_cast<tjhandle>(handle)); }
};

[[noreturn]] void fail(const std::string& name, tjhandle handle) {
  throw InvalidInput(name + ": not a readable JPEG image (" + tjGetErrorStr2(handle) + ")");
}

}  // namespace

bool isJpeg(std::string_view bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
         static_cast<unsigned char>(bytes[1]) == 0xD8 &&
         static_cast<unsigned char>(bytes[2]) == 0xFF;
}

Image decodeJpeg(std::string_view bytes, const std::string& name) {
  std::unique_ptr<void, TjFree> handle(tjInitDecompress());
  if (!handle) throw std::bad_alloc();
  tjhandle h = handle.get();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned long>(bytes.size());
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(h, data, size, &width, &height, &subsampling, &colourspace) != 0)
    fail(name, h);
  if (width <= 0 || height <= 0)
    throw InvalidInput(name + ": not a readable JPEG image (no pixels)");
  checkImageSize(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height), name);
  Image image(width, height);
  // TJFLAG_LIMITSCANS refuses progressive files with absurdly many scans (a denial of service);
  // warnings (e.g. a few bytes missing at the end) still give the picture, as viewers do.
  if (tjDecompress2(h, data, size, image.rgba.data(), width, 0, height, TJPF_RGBA,
                    TJFLAG_LIMITSCANS) != 0 &&
      tjGetErrorCode(h) != TJERR_WARNING)
    fail(name, h);
  return image;
}

}  // namespace gc
