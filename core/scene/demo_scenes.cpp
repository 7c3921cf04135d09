// The built-in scenes: scene files in assets/demos/ (made by this project), read like any other.
#include "core/scene/demo_scenes.h"

#include <cstdlib>
#include <filesystem>

#include "core/scene/scene_file.h"
#include "core/util/errors.h"

namespace gc {

namespace fs = std::filesystem;

std::string assetsFolder() {
  if (const char* dir = std::getenv("GREENCAGE_ASSETS"); dir && *dir) return dir;
  return GREENCAGE_ASSETS_DIR;
}

std::vector<std::string> demoSceneNames() {
  return {"l-checkerboard", "bar-twist", "planes-circles", "planes-circles-2",
          "torus",          "text",      "image",          "partial-cage"};
}

Scene makeDemoScene(const std::string& name) {
  const std::string bare = name.rfind("demo:", 0) == 0 ? name.substr(5) : name;
  const std::vector<std::string> names = demoSceneNames();
  bool known = false;
  std::string list;
  for (const std::string& n : names) {
    known = known || n == bare;
    list += std::string(list.empty() ? "" : ", ") + "demo:" + n;
  }
  if (!known) throw InvalidInput("unknown scene 'demo:" + bare + "' (known: " + list + ")");
  const fs::path file = fs::path(assetsFolder()) / "demos" / (bare + ".json");
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw IoError("demo:" + bare + ": the built-in scene's file " + file.string() +
                  " is missing (GREENCAGE_ASSETS names the folder holding demos/)");
  Scene s = loadScene(file.string());
  // Built in: named by its demo name, with no part files of its own (saving writes them).
  s.name = "demo:" + bare;
  s.modelPath.clear();
  s.texturePath.clear();
  s.cagePath.clear();
  s.deformedCagePath.clear();
  for (ScenePose& pose : s.poses) pose.path.clear();
  s.baseDir.clear();
  return s;
}

}  // namespace gc
