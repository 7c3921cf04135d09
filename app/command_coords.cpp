// `greencage coords`: the coordinates of points with respect to a cage, as CSV.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "core/cage_deformer.h"
#include "core/points_io.h"

namespace gc {
namespace {

struct CoordsOptions {
  std::string cage, points, method, exitFaces, out;
  int threads = 0;
};

template <int D>
void computeCoords(const Cage<D>& cage, const std::vector<typename Cage<D>::Vec>& points,
                   const CoordsOptions& opt, std::vector<double>& table, std::size_t& columns) {
  MethodOptions mopt;
  mopt.exitFaces = parseExitFaces(opt.exitFaces);
  CageDeformer<D> deformer(makeDeformationMethod<D>(opt.method, mopt));
  BindOptions bind;
  bind.threads = opt.threads;
  deformer.bind(cage, points, bind);
  columns = deformer.numCoefficients();
  table.resize(points.size() * columns);
  for (std::size_t p = 0; p < points.size(); ++p) deformer.coordinateRow(p, &table[p * columns]);
  reportBindWarnings(deformer, mopt);
}

int runCoords(const CoordsOptions& opt) {
  std::vector<std::string> warnings;
  const LoadedCage cage = loadCage(opt.cage, warnings);
  const std::vector<glm::dvec3> points = readPointsFile(opt.points, cage.dim);
  printWarnings(warnings);
  std::vector<double> table;
  std::size_t columns = 0;
  if (cage.dim == 2)
    computeCoords<2>(cage.cage2, toPlanar(points), opt, table, columns);
  else
    computeCoords<3>(cage.cage3, points, opt, table, columns);
  if (opt.out.empty())
    writeCsv(std::cout, table.data(), points.size(), columns);
  else
    writeCsvFile(opt.out, table.data(), points.size(), columns);
  return 0;
}

}  // namespace

Command addCoordsCommand(CLI::App& app) {
  auto opt = std::make_shared<CoordsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "coords",
      "Compute the coordinates of points with respect to a cage. CSV, one row per point, %.17g: "
      "green: phi_0..phi_{nv-1} then psi_0..psi_{nf-1}; mvc: lambda_0..lambda_{nv-1}.");
  cmd->add_option("--cage", opt->cage, "Rest cage (OBJ 3D or 2D, .cage2)")->required();
  cmd->add_option("--points", opt->points, "Points file: one point per line")->required();
  cmd->add_option("--method", opt->method, "green or mvc")->required();
  cmd->add_option("--exit-faces", opt->exitFaces,
                  "Comma-separated zero-based exit faces (green): exterior points take the "
                  "extension through the nearest");
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output CSV (default: standard output)");
  return {cmd, [opt] { return runCoords(*opt); }};
}

}  // namespace gc
