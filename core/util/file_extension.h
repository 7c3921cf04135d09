// The extension of a file name, the one test every reader dispatches on.
#pragma once

#include <string>

namespace gc {

/// The extension of `path` after the last dot of its file name, in lower case ("obj" for
/// "A.OBJ"); "" when the file name has none.
std::string lowerExtension(const std::string& path);

}  // namespace gc
