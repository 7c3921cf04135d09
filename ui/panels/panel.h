// A panel of the editor's side column: a title, and a body drawn with ImGui under a collapsing
// header each frame. Panels reach the document, the deformation session and the tools through the
// editor's public panel API (Editor::document(), session(), ...).
#pragma once

#include <imgui.h>

#include <memory>
#include <vector>

namespace gc {

class Editor;

class Panel {
 public:
  virtual ~Panel() = default;
  /// The header's text.
  virtual const char* title() const = 0;
  /// Draws the body (inside the side column's window, under the open header).
  virtual void draw(Editor& editor) = 0;
};

/// The side column's panels, top to bottom. A new panel: its own file defining makeNamePanel(),
/// and one line in panel_list.cpp.
std::vector<std::unique_ptr<Panel>> makeSidePanels();

/// Text colours the panels share.
inline const ImVec4 kErrorColour(0.80f, 0.10f, 0.08f, 1.0f);
inline const ImVec4 kWarningColour(0.70f, 0.42f, 0.00f, 1.0f);
inline const ImVec4 kDimColour(0.40f, 0.42f, 0.46f, 1.0f);

}  // namespace gc
