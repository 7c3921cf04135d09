// Whether a 2D cage fits its picture, the similarity that puts it on the picture, and the
// placement that puts the picture under it: cages from elsewhere come in other units (normalised
// to +-0.5) or with y pointing down like picture rows.
#pragma once

#include <string>

#include "core/geometry/cage.h"
#include "core/geometry/similarity_2d.h"
#include "core/io/image.h"

namespace gc {

/// The similarity that fits the cage's bounding box into the picture (world x in [0, width], y in
/// [0, height]) as large as it goes with its aspect ratio kept, centred, with `margin` (0.95: 5%
/// of the picture left around it). The identity for a cage without extent.
Similarity2 fitCageToPicture(const Cage2& cage, int width, int height, double margin = 0.95);

/// The same for a picture placed in the world by `placement` (pixels to world, see
/// SceneModel::placement): the similarity of world points that fits the cage into the picture
/// where it lies, placement o fitCageToPicture(cage in pixels) o placement^-1.
Similarity2 fitCageToPicture(const Cage2& cage, int width, int height, const Similarity2& placement,
                             double margin = 0.95);

/// The placement (pixels to world) that puts a width x height picture under the cage as
/// fitCageToPicture puts the cage on the picture, the cage left where it is: the inverse of
/// fitCageToPicture(cage, width, height, margin), so the picture is scaled uniformly and centred
/// on the cage's bounding box, which covers `margin` of it along its tighter side.
Similarity2 fitPictureToCage(const Cage2& cage, int width, int height, double margin = 0.95);

/// Advice when the cage does not fit its picture, placed in the world by `placement` ("" when it
/// fits): it lies mostly outside it (other units: Cage > Fit cage to picture, or Cage > Fit
/// picture to cage), or it covers the picture's shape (pixels with alpha when it has transparency,
/// else pixels whose colour differs from the border's) clearly better mirrored top to bottom (its
/// y points down: Cage > Flip cage vertically). Both measured on a grid of samples over the cage.
std::string pictureCageAdvice(const Image& picture, const Cage2& cage,
                              const Similarity2& placement = {});

}  // namespace gc
