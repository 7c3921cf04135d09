// Built-in scenes ("demo:NAME") that reproduce the set-ups of the paper's figures. They are scene
// files in assets/demos/ with their cages, models and pictures, all made by this project.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace gc {

/// The folder of the project's assets: $GREENCAGE_ASSETS when set, else the source tree's
/// assets/ (where the build found it).
std::string assetsFolder();

/// The names of the built-in scenes, without the "demo:" prefix, in a fixed order:
/// l-checkerboard, bar-twist, planes-circles, planes-circles-2, torus, text, image, partial-cage.
std::vector<std::string> demoSceneNames();

/// Reads the built-in scene `name` ("bar-twist" or "demo:bar-twist") from
/// assetsFolder()/demos/NAME.json; its Scene::name is "demo:NAME" and its part paths are empty
/// (saving it writes its parts). Throws InvalidInput "unknown scene 'demo:x' (known: ...)" for
/// another name, IoError when the file is missing.
Scene makeDemoScene(const std::string& name);

}  // namespace gc
