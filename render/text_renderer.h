// Screen text: TrueType glyphs rasterised with stb_truetype into atlas textures, drawn as quads.
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>

#include "render/shader_program.h"

namespace gc {

/// Draws short UTF-8 labels in pixel coordinates. Glyphs (printable ASCII and a few symbols:
/// σ × · – ≈ ≥ ≤) are rasterised once per pixel size into an 8-bit atlas; other characters show as
/// '?'. Quads are snapped to whole pixels, so text is crisp and the output deterministic.
/// Needs a current context with GL loaded.
class TextRenderer {
 public:
  /// DejaVu Sans from Debian's fonts-dejavu-core.
  static constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

  /// Loads the font file; throws IoError when it cannot be read (naming the package to install)
  /// and InvalidInput when it is not a TrueType font.
  explicit TextRenderer(const std::string& fontPath = kDefaultFontPath);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  /// Advance width in pixels of `text` at `pixelSize` (the font's ascent - descent in pixels).
  float measure(const std::string& text, int pixelSize);
  /// Distance from the baseline up to the top of capitals and down to the lowest descender.
  float ascent(int pixelSize);
  float descent(int pixelSize);

  /// Draws `text` with its baseline starting at `baseline` (top-down pixels of a frame of
  /// frameSize pixels; the current viewport must cover the whole frame). Colour alpha is
  /// multiplied by the glyph coverage; sets blending on (src alpha) and depth test off.
  void draw(const std::string& text, glm::vec2 baseline, int pixelSize, const glm::vec4& colour,
            glm::ivec2 frameSize);

 private:
  struct Font;
  struct Atlas;
  Atlas& atlas(int pixelSize);

  std::unique_ptr<Font> font_;
  std::map<int, std::unique_ptr<Atlas>> atlases_;
  ShaderProgram program_;
  unsigned vao_ = 0, vbo_ = 0;
};

}  // namespace gc
