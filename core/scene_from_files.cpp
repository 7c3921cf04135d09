// Building scenes from a model, a cage and scene files.
#include "core/scene_from_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/cage_loading.h"
#include "core/errors.h"
#include "core/scene_file.h"

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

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
  if (ext == ".json") return FileRole::Scene;
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return FileRole::Picture;
  if (ext == ".obj" || ext == ".gltf" || ext == ".glb") return FileRole::Mesh;
  if (ext == ".cage2") return FileRole::Cage2;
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
}

Scene sceneFromFiles(const std::vector<std::string>& files) {
  if (files.empty()) throw InvalidInput("no file to open");
  std::vector<std::string> models, cages;
  for (const std::string& f : files) {
    switch (fileRoleOf(f)) {
      case FileRole::Scene:
        if (files.size() > 1)
          throw InvalidInput(f + ": a scene opens on its own (it names its model and cage)");
        return loadScene(f);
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
  int dim = 0;
  if (!cages.empty()) {
    std::vector<std::string> ignored;
    dim = loadCage(cages[0], ignored).dim;
  }
  Scene scene = makeModelScene(models[0], dim);
  if (!cages.empty()) setSceneCage(scene, cages[0], scene.warnings);
  return scene;
}

}  // namespace gc
