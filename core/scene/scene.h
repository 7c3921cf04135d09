// A deformation scene: the model (mesh or image), its rest and deformed cages, the method and its
// parameters, the view and display options, the camera. Loaded from versioned JSON or built in.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/cage.h"
#include "core/geometry/similarity_2d.h"
#include "core/io/image.h"

namespace gc {

struct DisplayOptions {
  bool showCage = true;
  bool showRestCage = false;   ///< the rest cage as a faint ghost
  bool wireframe = false;      ///< wireframe overlay on the model
  bool distortion = false;     ///< colour the model by sigma_max/sigma_min
  bool histogram = false;      ///< the distortion histogram (paper figure 13)
  double distortionMax = 10.0; ///< the top of the log colour scale (1..distortionMax)
};

/// 3D: an orbit camera (target, distance, yaw/pitch in radians, vertical field of view in degrees).
/// 2D: the view centre and the visible world height. autoFrame: frame the model when drawn.
struct Camera {
  glm::dvec3 target{0.0};
  double distance = 3.0;
  double yaw = 0.6;
  double pitch = 0.35;
  double fovY = 40.0;
  glm::dvec2 center{0.0};
  double viewHeight = 2.0;
  bool autoFrame = true;
};

/// The model: a triangle mesh (3D, or 2D in the x-y plane) with optional per-vertex colours and,
/// for 2D pictures, texture coordinates into `texture` (a picture or a checkerboard, alpha
/// respected). Texture coordinates address the Image as stored (top-down): (u, v) is the pixel
/// position (u * width, v * height) with v = 0 at the image's first (top) row, so a 2D picture's
/// vertex at pixel (x, y) (world placement^-1 of it) has u = x / width, v = 1 - y / height.
struct SceneModel {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<glm::vec3> colours;   ///< per vertex, optional (empty: a neutral material)
  /// Per vertex, when `texture` is set; top-down: v = 0 is the image's first (top) row, so a
  /// picture vertex at (x, y) has u = x / width, v = 1 - y / height.
  std::vector<glm::vec2> texcoords;
  std::shared_ptr<const Image> texture;
  /// A picture's grid clipped to the rest cage (clipModelToCage): made again from `texture` when
  /// the rest cage changes, and saved as the picture.
  bool clippedToCage = false;
  /// A picture's place in the world: world = placement(pixel), the picture's pixels spanning
  /// x in [0, width], y in [0, height] (y up). The identity (a unit per pixel) unless the picture
  /// was fitted to its cage (fitPictureToCage) or the scene file says otherwise; meshes keep it.
  Similarity2 placement;
};

/// A further deformed pose of the rest cage (e.g. the second manipulation of paper figure 13).
struct ScenePose {
  std::string name;   ///< a label ("twist")
  Cage2 cage2;        ///< when the scene's dim == 2
  Cage3 cage3;        ///< when the scene's dim == 3
  std::string path;   ///< as written in the scene file ("" when built in)
};

struct Scene {
  int dim = 3;                 ///< 2 or 3
  std::string name;            ///< "demo:bar-twist" or the file name
  SceneModel model;
  Cage2 restCage2, deformedCage2;  ///< when dim == 2
  Cage3 restCage3, deformedCage3;  ///< when dim == 3
  std::string method = "green";    ///< the method of single views (a registered name)
  double scaleBlend = 1.0;         ///< Green's s_j blend t
  std::vector<int> exitFaces;      ///< Green exit faces (partial cages)
  /// Harmonic coordinates' interior mesh size relative to the cage diameter (unset: the default).
  std::optional<double> meshSize;
  /// 2D pictures: the model is the picture clipped to the rest cage (false: the whole picture,
  /// for partial cages whose exit faces carry the outside along).
  bool clipPicture = true;
  /// The methods shown, in the grid's order: one, or 2-4 side by side (see scene_view.h).
  std::vector<std::string> view{"green"};
  DisplayOptions display;
  Camera camera;
  /// Where the parts came from (paths as written in the scene file, relative to it), for saving.
  std::string modelPath, cagePath, deformedCagePath;
  std::string texturePath;         ///< a mesh model's texture image, as written ("" when none)
  std::string baseDir;             ///< the folder the paths above are relative to ("" for demos)
  std::vector<ScenePose> poses;    ///< further deformed poses (optional; same faces as the rest cage)
  std::vector<std::string> warnings;  ///< non-fatal remarks made while loading (e.g. a re-oriented cage)
};

}  // namespace gc
