// Image reading and PNG writing through Debian's stb.
#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace gc {

Image decodeImage(std::string_view bytes, const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data =
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                            static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (!data)
    throw InvalidInput(path + ": not a readable PNG or JPEG image (" + stbi_failure_reason() + ")");
  Image image(w, h);
  std::copy(data, data + std::size_t(w) * h * 4, image.rgba.begin());
  stbi_image_free(data);
  return image;
}

Image readImageFile(const std::string& path) { return decodeImage(readFileBytes(path), path); }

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
