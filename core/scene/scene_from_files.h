// Scenes made from files the user names (the editor's FILE rules, README "The editor"): a model
// alone, a model with its cage, or a scene file.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace gc {

/// A new scene around a model and no cage yet: "checkerboard:NxM" or a picture (.png/.jpg/.jpeg)
/// gives a 2D scene; a mesh (.obj/.gltf/.glb) a 3D one (`dim` 2 keeps a mesh lying in the x-y
/// plane 2D, for a 2D cage; one lying in the x-z plane takes (x, z) as its 2D coordinates, with a
/// warning). The model path is stored absolute. Throws IoError / InvalidInput.
Scene makeModelScene(const std::string& model, int dim = 0);

/// Whether the scene has a cage (2D: loops; 3D: faces).
bool sceneHasCage(const Scene& scene);

/// Gives the scene the cage in `cagePath` as rest and deformed cage (deformation, exit faces and
/// poses reset); its re-orientation warnings are appended to `warnings`. InvalidInput when the
/// cage's dimension is not the scene's.
void setSceneCage(Scene& scene, const std::string& cagePath, std::vector<std::string>& warnings);

/// Whether the editor reads `path` as a scene (a .json file or demo:NAME), a picture, a mesh or a
/// 2D cage (.cage2), by its name.
enum class FileRole { Scene, Picture, Mesh, Cage2, Unknown };
FileRole fileRoleOf(const std::string& path);

/// The editor's FILE rules: one .json or demo:NAME is a scene; a picture starts a 2D scene; the
/// first mesh is the model and a second mesh, or a .cage2, is its cage (a picture takes a .cage2 or
/// a 2D OBJ cage). InvalidInput for no files, a scene with other files, more than a model and a
/// cage, an unknown kind of file, or a cage without a model.
Scene sceneFromFiles(const std::vector<std::string>& files);

/// What the editor's command line opens: the scene, and when the cage could not be used, why.
struct OpenedFiles {
  Scene scene;
  std::string cagePath;   ///< the cage file named ("" when none)
  std::string cageError;  ///< why that cage was left out ("" when it loaded, or none was named)
};

/// As sceneFromFiles, but a cage that cannot be read, or does not fit the model, leaves the model
/// alone (opened as it opens without a cage) with the cage's error in `cageError`. Errors of the
/// model itself, and file lists the FILE rules refuse, still throw (IoError / InvalidInput).
OpenedFiles sceneFromFilesKeepingModel(const std::vector<std::string>& files);

}  // namespace gc
