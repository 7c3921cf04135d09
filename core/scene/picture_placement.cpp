// Placing a scene's picture in the world.
#include "core/scene/picture_placement.h"

#include <cmath>
#include <utility>

#include "core/scene/picture_clip.h"
#include "core/scene/scene_models.h"
#include "core/util/errors.h"

namespace gc {

bool isValidPlacement(const Similarity2& placement) {
  return std::isfinite(placement.scale) && placement.scale > 0.0 &&
         std::isfinite(placement.offset.x) && std::isfinite(placement.offset.y);
}

bool placePicture(Scene& scene, const Similarity2& placement, std::string* warning) {
  if (!isValidPlacement(placement))
    throw InvalidInput("a picture's placement needs a positive, finite scale and a finite offset");
  if (scene.dim != 2 || !isPictureModel(scene.model)) return false;
  if (scene.model.placement == placement) return false;
  scene.model = makeImageModel(scene.model.texture, placement);
  applyPictureClip(scene, warning);
  return true;
}

}  // namespace gc
