// Tests of picture decoding (libspng, libjpeg-turbo against stb's pixels), size limits,
// downscaling.
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/io/image.h"
#include "support/error_message.h"
#include "support/temp_folder.h"

using namespace gc;
using gc::test::invalidInputMessage;
using gc::test::TempFolder;

namespace {

void putBe32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}

std::uint32_t crc32Of(std::string_view bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char ch : bytes) {
    crc ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/// A zlib stream of stored (uncompressed) deflate blocks.
std::string zlibStored(const std::string& data) {
  std::string z = "\x78\x01";
  std::size_t i = 0;
  do {
    const std::size_t n = std::min<std::size_t>(data.size() - i, 65535);
    z += static_cast<char>(i + n == data.size() ? 1 : 0);
    z += static_cast<char>(n & 0xFF);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xFF);
    z += static_cast<char>((~n >> 8) & 0xFF);
    z.append(data, i, n);
    i += n;
  } while (i < data.size());
  std::uint32_t a = 1, b = 0;
  for (const char ch : data) {
    a = (a + static_cast<unsigned char>(ch)) % 65521;
    b = (b + a) % 65521;
  }
  putBe32(z, (b << 16) | a);
  return z;
}

std::string chunk(const std::string& type, const std::string& data) {
  std::string c;
  putBe32(c, static_cast<std::uint32_t>(data.size()));
  c += type + data;
  putBe32(c, crc32Of(c.substr(4)));
  return c;
}

std::string ihdr(std::uint32_t w, std::uint32_t h, int depth, int colourType) {
  std::string d;
  putBe32(d, w);
  putBe32(d, h);
  d += static_cast<char>(depth);
  d += static_cast<char>(colourType);
  d += std::string(3, '\0');  // deflate, adaptive filtering, not interlaced
  return chunk("IHDR", d);
}

/// A PNG of pseudo-random samples (filter 0 rows), with PLTE and tRNS chunks when given.
std::string makePng(int w, int h, int depth, int colourType, const std::string& plte = "",
                    const std::string& trns = "", unsigned seed = 1) {
  const int channels = colourType == 0   ? 1
                       : colourType == 2 ? 3
                       : colourType == 3 ? 1
                       : colourType == 4 ? 2
                                         : 4;
  const std::size_t rowBytes = (std::size_t(w) * channels * depth + 7) / 8;
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';
    for (std::size_t i = 0; i < rowBytes; ++i) {
      seed = seed * 1103515245u + 12345u;
      unsigned char v = static_cast<unsigned char>(seed >> 16);
      if (colourType == 3 && depth == 8) v = static_cast<unsigned char>(v % (plte.size() / 3));
      raw += static_cast<char>(v);
    }
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png += ihdr(w, h, depth, colourType);
  if (!plte.empty()) png += chunk("PLTE", plte);
  if (!trns.empty()) png += chunk("tRNS", trns);
  png += chunk("IDAT", zlibStored(raw));
  png += chunk("IEND", "");
  return png;
}

/// stb_image's RGBA8 decoding (the reference GreenCage decoded with before).
Image stbDecode(const std::string& bytes) {
  int w = 0, h = 0, n = 0;
  unsigned char* p = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<int>(bytes.size()), &w, &h, &n, 4);
  REQUIRE(p);
  Image im(w, h);
  std::copy(p, p + im.rgba.size(), im.rgba.begin());
  stbi_image_free(p);
  return im;
}

Image gradient(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = std::uint8_t(255 * x / (w - 1));
      p[1] = std::uint8_t(255 * y / (h - 1));
      p[2] = std::uint8_t(128);
      p[3] = 255;
    }
  return im;
}

const std::string kCraftedJpeg("\xff\xd8\xff\xc4\x00\xec\x00\xff\x35", 9);

}  // namespace

TEST_CASE("PNG decoding gives stb's RGBA for every colour type and bit depth", "[image]") {
  struct Case {
    int depth, colourType;
    std::string plte, trns;
  };
  std::string palette;
  for (int i = 0; i < 256; ++i) palette += {char(i), char(255 - i), char(i * 7)};
  const std::vector<Case> cases = {
      {1, 0, "", ""},
      {2, 0, "", ""},
      {4, 0, "", ""},
      {8, 0, "", ""},
      {16, 0, "", ""},
      {8, 0, "", std::string("\x00\x37", 2)},
      {2, 0, "", std::string("\x00\x02", 2)},
      {16, 0, "", std::string("\x12\x34", 2)},
      {8, 2, "", ""},
      {16, 2, "", ""},
      {8, 2, "", std::string("\x00\x10\x00\x20\x00\x30", 6)},
      {8, 4, "", ""},
      {16, 4, "", ""},
      {8, 6, "", ""},
      {16, 6, "", ""},
      {1, 3, palette.substr(0, 6), ""},
      {2, 3, palette.substr(0, 12), ""},
      {4, 3, palette.substr(0, 48), std::string("\x00\x80\xff\x10", 4)},
      {8, 3, palette, ""},
      {8, 3, palette.substr(0, 300), std::string(40, '\x7f')},
  };
  for (const Case& c : cases) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {33, 5}}) {
      const std::string png = makePng(w, h, c.depth, c.colourType, c.plte, c.trns, unsigned(w * h));
      INFO("depth " << c.depth << ", colour type " << c.colourType << ", tRNS " << c.trns.size()
                    << ", " << w << "x" << h);
      const Image expected = stbDecode(png);
      const Image got = decodeImage(png, "t.png");
      CHECK(got.width == expected.width);
      CHECK(got.height == expected.height);
      CHECK(got.rgba == expected.rgba);
    }
  }
}

TEST_CASE("PNG decoding reads back what encodePng wrote", "[image]") {
  Image im = gradient(40, 30);
  im.pixel(3, 4)[3] = 0;
  im.pixel(5, 6)[3] = 77;
  const Image back = decodeImage(encodePng(im), "g.png");
  CHECK(back.width == 40);
  CHECK(back.height == 30);
  CHECK(back.rgba == im.rgba);
}

TEST_CASE("A truncated or corrupt PNG is refused with a clear message", "[image]") {
  const std::string png = encodePng(gradient(64, 64));
  for (const std::size_t keep :
       {std::size_t(8), std::size_t(20), std::size_t(40), png.size() / 2, png.size() - 30}) {
    INFO("kept " << keep << " of " << png.size() << " bytes");
    CHECK(invalidInputMessage([&] {
            decodeImage(png.substr(0, keep), "cut.png");
          }).rfind("cut.png: not a readable PNG image (", 0) == 0);
  }
  // Only IEND missing: every pixel is there, so it decodes (as stb did).
  CHECK(decodeImage(png.substr(0, png.size() - 12), "noend.png").rgba == gradient(64, 64).rgba);
  std::string badCrc = png;
  badCrc[29] ^= 1;  // IHDR's CRC
  CHECK(invalidInputMessage([&] {
          decodeImage(badCrc, "crc.png");
        }).rfind("crc.png: not a readable PNG image", 0) == 0);
}

TEST_CASE("A PNG whose header declares a huge size is refused before decoding", "[image]") {
  // 20000 x 20000 and 2^20 x 2^10 pixels with one tiny IDAT: refused from the header, at once.
  for (const auto& [w, h] :
       std::vector<std::pair<std::uint32_t, std::uint32_t>>{{20000, 20000}, {1u << 20, 1u << 10}}) {
    std::string png("\x89PNG\r\n\x1a\n", 8);
    png += ihdr(w, h, 8, 6) + chunk("IDAT", zlibStored(std::string(100, '\0'))) + chunk("IEND", "");
    const auto start = std::chrono::steady_clock::now();
    const std::string message = invalidInputMessage([&] { decodeImage(png, "huge.png"); });
    CHECK(message == "huge.png: the picture is " + std::to_string(w) + " x " + std::to_string(h) +
                         " pixels, more than the 268435456 (1024 MiB of RGBA) GreenCage reads");
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  }
}

TEST_CASE("The crafted 9-byte JPEG that overflows stb's Huffman table is refused", "[image]") {
  const std::string message = invalidInputMessage([&] { decodeImage(kCraftedJpeg, "evil.jpg"); });
  CHECK(message.rfind("evil.jpg: not a readable JPEG image (", 0) == 0);
}

TEST_CASE("JPEG decoding gives the picture (close to stb's pixels), opaque", "[image]") {
  const Image im = gradient(48, 32);
  std::string jpeg;
  stbi_write_jpg_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
      },
      &jpeg, im.width, im.height, 4, im.rgba.data(), 95);
  REQUIRE(jpeg.size() > 100);
  const Image got = decodeImage(jpeg, "g.jpg");
  const Image ref = stbDecode(jpeg);
  REQUIRE(got.width == 48);
  REQUIRE(got.height == 32);
  int worstToOriginal = 0, worstToStb = 0;
  for (std::size_t i = 0; i < got.rgba.size(); ++i) {
    if (i % 4 == 3) {
      CHECK(int(got.rgba[i]) == 255);
      continue;
    }
    worstToOriginal = std::max(worstToOriginal, std::abs(int(got.rgba[i]) - int(im.rgba[i])));
    worstToStb = std::max(worstToStb, std::abs(int(got.rgba[i]) - int(ref.rgba[i])));
  }
  CHECK(worstToOriginal <= 12);
  CHECK(worstToStb <= 4);
  // A truncated JPEG header is refused.
  CHECK(invalidInputMessage([&] {
          decodeImage(jpeg.substr(0, 30), "cut.jpg");
        }).rfind("cut.jpg: not a readable JPEG image (", 0) == 0);
}

TEST_CASE("Neither PNG nor JPEG is refused, and /dev/zero after its first block", "[image]") {
  CHECK(invalidInputMessage([] { decodeImage("GIF89a....", "a.gif"); }) ==
        "a.gif: not a PNG or JPEG image");
  CHECK(invalidInputMessage([] { decodeImage("", "empty.png"); }) ==
        "empty.png: not a PNG or JPEG image");
  CHECK(invalidInputMessage([] { readImageFile("/dev/zero"); }) ==
        "/dev/zero: not a PNG or JPEG image");
  TempFolder dir("image");
  const std::string p = dir.file("evil.jpg");
  writePngFile(dir.file("ok.png"), gradient(4, 4));
  CHECK(readImageFile(dir.file("ok.png")).rgba == gradient(4, 4).rgba);
  dir.write("evil.jpg", kCraftedJpeg);
  CHECK(invalidInputMessage([&] {
          readImageFile(p);
        }).rfind(p + ": not a readable JPEG image (", 0) == 0);
}

TEST_CASE("downscaleImage averages whole blocks, weighted by alpha", "[image]") {
  CHECK(downscaleFactor(16384, 16, 16384) == 1);
  CHECK(downscaleFactor(16385, 16, 16384) == 2);
  CHECK(downscaleFactor(16, 40000, 16384) == 3);
  CHECK(downscaleFactor(5, 3, 2) == 3);

  Image im(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = std::uint8_t(10 * (x + 5 * y));
      p[1] = 200;
      p[2] = 0;
      p[3] = 255;
    }
  // The right block holds columns 3 and 4; make one of its pixels transparent black.
  std::uint8_t* t = im.pixel(4, 0);
  t[0] = t[1] = t[2] = t[3] = 0;
  const Image out = downscaleImage(im, 2);
  REQUIRE(out.width == 2);
  REQUIRE(out.height == 1);
  // Left block: x 0..2, y 0..2: red values 10 * (x + 5y), mean 10 * (1 + 5) = 60.
  CHECK(int(out.pixel(0, 0)[0]) == 60);
  CHECK(int(out.pixel(0, 0)[1]) == 200);
  CHECK(int(out.pixel(0, 0)[3]) == 255);
  // Right block: 6 pixels, one transparent: alpha 255 * 5 / 6 = 212.5, rounded to 213, colour
  // the mean of the 5 opaque ones (30, 80, 130, 90, 140 -> 94), green still 200 (not darkened).
  CHECK(int(out.pixel(1, 0)[0]) == 94);
  CHECK(int(out.pixel(1, 0)[1]) == 200);
  CHECK(int(out.pixel(1, 0)[3]) == 213);

  const Image same = downscaleImage(im, 5);
  CHECK(same.width == 5);
  CHECK(same.rgba == im.rgba);

  const Image wide = downscaleImage(Image(16385, 16), 16384);
  CHECK(wide.width == 8193);
  CHECK(wide.height == 8);
}
