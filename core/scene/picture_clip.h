// A picture's model clipped to its cage: the part of the picture inside the cage, whose boundary
// follows the cage edges exactly (a picture that comes with its own cage deforms only where the
// cage is, as in the paper's figures, instead of folding the outside in).
#pragma once

#include <string>

#include "core/geometry/cage.h"
#include "core/scene/scene.h"

namespace gc {

/// The 2D `model` (triangles in the x-y plane, e.g. makeImageModel's grid) cut by the closed cage:
/// a triangulation of model ∩ interior(cage) (winding number 1/2 or more; holes and several loops
/// included) whose boundary lies on the cage's edges and the model's own boundary. It keeps every
/// model vertex inside, adds the cage vertices inside the model and the points where cage edges
/// cross the model's boundary, and interpolates texture coordinates and colours linearly in the
/// model's triangles (so a picture keeps its texture exactly). The texture is shared; the result
/// has clippedToCage set and the model's placement. InvalidInput when the cage and the model do
/// not overlap.
SceneModel clipModelToCage(const SceneModel& model, const Cage2& cage);

/// The scene's picture model made again from its picture at its placement and clipped to its
/// rest cage when the scene asks for it (Scene::clipPicture, a picture with a closed cage); the
/// whole picture otherwise. Returns whether the model changed. A cage that misses the picture
/// keeps the whole picture, and `warning` (when not null) says so.
bool applyPictureClip(Scene& scene, std::string* warning = nullptr);

}  // namespace gc
