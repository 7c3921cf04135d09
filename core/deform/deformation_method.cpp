// The method registry: one line per deformation method.
#include "core/deform/deformation_method.h"

#include <cstdio>
#include <functional>

#include "core/util/errors.h"
#include "core/deform/green_method.h"
#include "core/deform/harmonic_method.h"
#include "core/deform/mean_value_method.h"

namespace gc {
namespace {

struct Entry {
  const MethodInfo& info;
  std::function<std::unique_ptr<DeformationMethod<2>>(const MethodOptions&)> make2;
  std::function<std::unique_ptr<DeformationMethod<3>>(const MethodOptions&)> make3;
};

template <template <int> class M>
Entry entry() {
  return {M<2>::staticInfo(), [](const MethodOptions& o) { return std::make_unique<M<2>>(o); },
          [](const MethodOptions& o) { return std::make_unique<M<3>>(o); }};
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      entry<GreenMethod>(),
      entry<MeanValueMethod>(),
      entry<HarmonicMethod>(),
  };
  return entries;
}

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

bool warnsOutsideCage(const MethodInfo& info, bool haveExitFaces) {
  return !info.definedOutside || (info.outsideNeedsExitFaces && !haveExitFaces);
}

const std::vector<MethodInfo>& deformationMethods() {
  static const std::vector<MethodInfo> infos = [] {
    std::vector<MethodInfo> v;
    for (const auto& e : registry()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

std::string knownMethodNames() {
  std::string known;
  for (const auto& e : registry()) known += (known.empty() ? "" : ", ") + e.info.name;
  return known;
}

const MethodInfo& methodInfo(const std::string& name) {
  for (const auto& e : registry())
    if (e.info.name == name) return e.info;
  throw InvalidInput("unknown method '" + name + "' (known: " + knownMethodNames() + ")");
}

template <int D>
std::unique_ptr<DeformationMethod<D>> makeDeformationMethod(const std::string& name,
                                                            const MethodOptions& options) {
  for (const auto& e : registry()) {
    if (e.info.name != name) continue;
    if (options.scaleBlend && !e.info.supportsScaleBlend)
      throw InvalidInput("--scale-blend is not an option of method '" + name + "' (green only)");
    if (!options.exitFaces.empty() && !e.info.supportsExitFaces)
      throw InvalidInput("--exit-faces is not an option of method '" + name + "' (green only)");
    if (options.meshSize) {
      if (!e.info.supportsMeshSize)
        throw InvalidInput("--mesh-size is not an option of method '" + name + "' (harmonic only)");
      if (!(*options.meshSize >= kMinMeshSize && *options.meshSize <= kMaxMeshSize))
        throw InvalidInput("--mesh-size must be in [" + shortNumber(kMinMeshSize) + ", " +
                           shortNumber(kMaxMeshSize) + "] (relative to the cage diameter), not " +
                           shortNumber(*options.meshSize));
    }
    if constexpr (D == 2)
      return e.make2(options);
    else
      return e.make3(options);
  }
  throw InvalidInput("unknown method '" + name + "' (known: " + knownMethodNames() + ")");
}

template std::unique_ptr<DeformationMethod<2>> makeDeformationMethod<2>(const std::string&,
                                                                        const MethodOptions&);
template std::unique_ptr<DeformationMethod<3>> makeDeformationMethod<3>(const std::string&,
                                                                        const MethodOptions&);

}  // namespace gc
