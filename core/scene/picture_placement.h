// Placing a scene's picture in the world: its model made again at a new placement (picture pixels
// to world units), clipped to the rest cage as the scene asks.
#pragma once

#include <string>

#include "core/geometry/similarity_2d.h"
#include "core/scene/scene.h"

namespace gc {

/// Whether `placement` can place a picture: a positive, finite scale and a finite offset.
bool isValidPlacement(const Similarity2& placement);

/// Puts the scene's picture (a model that isPictureModel) at `placement` (world =
/// placement(pixel)): its grid made again there (makeImageModel) and clipped to the rest cage as
/// applyPictureClip does; `warning` (when not null) says so when the cage misses the picture there.
/// Texture coordinates stay those of the pixels. Returns whether the model changed: false, the
/// scene untouched, when the model is not a picture or lies at `placement` already.
/// InvalidInput for a placement that is not isValidPlacement.
bool placePicture(Scene& scene, const Similarity2& placement, std::string* warning = nullptr);

}  // namespace gc
