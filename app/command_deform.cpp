// `greencage deform`: deform points or a mesh by a deformed cage, optionally with distortion.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "core/cage_deformer.h"
#include "core/distortion.h"
#include "core/errors.h"
#include "core/mesh.h"
#include "core/points_io.h"

namespace gc {
namespace {

struct DeformOptions {
  std::string cage, deformedCage, points, mesh, method, exitFaces, distortionOut, out;
  std::optional<double> scaleBlend;
  int threads = 0;
};

/// Deforms `points` (z ignored in 2D) and fills the distortion table when asked for.
template <int D>
std::vector<glm::dvec3> deformPoints(const Cage<D>& rest, const Cage<D>& deformed,
                                     const std::vector<glm::dvec3>& points,
                                     const DeformOptions& opt, std::vector<double>& distortion) {
  using Vec = typename Cage<D>::Vec;
  MethodOptions mopt;
  mopt.scaleBlend = opt.scaleBlend;
  mopt.exitFaces = parseExitFaces(opt.exitFaces);
  CageDeformer<D> deformer(makeDeformationMethod<D>(opt.method, mopt));
  BindOptions bind;
  bind.threads = opt.threads;
  bind.gradients = !opt.distortionOut.empty();
  std::vector<Vec> in;
  if constexpr (D == 2)
    in = toPlanar(points);
  else
    in = points;
  deformer.bind(rest, in, bind);
  reportBindWarnings(deformer, mopt);
  std::vector<Vec> out(in.size());
  deformer.deform(deformed, out.data());
  std::vector<glm::dvec3> result = points;
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < D; ++k) result[i][k] = out[i][k];
  if (bind.gradients) {
    std::vector<typename CageDeformer<D>::Mat> J(in.size());
    deformer.jacobians(deformed, J.data());
    const std::size_t cols = D == 2 ? 2 : 1;
    distortion.resize(J.size() * cols);
    for (std::size_t i = 0; i < J.size(); ++i) {
      distortion[i * cols] = distortionRatio(J[i]);
      if constexpr (D == 2) distortion[i * cols + 1] = conformalityResidual(J[i]);
    }
  }
  return result;
}

int runDeform(const DeformOptions& opt) {
  if (opt.points.empty() == opt.mesh.empty())
    throw InvalidInput("deform needs exactly one of --points and --mesh");
  std::vector<std::string> warnings;
  const LoadedCage rest = loadCage(opt.cage, warnings);
  const LoadedCage deformed = loadDeformedCage(rest, opt.deformedCage);
  std::unique_ptr<Mesh> model;
  std::vector<glm::dvec3> points;
  if (!opt.mesh.empty()) {
    model = std::make_unique<Mesh>(readMesh(opt.mesh));
    meshFileFormatOf(opt.out);  // refuse an unknown output format before any work
    points = model->points();
    warnings.insert(warnings.end(), model->warnings().begin(), model->warnings().end());
  } else {
    points = readPointsFile(opt.points, rest.dim);
  }
  printWarnings(warnings);
  std::vector<double> distortion;
  const std::vector<glm::dvec3> result =
      rest.dim == 2 ? deformPoints<2>(rest.cage2, deformed.cage2, points, opt, distortion)
                    : deformPoints<3>(rest.cage3, deformed.cage3, points, opt, distortion);
  if (!opt.distortionOut.empty())
    writeTableFile(opt.distortionOut, distortion.data(), result.size(), rest.dim == 2 ? 2 : 1, ' ');
  if (model)
    model->write(opt.out, result);
  else
    writePointsFile(opt.out, result, rest.dim);
  return 0;
}

}  // namespace

Command addDeformCommand(CLI::App& app) {
  auto opt = std::make_shared<DeformOptions>();
  CLI::App* cmd = app.add_subcommand(
      "deform", "Deform points or a mesh bound to a rest cage by a deformed cage (same faces).");
  cmd->add_option("--cage", opt->cage, "Rest cage (OBJ 3D or 2D, .cage2)")->required();
  cmd->add_option("--deformed-cage", opt->deformedCage, "Deformed cage, same vertex and face count")
      ->required();
  cmd->add_option("--points", opt->points, "Points file (output: one point per line)");
  cmd->add_option("--mesh", opt->mesh, "Mesh (OBJ, glTF); output keeps every element, format by "
                                       "the --out extension");
  cmd->add_option("--method", opt->method, "green or mvc")->required();
  cmd->add_option("--scale-blend", opt->scaleBlend,
                  "Blend t of the stretch factors, s = t s_j + (1 - t), in [0, 1] (green; default 1)");
  cmd->add_option("--exit-faces", opt->exitFaces, "Comma-separated zero-based exit faces (green)");
  cmd->add_option("--distortion-out", opt->distortionOut,
                  "Per point: sigma_max/sigma_min of the Jacobian (2D: then the conformality "
                  "residual)");
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  cmd->add_option("--out", opt->out, "Output file")->required();
  return {cmd, [opt] { return runDeform(*opt); }};
}

}  // namespace gc
