// Glyph atlases from stb_truetype (shelf-packed per pixel size) and textured-quad text drawing.
#include "render/text_renderer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#if __has_include(<stb_truetype.h>)
#include <stb_truetype.h>
#else
#include <stb/stb_truetype.h>
#endif

#include "core/util/errors.h"
#include "render/gl.h"
#include "render/shader_sources.h"

namespace gc {
namespace {

/// Codepoints beyond printable ASCII that labels use.
const int kExtraCodepoints[] = {0x03C3, 0x00D7, 0x00B7, 0x2013, 0x2248, 0x2265, 0x2264};

/// Next codepoint of UTF-8 text at i (advancing i); malformed bytes give '?'.
int nextCodepoint(const std::string& s, std::size_t& i) {
  const unsigned char c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int extra = 0, cp = 0;
  if ((c & 0xE0) == 0xC0) {
    extra = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    cp = c & 0x07;
  } else {
    return '?';
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return '?';
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

}  // namespace

struct TextRenderer::Font {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
};

struct TextRenderer::Atlas {
  struct Glyph {
    int x0 = 0, y0 = 0, w = 0, h = 0;  // bitmap box relative to the pen on the baseline
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
    float advance = 0;
  };
  float scale = 1;
  float ascent = 0, descent = 0;
  std::map<int, Glyph> glyphs;
  GLuint texture = 0;
  ~Atlas() {
    if (texture) glDeleteTextures(1, &texture);
  }
};

TextRenderer::TextRenderer(const std::string& fontPath)
    : font_(std::make_unique<Font>()), program_("text", shaderFiles("text.vert", "", "text.frag")) {
  std::ifstream in(fontPath, std::ios::binary);
  if (!in)
    throw IoError(fontPath + ": cannot read the label font (apt-get install fonts-dejavu-core)");
  font_->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = stbtt_GetFontOffsetForIndex(font_->data.data(), 0);
  if (font_->data.size() < 12 || offset < 0 ||
      !stbtt_InitFont(&font_->info, font_->data.data(), offset))
    throw InvalidInput(fontPath + ": not a TrueType font");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glBindVertexArray(0);
}

TextRenderer::~TextRenderer() {
  atlases_.clear();
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

TextRenderer::Atlas& TextRenderer::atlas(int pixelSize) {
  pixelSize = std::clamp(pixelSize, 4, 128);
  auto found = atlases_.find(pixelSize);
  if (found != atlases_.end()) return *found->second;

  auto atlas = std::make_unique<Atlas>();
  const stbtt_fontinfo& info = font_->info;
  atlas->scale = stbtt_ScaleForPixelHeight(&info, float(pixelSize));
  int ascent = 0, descent = 0, lineGap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &lineGap);
  atlas->ascent = ascent * atlas->scale;
  atlas->descent = -descent * atlas->scale;

  std::vector<int> codepoints;
  for (int c = 32; c < 127; ++c) codepoints.push_back(c);
  for (int c : kExtraCodepoints)
    if (stbtt_FindGlyphIndex(&info, c) != 0) codepoints.push_back(c);

  // Shelf packing with one pixel of padding; the atlas grows downwards as needed.
  const int width = pixelSize > 40 ? 1024 : 512;
  struct Placed {
    int cp, x, y;
  };
  std::vector<Placed> placed;
  int penX = 1, penY = 1, shelf = 0;
  for (int cp : codepoints) {
    Atlas::Glyph g;
    int x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBox(&info, cp, atlas->scale, atlas->scale, &g.x0, &g.y0, &x1, &y1);
    g.w = x1 - g.x0;
    g.h = y1 - g.y0;
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&info, cp, &advance, &bearing);
    g.advance = advance * atlas->scale;
    if (penX + g.w + 1 > width) {
      penX = 1;
      penY += shelf + 1;
      shelf = 0;
    }
    placed.push_back({cp, penX, penY});
    atlas->glyphs[cp] = g;
    penX += g.w + 1;
    shelf = std::max(shelf, g.h);
  }
  const int height = penY + shelf + 1;
  std::vector<unsigned char> pixels(std::size_t(width) * height, 0);
  for (const Placed& p : placed) {
    Atlas::Glyph& g = atlas->glyphs[p.cp];
    if (g.w > 0 && g.h > 0)
      stbtt_MakeCodepointBitmap(&info, &pixels[std::size_t(p.y) * width + p.x], g.w, g.h, width,
                                atlas->scale, atlas->scale, p.cp);
    g.u0 = float(p.x) / width;
    g.v0 = float(p.y) / height;
    g.u1 = float(p.x + g.w) / width;
    g.v1 = float(p.y + g.h) / height;
  }

  glGenTextures(1, &atlas->texture);
  glBindTexture(GL_TEXTURE_2D, atlas->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return *atlases_.emplace(pixelSize, std::move(atlas)).first->second;
}

float TextRenderer::measure(const std::string& text, int pixelSize) {
  Atlas& a = atlas(pixelSize);
  float width = 0;
  int previous = 0;
  for (std::size_t i = 0; i < text.size();) {
    int cp = nextCodepoint(text, i);
    if (!a.glyphs.count(cp)) cp = '?';
    if (previous) width += a.scale * stbtt_GetCodepointKernAdvance(&font_->info, previous, cp);
    width += a.glyphs[cp].advance;
    previous = cp;
  }
  return width;
}

float TextRenderer::ascent(int pixelSize) {
  return atlas(pixelSize).ascent;
}

float TextRenderer::descent(int pixelSize) {
  return atlas(pixelSize).descent;
}

void TextRenderer::draw(const std::string& text, glm::vec2 baseline, int pixelSize,
                        const glm::vec4& colour, glm::ivec2 frameSize) {
  Atlas& a = atlas(pixelSize);
  std::vector<float> vertices;
  vertices.reserve(text.size() * 24);
  float penX = baseline.x;
  const float baseY = std::floor(baseline.y + 0.5f);
  int previous = 0;
  for (std::size_t i = 0; i < text.size();) {
    int cp = nextCodepoint(text, i);
    if (!a.glyphs.count(cp)) cp = '?';
    if (previous) penX += a.scale * stbtt_GetCodepointKernAdvance(&font_->info, previous, cp);
    const Atlas::Glyph& g = a.glyphs[cp];
    if (g.w > 0 && g.h > 0) {
      const float x0 = std::floor(penX + 0.5f) + g.x0, y0 = baseY + g.y0;
      const float x1 = x0 + g.w, y1 = y0 + g.h;
      const float quad[6][4] = {{x0, y0, g.u0, g.v0}, {x1, y0, g.u1, g.v0}, {x1, y1, g.u1, g.v1},
                                {x0, y0, g.u0, g.v0}, {x1, y1, g.u1, g.v1}, {x0, y1, g.u0, g.v1}};
      for (const auto& v : quad) vertices.insert(vertices.end(), v, v + 4);
    }
    penX += g.advance;
    previous = cp;
  }
  if (vertices.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.setVec2("uFrameSize", glm::vec2(frameSize));
  program_.setVec4("uColour", colour);
  program_.setInt("uAtlas", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, a.texture);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 4));
  glBindVertexArray(0);
}

}  // namespace gc
