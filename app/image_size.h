// Parsing of WxH image sizes given on the command line.
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace gc {

/// "640x480" -> (640, 480); InvalidInput for anything else or a zero size.
glm::ivec2 parseImageSize(const std::string& text);

}  // namespace gc
