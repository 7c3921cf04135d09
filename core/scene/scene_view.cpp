// Views as lists of registered methods.
#include "core/scene/scene_view.h"

#include <algorithm>

#include "core/deform/deformation_method.h"
#include "core/util/errors.h"

namespace gc {

std::vector<std::string> sideBySideMethods() {
  std::vector<std::string> names;
  for (const MethodInfo& m : deformationMethods()) {
    if (names.size() == 2) break;
    names.push_back(m.name);
  }
  return names;
}

void checkView(const std::vector<std::string>& methods, int dim) {
  if (methods.empty()) throw InvalidInput("a view shows at least one method");
  if (methods.size() > std::size_t(kMaxShownMethods))
    throw InvalidInput("a view shows at most " + std::to_string(kMaxShownMethods) +
                       " methods, not " + std::to_string(methods.size()));
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const MethodInfo& info = methodInfo(methods[k]);  // throws for an unknown name
    if (std::find(methods.begin(), methods.begin() + long(k), methods[k]) !=
        methods.begin() + long(k))
      throw InvalidInput("the view lists method '" + methods[k] + "' twice");
    if ((dim == 2 && !info.supports2d) || (dim == 3 && !info.supports3d))
      throw InvalidInput("method '" + methods[k] + "' is not defined for " + std::to_string(dim) +
                         "D cages");
  }
}

std::vector<std::string> parseView(const std::string& text) {
  if (text == "side-by-side") return sideBySideMethods();
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string name =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    bool known = false;
    for (const MethodInfo& m : deformationMethods()) known = known || m.name == name;
    if (!known)
      throw InvalidInput("unknown view '" + text + "' (a method: " + knownMethodNames() +
                         "; side-by-side; or 2-" + std::to_string(kMaxShownMethods) +
                         " methods separated by commas)");
    names.push_back(std::move(name));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  checkView(names);
  return names;
}

std::string viewName(const std::vector<std::string>& methods) {
  if (methods.size() > 1 && methods == sideBySideMethods()) return "side-by-side";
  std::string name;
  for (const std::string& m : methods) name += (name.empty() ? "" : ",") + m;
  return name;
}

}  // namespace gc
