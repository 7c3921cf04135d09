// PNG decoding through libspng, with the size checked from the header before decoding.
#include <spng.h>

#include <memory>
#include <new>

#include "core/util/errors.h"
#include "core/io/image_decoders.h"

namespace gc {
namespace {

/// Ancillary chunks (text, ICC profiles) larger than this are refused; pictures never need them.
constexpr std::size_t kMaxChunkBytes = std::size_t{64} << 20;

struct SpngFree {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

[[noreturn]] void fail(const std::string& name, int error) {
  throw InvalidInput(name + ": not a readable PNG image (" + spng_strerror(error) + ")");
}

}  // namespace

bool isPng(std::string_view bytes) {
  return bytes.size() >= 8 && bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8);
}

Image decodePng(std::string_view bytes, const std::string& name) {
  std::unique_ptr<spng_ctx, SpngFree> ctx(spng_ctx_new(0));
  if (!ctx) throw std::bad_alloc();
  if (int e = spng_set_chunk_limits(ctx.get(), kMaxChunkBytes, kMaxChunkBytes)) fail(name, e);
  if (int e = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size())) fail(name, e);
  spng_ihdr ihdr{};
  if (int e = spng_get_ihdr(ctx.get(), &ihdr)) fail(name, e);
  checkImageSize(ihdr.width, ihdr.height, name);
  std::size_t size = 0;
  if (int e = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size)) fail(name, e);
  Image image(static_cast<int>(ihdr.width), static_cast<int>(ihdr.height));
  if (size != image.rgba.size()) throw InvalidInput(name + ": not a readable PNG image (bad size)");
  if (int e =
          spng_decode_image(ctx.get(), image.rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS))
    fail(name, e);
  return image;
}

}  // namespace gc
