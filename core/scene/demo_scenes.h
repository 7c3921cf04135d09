// Built-in scenes ("demo:NAME") that reproduce the set-ups of the paper's figures, all built
// procedurally: models, pictures, rest cages and deformed cages.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace gc {

/// The names of the built-in scenes, without the "demo:" prefix, in a fixed order:
/// l-checkerboard, bar-twist, planes-circles, torus, text, image, partial-cage.
std::vector<std::string> demoSceneNames();

/// Builds the built-in scene `name` ("bar-twist" or "demo:bar-twist"); its Scene::name is
/// "demo:NAME" and its part paths are empty. Throws InvalidInput "unknown scene 'demo:x' (known:
/// ...)" for another name, and for demo:text when its font (Debian package fonts-dejavu-core) is
/// missing.
Scene makeDemoScene(const std::string& name);

/// The TrueType font demo:text rasterises its word with.
constexpr const char* kDemoTextFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

}  // namespace gc
