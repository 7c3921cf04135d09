// The side column's panels, in order.
#include "ui/panels/panel.h"

namespace gc {

std::unique_ptr<Panel> makeDeformerPanel();
std::unique_ptr<Panel> makeCagePanel();
std::unique_ptr<Panel> makeDistortionPanel();

std::vector<std::unique_ptr<Panel>> makeSidePanels() {
  std::vector<std::unique_ptr<Panel>> panels;
  panels.push_back(makeDeformerPanel());
  panels.push_back(makeCagePanel());
  panels.push_back(makeDistortionPanel());
  return panels;
}

}  // namespace gc
