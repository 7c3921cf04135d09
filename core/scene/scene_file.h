// Scene files: loading and saving versioned JSON scenes (schema in docs/scene-format.md), and the
// models a scene can name (meshes, pictures as textured grids, procedural checkerboards).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/image.h"
#include "core/scene/scene.h"
#include "core/scene/scene_models.h"

namespace gc {

/// The scene schema version this build reads and writes.
constexpr int kSceneFileVersion = 1;

/// Loads a scene: a path to a .json scene file, or "demo:NAME" for a built-in scene. Paths in the
/// file are relative to its folder. Cages are validated (an inward cage is re-oriented with a
/// warning in Scene::warnings); the deformed cage (default: the rest cage) and any poses must
/// match the rest cage. Throws IoError when a file cannot be read and InvalidInput for bad
/// contents; the one-line message names the scene file, the field and the problem.
Scene loadScene(const std::string& pathOrDemo);

/// Parses the JSON text of a scene file as loadScene does; `name` (the file) starts every message
/// and the paths in it are relative to `baseDir`.
Scene parseScene(std::string_view text, const std::string& name, const std::string& baseDir);

/// Where the parts of a saved scene are, as its file names them (relative to `baseDir`, the
/// scene file's folder): the part paths of Scene that loadScene of that file gives.
struct SavedSceneParts {
  std::string modelPath, texturePath, cagePath, deformedCagePath;
  std::vector<std::string> posePaths;  ///< one per Scene::poses
  std::string baseDir;
};

/// Saves `scene` as a version-1 JSON file at `path`, atomically. Parts that came from files that
/// still hold them are referenced (relative to the new file's folder); procedural or edited parts
/// are written next to the scene as "<stem>-cage.obj|.cage2", "<stem>-deformed.obj|.cage2",
/// "<stem>-pose<k>.obj|.cage2", "<stem>-image.png" (a picture model) or "<stem>-model.obj" (+
/// "<stem>-texture.png"), so that loadScene(path) gives back the same content. IoError when a
/// file cannot be written.
/// Returns the parts as the file names them, i.e. the paths loadScene(path) would give back.
SavedSceneParts saveScene(const Scene& scene, const std::string& path);

}  // namespace gc
