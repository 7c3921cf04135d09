// Building scenes from a model, a cage and scene files.
#include "core/scene/scene_from_files.h"

#include <algorithm>
#include <filesystem>

#include "core/io/cage_loading.h"
#include "core/util/errors.h"
#include "core/util/file_extension.h"
#include "core/scene/picture_cage_fit.h"
#include "core/scene/picture_clip.h"
#include "core/scene/scene_file.h"

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string absolutePath(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

}  // namespace

FileRole fileRoleOf(const std::string& path) {
  if (path.rfind("demo:", 0) == 0) return FileRole::Scene;
  if (path.rfind("checkerboard:", 0) == 0) return FileRole::Picture;
  const std::string ext = lowerExtension(path);
  if (ext == "json") return FileRole::Scene;
  if (ext == "png" || ext == "jpg" || ext == "jpeg") return FileRole::Picture;
  if (ext == "obj" || ext == "gltf" || ext == "glb") return FileRole::Mesh;
  if (ext == "cage2") return FileRole::Cage2;
  return FileRole::Unknown;
}

Scene makeModelScene(const std::string& model, int dim) {
  Scene scene;
  const bool procedural = model.rfind("checkerboard:", 0) == 0;
  const std::string path = procedural ? model : absolutePath(model);
  scene.model = loadSceneModel(path, scene.warnings);
  const FileRole role = fileRoleOf(model);
  if (role == FileRole::Picture) {
    scene.dim = 2;
  } else if (dim == 2) {
    bool inXy = true, inXz = true;
    for (const auto& p : scene.model.positions) {
      inXy = inXy && p.z == 0.0;
      inXz = inXz && p.y == 0.0;
    }
    if (!inXy && inXz) {
      // A planar mesh in the x-z plane (as some tools write 2D meshes): its (x, z) are the 2D
      // coordinates, as a 2D cage made for it gives them.
      for (auto& p : scene.model.positions) p = glm::dvec3(p.x, p.z, 0.0);
      scene.warnings.push_back(model +
                               ": the mesh lies in the x-z plane; its (x, z) are used as "
                               "the 2D (x, y) (exports are written in the x-y plane)");
    } else if (!inXy) {
      throw InvalidInput(
          model + ": the mesh is not in the x-y plane (z != 0), so it cannot take a 2D cage");
    }
    scene.dim = 2;
  } else {
    scene.dim = 3;
  }
  if (scene.model.positions.empty()) throw InvalidInput(model + ": the model has no vertices");
  scene.modelPath = path;
  scene.name = procedural ? model : fs::path(model).filename().string();
  return scene;
}

bool sceneHasCage(const Scene& scene) {
  return scene.dim == 2 ? scene.restCage2.numFaces() > 0 : scene.restCage3.numFaces() > 0;
}

void setSceneCage(Scene& scene, const std::string& cagePath, std::vector<std::string>& warnings) {
  const std::string path = absolutePath(cagePath);
  LoadedCage cage = loadCage(path, warnings);
  if (cage.dim != scene.dim)
    throw InvalidInput(cagePath + ": a " + std::to_string(cage.dim) + "D cage does not fit the " +
                       std::to_string(scene.dim) + "D model");
  if (scene.dim == 2) {
    scene.restCage2 = scene.deformedCage2 = cage.cage2;
  } else {
    scene.restCage3 = scene.deformedCage3 = cage.cage3;
  }
  scene.exitFaces.clear();
  scene.poses.clear();
  scene.cagePath = path;
  scene.deformedCagePath.clear();
  // A picture: does the cage fit it (units, rows pointing down)? Then the model follows the cage.
  if (scene.dim == 2 && scene.model.texture) {
    const std::string advice =
        pictureCageAdvice(*scene.model.texture, scene.restCage2, scene.model.placement);
    if (!advice.empty()) warnings.push_back(cagePath + ": " + advice);
  }
  std::string clipWarning;
  applyPictureClip(scene, &clipWarning);
  if (!clipWarning.empty()) warnings.push_back(cagePath + ": " + clipWarning);
}

namespace {

/// The files by the FILE rules: a scene file alone, or a model and at most one cage.
struct NamedFiles {
  std::string scene, model, cage;
};

NamedFiles classifyFiles(const std::vector<std::string>& files) {
  if (files.empty()) throw InvalidInput("no file to open");
  std::vector<std::string> models, cages;
  for (const std::string& f : files) {
    switch (fileRoleOf(f)) {
      case FileRole::Scene:
        if (files.size() > 1)
          throw InvalidInput(f + ": a scene opens on its own (it names its model and cage)");
        return {f, "", ""};
      case FileRole::Picture:
        if (!models.empty())
          throw InvalidInput(f + ": a picture is a model, and '" + models[0] +
                             "' is already the model");
        models.push_back(f);
        break;
      case FileRole::Mesh:
        (models.empty() ? models : cages).push_back(f);
        break;
      case FileRole::Cage2:
        cages.push_back(f);
        break;
      case FileRole::Unknown:
        throw InvalidInput(f +
                           ": not a file the editor opens (scenes .json or demo:NAME, pictures "
                           ".png/.jpg, meshes .obj/.gltf/.glb, 2D cages .cage2)");
    }
  }
  if (models.empty()) throw InvalidInput(cages[0] + ": a cage needs a model to open with");
  if (cages.size() > 1) throw InvalidInput(cages[1] + ": one model and one cage at most");
  return {"", models[0], cages.empty() ? "" : cages[0]};
}

}  // namespace

Scene sceneFromFiles(const std::vector<std::string>& files) {
  const NamedFiles named = classifyFiles(files);
  if (!named.scene.empty()) return loadScene(named.scene);
  int dim = 0;
  if (!named.cage.empty()) {
    std::vector<std::string> ignored;
    dim = loadCage(named.cage, ignored).dim;
  }
  Scene scene = makeModelScene(named.model, dim);
  if (!named.cage.empty()) setSceneCage(scene, named.cage, scene.warnings);
  return scene;
}

OpenedFiles sceneFromFilesKeepingModel(const std::vector<std::string>& files) {
  const NamedFiles named = classifyFiles(files);
  OpenedFiles opened;
  if (!named.scene.empty()) {
    opened.scene = loadScene(named.scene);
    return opened;
  }
  opened.cagePath = named.cage;
  auto leaveOutCage = [&opened](const Error& e) { opened.cageError = e.what(); };
  int dim = 0;
  if (!named.cage.empty()) {
    try {
      std::vector<std::string> ignored;
      dim = loadCage(named.cage, ignored).dim;
    } catch (const Error& e) {
      leaveOutCage(e);
    }
  }
  try {
    opened.scene = makeModelScene(named.model, dim);
  } catch (const InvalidInput& e) {
    if (dim == 0) throw;
    // The model cannot take this cage (a 2D cage for a mesh in no plane): the model alone.
    opened.scene = makeModelScene(named.model);
    leaveOutCage(e);
  }
  if (!named.cage.empty() && opened.cageError.empty()) {
    try {
      std::vector<std::string> warnings;
      setSceneCage(opened.scene, named.cage, warnings);
      opened.scene.warnings.insert(opened.scene.warnings.end(), warnings.begin(), warnings.end());
    } catch (const Error& e) {
      leaveOutCage(e);
    }
  }
  return opened;
}

}  // namespace gc
