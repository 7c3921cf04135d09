// `greencage coords`: the coordinates of points with respect to a cage, as CSV, computed and
// written block by block.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "core/deform/block_binding.h"
#include "core/deform/cage_deformer.h"
#include "core/deform/deformation_method.h"
#include "core/io/output_files.h"
#include "core/io/points_io.h"
#include "core/util/memory_budget.h"

namespace gc {
namespace {

struct CoordsOptions {
  std::string cage, points, method, exitFaces, out = "-", maxMemory;
  std::optional<double> meshSize;
  int threads = 0;
  std::size_t blockPoints = 0;  ///< 0: autoBlockPoints()
};

template <int D>
void writeCoords(const Cage<D>& cage, const std::vector<typename Cage<D>::Vec>& points,
                 const CoordsOptions& opt) {
  MethodOptions mopt;
  mopt.exitFaces = parseExitFaces(opt.exitFaces);
  mopt.meshSize = opt.meshSize;
  CageDeformer<D> deformer(makeDeformationMethod<D>(opt.method, mopt));
  const std::size_t columns = coefficientCount(deformer.method(), cage);
  const std::size_t block = std::min(
      opt.blockPoints > 0 ? roundBlockPoints(opt.blockPoints) : autoBlockPoints(columns, D, false),
      roundBlockPoints(points.size()));
  MemoryEstimate memory;
  memory.add("input points", double(points.size()) * (sizeof(glm::dvec3) + (D == 2 ? 16 : 0)));
  memory.add("coordinates (" + std::to_string(block) + " points x " + std::to_string(columns) +
                 " coefficients at a time)",
             boundBytes(block, columns, D, false));
  memory.add("output rows", double(block) * double(columns) * (8 + 25));
  checkMemory(memory, opt.maxMemory, "coords");

  OutputFiles outputs;
  std::ostream& out = outputs.open(opt.out);
  BindOptions bind;
  bind.threads = opt.threads;
  BindWarningCounts warnings;
  std::vector<double> table;
  bindInBlocks(deformer, cage, points, bind, block, [&](std::size_t begin, std::size_t count) {
    table.resize(count * columns);
    for (std::size_t p = 0; p < count; ++p) deformer.coordinateRow(p, &table[p * columns]);
    writeCsv(out, table.data(), count, columns);
    countBindWarnings(deformer, mopt, points.data() + begin, count, warnings);
    if (!out) outputs.commit();  // a write failed: stop now (commit throws the reason)
  });
  outputs.commit();
  reportBindWarnings(warnings);
}

int runCoords(const CoordsOptions& opt) {
  std::vector<std::string> warnings;
  const LoadedCage cage = loadCage(opt.cage, warnings);
  addSelfIntersectionWarning(cage, opt.cage, warnings);
  const std::vector<glm::dvec3> points = readPointsFile(opt.points, cage.dim);
  printWarnings(warnings);
  if (cage.dim == 2)
    writeCoords<2>(cage.cage2, toPlanar(points), opt);
  else
    writeCoords<3>(cage.cage3, points, opt);
  return 0;
}

}  // namespace

Command addCoordsCommand(CLI::App& app) {
  auto opt = std::make_shared<CoordsOptions>();
  std::string columns;
  for (const MethodInfo& m : deformationMethods())
    columns += (columns.empty() ? "" : "; ") + m.name + ": " + m.coordinateColumns;
  CLI::App* cmd = app.add_subcommand(
      "coords",
      "Compute the coordinates of points with respect to a cage. CSV, one row per point, "
      "%.17g: " +
          columns + ".");
  cmd->add_option("--cage", opt->cage, "Rest cage (OBJ 3D or 2D, .cage2)")->required();
  cmd->add_option("--points", opt->points, "Points file: one point per line")->required();
  cmd->add_option("--method", opt->method, knownMethodNames())->required();
  cmd->add_option("--exit-faces", opt->exitFaces,
                  "Comma-separated zero-based exit faces (green): exterior points take the "
                  "extension through the nearest");
  addMeshSizeOption(cmd, opt->meshSize);
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output CSV (default and '-': standard output)");
  addMaxMemoryOption(cmd, opt->maxMemory);
  addBlockPointsOption(cmd, opt->blockPoints);
  return {cmd, [opt] { return runCoords(*opt); }};
}

}  // namespace gc
