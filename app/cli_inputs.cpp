// Command-line input helpers.
#include "app/cli_inputs.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "core/geometry/cage_self_intersections.h"
#include "core/geometry/winding_number.h"
#include "core/io/mesh.h"
#include "core/io/points_io.h"
#include "core/util/errors.h"

namespace gc {

std::vector<glm::dvec3> loadModelPoints(const std::string& path) {
  try {
    meshFileFormatOf(path);
  } catch (const InvalidInput&) {
    return readPointsFile(path, 3);
  }
  return readMesh(path).points();
}

std::vector<glm::dvec2> toPlanar(const std::vector<glm::dvec3>& points) {
  std::vector<glm::dvec2> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(p.x, p.y);
  return out;
}

std::vector<int> parseExitFaces(const std::string& list) {
  std::vector<int> out;
  if (list.empty()) return out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    int value = -1;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || value < 0)
      throw InvalidInput("--exit-faces: '" + item +
                         "' is not a zero-based face index (expected "
                         "a list like 3,7)");
    out.push_back(value);
    start = comma + 1;
  }
  return out;
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "greencage: warning: %s\n", w.c_str());
}

template <int D>
std::string selfIntersectionWarning(const Cage<D>& cage, const std::string& source) {
  const SelfIntersections found = findSelfIntersections(cage, 1);
  if (!found.any()) return "";
  return source + ": " + describeSelfIntersections(found, D) +
         ": the cage intersects or touches itself (its coordinates are still defined; harmonic "
         "coordinates refuse such a cage)";
}

template std::string selfIntersectionWarning<2>(const Cage2&, const std::string&);
template std::string selfIntersectionWarning<3>(const Cage3&, const std::string&);

void addSelfIntersectionWarning(const LoadedCage& cage, const std::string& source,
                                std::vector<std::string>& warnings) {
  const std::string w = cage.dim == 2 ? selfIntersectionWarning(cage.cage2, source)
                                      : selfIntersectionWarning(cage.cage3, source);
  if (!w.empty()) warnings.push_back(w);
}

template <int D>
void countBindWarnings(const CageDeformer<D>& deformer, const MethodOptions& options,
                       const typename Cage<D>::Vec* points, std::size_t count,
                       BindWarningCounts& counts) {
  const std::size_t onCage = deformer.stats().pointsOnCage;
  counts.onCage += onCage;
  if (!warnsOutsideCage(deformer.method().info(), !options.exitFaces.empty())) return;
  counts.outsideNote = deformer.method().info().outsideNote;
  // The bind counted them already when the method knows the winding number (Green's sum of phi).
  const BindStats& stats = deformer.stats();
  counts.outside += stats.outsideCounted ? stats.pointsOutside
                                         : countPointsOutside(deformer.restCage(), points, count, 0);
}

void reportBindWarnings(const BindWarningCounts& counts) {
  if (counts.onCage > 0)
    std::fprintf(stderr,
                 "greencage: warning: %zu point(s) lie on the cage; they get the principal value "
                 "(the boundary rule)\n",
                 counts.onCage);
  // Points on the cage are not among the outside ones (countPointsOutside, BindStats).
  if (counts.outside > 0)
    std::fprintf(stderr, "greencage: warning: %zu point(s) lie outside the cage; %s\n",
                 counts.outside, counts.outsideNote.c_str());
}

template <int D>
std::size_t coefficientCount(const DeformationMethod<D>& method, const Cage<D>& rest) {
  return method.numCoefficients(rest);
}

void checkStandardOutput() {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw IoError(std::string("standard output: cannot write: ") +
                  (errno != 0 ? std::strerror(errno) : "write error"));
}

void addMaxMemoryOption(CLI::App* cmd, std::string& value) {
  cmd->add_option("--max-memory", value,
                  "Refuse the job when it needs more memory than SIZE (e.g. 8G, 512M; default: "
                  "what the system reports available)");
}

void addMeshSizeOption(CLI::App* cmd, std::optional<double>& value) {
  char text[200];
  std::snprintf(text, sizeof text,
                "Target cell size of the interior mesh relative to the cage diameter, in [%g, %g] "
                "(harmonic; default: the method's, graded finer toward the cage vertices)",
                kMinMeshSize, kMaxMeshSize);
  cmd->add_option("--mesh-size", value, text);
}

void addBlockPointsOption(CLI::App* cmd, std::size_t& value) {
  cmd->add_option("--block-points", value, "Points bound at a time")->group("");
}

template void countBindWarnings<2>(const CageDeformer<2>&, const MethodOptions&, const glm::dvec2*,
                                   std::size_t, BindWarningCounts&);
template void countBindWarnings<3>(const CageDeformer<3>&, const MethodOptions&, const glm::dvec3*,
                                   std::size_t, BindWarningCounts&);
template std::size_t coefficientCount<2>(const DeformationMethod<2>&, const Cage2&);
template std::size_t coefficientCount<3>(const DeformationMethod<3>&, const Cage3&);

}  // namespace gc
