// Whether a 2D cage fits its picture, and the similarity that puts it on the picture: cages from
// elsewhere come in other units (normalised to +-0.5) or with y pointing down like picture rows.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "core/geometry/cage.h"
#include "core/io/image.h"

namespace gc {

/// p -> scale * p + offset.
struct Similarity2 {
  double scale = 1.0;
  glm::dvec2 offset{0.0};
  glm::dvec2 apply(const glm::dvec2& p) const { return scale * p + offset; }
};

/// The similarity that fits the cage's bounding box into the picture (world x in [0, width], y in
/// [0, height]) as large as it goes with its aspect ratio kept, centred, with `margin` (0.95: 5%
/// of the picture left around it).
Similarity2 fitCageToPicture(const Cage2& cage, int width, int height, double margin = 0.95);

/// Advice when the cage does not fit its picture ("" when it does): it lies mostly outside it
/// (other units: Cage > Fit cage to picture), or it covers the picture's shape (pixels with alpha
/// when it has transparency, else pixels whose colour differs from the border's) clearly better
/// mirrored top to bottom (its y points down: Cage > Flip cage vertically). Both measured on a
/// grid of samples over the cage.
std::string pictureCageAdvice(const Image& picture, const Cage2& cage);

}  // namespace gc
