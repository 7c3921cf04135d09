// What a scene's view shows: one registered method, or 2 to 4 of them side by side in a grid with
// one camera. The names are the registry's ("green", "mvc", ...); "side-by-side" is today's pair.
#pragma once

#include <string>
#include <vector>

namespace gc {

/// The most methods one frame compares.
constexpr int kMaxShownMethods = 4;

/// The methods "side-by-side" stands for (the first two registered methods: Green, MVC).
std::vector<std::string> sideBySideMethods();

/// Parses a view as written on the command line or in a scene file: a method name ("green"),
/// "side-by-side", or a comma-separated list of 1 to 4 different method names ("green,mvc,idw").
/// Throws InvalidInput naming the problem and the known methods.
std::vector<std::string> parseView(const std::string& text);

/// Checks a list of shown methods (1 to 4, different, registered, each defined for `dim` when
/// dim is 2 or 3); throws InvalidInput otherwise.
void checkView(const std::vector<std::string>& methods, int dim = 0);

/// The view as it is written: one method's name, "side-by-side" for sideBySideMethods(), or the
/// names joined by commas.
std::string viewName(const std::vector<std::string>& methods);

}  // namespace gc
