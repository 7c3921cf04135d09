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

/// Times the editor's bind of `scene` (its view's first method), without and with gradients: from
/// opening the scene in a headless editor window of `size`, drawing frames as the window does
/// while a bind runs (when the bind wakes it, else twice a second), until the binding poses the
/// model; and beside it the same bind made directly (SceneDeformation, float32, every core).
/// Prints `prefix`editor_bind_seconds, kernel_bind_seconds and their ratio (medians of `runs`),
/// then the same with _with_gradients.
void benchEditorBind(const std::string& prefix, Scene scene, glm::ivec2 size, int runs);

}  // namespace gc
