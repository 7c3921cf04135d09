// Fuzz target: picture bytes (PNG, JPEG or anything else) through decodeImage, and a decoded
// picture written as PNG and read back unchanged.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/image.h"
#include "fuzz_support.h"

using namespace gc;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Image image;
  if (!fuzz::acceptsInput([&] { image = decodeImage(fuzz::asText(data, size), "fuzz.png"); }))
    return 0;
  FUZZ_CHECK(image.width > 0 && image.height > 0);
  FUZZ_CHECK(image.rgba.size() == std::size_t(image.width) * image.height * 4);
  // Round trip through PNG for small pictures (big ones would only slow the fuzzer down).
  if (image.rgba.size() <= (std::size_t(1) << 20)) {
    Image again;
    FUZZ_CHECK(fuzz::acceptsInput([&] { again = decodeImage(encodePng(image), "again.png"); }));
    FUZZ_CHECK(again.width == image.width && again.height == image.height);
    FUZZ_CHECK(again.rgba == image.rgba);
  }
  return 0;
}
