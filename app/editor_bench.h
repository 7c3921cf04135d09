// Frame-time benchmark of the editor (`greencage bench --editor`): a cage vertex dragged in the
// headless editor window, UI included.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "core/scene/scene.h"

namespace gc {

/// Opens `scene` in a headless editor window of `size`, waits for the bind, grabs a visible cage
/// vertex (G) and moves the mouse for `frames` frames, then prints `prefix`editor_drag_* lines:
/// median and worst frame times in milliseconds, and the deformation, drawing and UI parts.
void benchEditorDrag(const std::string& prefix, Scene scene, int frames, glm::ivec2 size);

}  // namespace gc
