// Fitting cages to pictures and pictures to cages, and whether a cage fits its picture.
#include "core/scene/picture_cage_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/geometry/winding_number.h"

namespace gc {

Similarity2 fitCageToPicture(const Cage2& cage, int width, int height, double margin) {
  Similarity2 s;
  if (cage.vertices.empty() || width <= 0 || height <= 0) return s;
  glm::dvec2 lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const glm::dvec2 size = hi - lo;
  if (!(size.x > 0.0) && !(size.y > 0.0)) return s;
  const double sx = size.x > 0.0 ? width / size.x : 1e300, sy = size.y > 0.0 ? height / size.y : 1e300;
  s.scale = margin * std::min(sx, sy);
  s.offset = glm::dvec2(0.5 * width, 0.5 * height) - s.scale * 0.5 * (lo + hi);
  return s;
}

namespace {

/// The cage with every vertex mapped by `s`.
Cage2 mapped(const Cage2& cage, const Similarity2& s) {
  Cage2 out = cage;
  for (auto& v : out.vertices) v = s.apply(v);
  return out;
}

}  // namespace

Similarity2 fitCageToPicture(const Cage2& cage, int width, int height, const Similarity2& placement,
                             double margin) {
  if (placement.isIdentity()) return fitCageToPicture(cage, width, height, margin);
  const Similarity2 toPixels = placement.inverse();
  const Similarity2 inPixels = fitCageToPicture(mapped(cage, toPixels), width, height, margin);
  return placement.after(inPixels.after(toPixels));
}

Similarity2 fitPictureToCage(const Cage2& cage, int width, int height, double margin) {
  return fitCageToPicture(cage, width, height, margin).inverse();
}

namespace {

/// The fraction of the cage's area over the picture, and of that the part over its shape.
struct PictureCover {
  double overPicture = 0.0;
  double overShape = 0.0;
};

/// Whether a pixel belongs to the picture's shape.
class ShapeTest {
 public:
  explicit ShapeTest(const Image& im) : im_(im) {
    for (std::size_t i = 3; i < im.rgba.size() && !alpha_; i += 4) alpha_ = im.rgba[i] < 255;
    // The border colour: the mean of the outermost pixels.
    double sum[3] = {0, 0, 0};
    std::size_t n = 0;
    auto add = [&](int x, int y) {
      const std::uint8_t* p = im.pixel(x, y);
      for (int k = 0; k < 3; ++k) sum[k] += p[k];
      ++n;
    };
    for (int x = 0; x < im.width; ++x) {
      add(x, 0);
      add(x, im.height - 1);
    }
    for (int y = 0; y < im.height; ++y) {
      add(0, y);
      add(im.width - 1, y);
    }
    for (int k = 0; k < 3; ++k) border_[k] = n ? sum[k] / double(n) : 0.0;
  }

  bool operator()(int x, int y) const {
    const std::uint8_t* p = im_.pixel(x, y);
    if (alpha_) return p[3] > 0;
    double d = 0.0;
    for (int k = 0; k < 3; ++k) d += std::abs(p[k] - border_[k]);
    return d > 48.0;
  }

 private:
  const Image& im_;
  bool alpha_ = false;
  double border_[3] = {0, 0, 0};
};

PictureCover cover(const Image& im, const Cage2& cage, const ShapeTest& shape) {
  PictureCover c;
  if (cage.vertices.empty() || im.width <= 0 || im.height <= 0) return c;
  glm::dvec2 lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const int n = 96;
  std::size_t inside = 0, over = 0, overShape = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 p = lo + (hi - lo) * glm::dvec2((i + 0.5) / n, (j + 0.5) / n);
      if (windingNumber(cage, p) < 0.5) continue;
      ++inside;
      // World y up, the first row at y = height.
      const int x = int(std::floor(p.x)), row = int(std::floor(im.height - p.y));
      if (x < 0 || row < 0 || x >= im.width || row >= im.height) continue;
      ++over;
      overShape += shape(x, row) ? 1 : 0;
    }
  if (inside > 0) c.overPicture = double(over) / double(inside);
  if (over > 0) c.overShape = double(overShape) / double(over);
  return c;
}

}  // namespace

std::string pictureCageAdvice(const Image& picture, const Cage2& placedCage,
                              const Similarity2& placement) {
  if (placedCage.numFaces() < 3) return "";
  // Measured in pixels (world x in [0, width], y in [0, height]).
  const Cage2 cage = placement.isIdentity() ? placedCage : mapped(placedCage, placement.inverse());
  const ShapeTest shape(picture);
  const PictureCover asIs = cover(picture, cage, shape);
  if (asIs.overPicture < 0.5) {
    char line[300];
    std::snprintf(line, sizeof line,
                  "the cage lies mostly outside the picture (%.0f%% of it over the picture; other "
                  "units?): Cage > Fit cage to picture puts the cage on the picture (in its "
                  "pixels), Cage > Fit picture to cage puts the picture under the cage (the cage "
                  "keeps its units)",
                  100.0 * asIs.overPicture);
    return line;
  }
  Cage2 mirrored = cage;
  for (auto& v : mirrored.vertices) v.y = picture.height - v.y;
  for (auto& f : mirrored.faces) std::swap(f[0], f[1]);  // keep the loops' orientation
  const PictureCover flipped = cover(picture, mirrored, shape);
  if (flipped.overPicture >= 0.5 && flipped.overShape > asIs.overShape + 0.15) {
    char line[240];
    std::snprintf(line, sizeof line,
                  "the cage covers the picture's shape better mirrored top to bottom (%.0f%% "
                  "against %.0f%%): its y may point down like picture rows; Cage > Flip cage "
                  "vertically mirrors it",
                  100.0 * flipped.overShape, 100.0 * asIs.overShape);
    return line;
  }
  return "";
}

}  // namespace gc
