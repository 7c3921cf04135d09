// `greencage deform`: deform points or a mesh by a deformed cage, optionally with distortion,
// block by block, every output committed only when all were written.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "core/deform/block_binding.h"
#include "core/deform/cage_deformer.h"
#include "core/deform/distortion.h"
#include "core/util/errors.h"
#include "core/util/memory_budget.h"
#include "core/io/mesh.h"
#include "core/io/output_files.h"
#include "core/io/points_io.h"

namespace gc {
namespace {

struct DeformOptions {
  std::string cage, deformedCage, points, mesh, method, exitFaces, distortionOut, out, maxMemory;
  std::optional<double> scaleBlend, meshSize;
  int threads = 0;
  std::size_t blockPoints = 0;  ///< 0: autoBlockPoints()
};

/// Deforms `points` (z ignored in 2D) block by block and writes the results: the points file
/// (or, for a mesh, `model` encoded with the deformed points) and the distortion table when asked
/// for. Every output is committed only when all of them were written.
template <int D>
void deformAndWrite(const Cage<D>& rest, const Cage<D>& deformed,
                    const std::vector<glm::dvec3>& points, const Mesh* model,
                    const DeformOptions& opt) {
  using Vec = typename Cage<D>::Vec;
  MethodOptions mopt;
  mopt.scaleBlend = opt.scaleBlend;
  mopt.exitFaces = parseExitFaces(opt.exitFaces);
  mopt.meshSize = opt.meshSize;
  CageDeformer<D> deformer(makeDeformationMethod<D>(opt.method, mopt));
  BindOptions bind;
  bind.threads = opt.threads;
  bind.gradients = !opt.distortionOut.empty();
  std::vector<Vec> planar;
  if constexpr (D == 2) planar = toPlanar(points);
  const std::vector<Vec>& in = [&]() -> const std::vector<Vec>& {
    if constexpr (D == 2)
      return planar;
    else
      return points;
  }();
  const std::size_t n = in.size(), columns = coefficientCount(deformer.method(), rest);
  const std::size_t block =
      std::min(opt.blockPoints > 0 ? roundBlockPoints(opt.blockPoints)
                                   : autoBlockPoints(columns, D, bind.gradients),
               roundBlockPoints(n));
  const std::size_t distortionColumns = D == 2 ? 2 : 1;

  MemoryEstimate memory;
  memory.add("input points", double(n) * (sizeof(glm::dvec3) + (D == 2 ? sizeof(Vec) : 0)));
  memory.add(std::string(bind.gradients ? "coordinates and gradients" : "coordinates") + " (" +
                 std::to_string(block) + " points x " + std::to_string(columns) +
                 " coefficients at a time)",
             boundBytes(block, columns, D, bind.gradients));
  memory.add("block results",
             double(block) * (sizeof(Vec) + (bind.gradients ? sizeof(glm::dmat3) : 0) +
                              (D + distortionColumns) * 8.0 * 4));
  // A mesh is encoded whole: its deformed points and the file text (about 3 x 25 bytes a point).
  if (model) memory.add("output mesh", double(n) * (sizeof(glm::dvec3) + 3 * 25.0));
  checkMemory(memory, opt.maxMemory, "deform");

  OutputFiles outputs;
  std::ostream* distortionOut = bind.gradients ? &outputs.open(opt.distortionOut) : nullptr;
  std::ostream& out = outputs.open(opt.out);
  std::vector<glm::dvec3> result;
  if (model) result = points;
  BindWarningCounts warnings;
  std::vector<Vec> moved(block);
  std::vector<typename CageDeformer<D>::Mat> J(bind.gradients ? block : 0);
  std::vector<double> rows;
  bindInBlocks(deformer, rest, in, bind, block, [&](std::size_t begin, std::size_t count) {
    countBindWarnings(deformer, mopt, in.data() + begin, count, warnings);
    deformer.deform(deformed, moved.data());
    if (model) {
      for (std::size_t i = 0; i < count; ++i)
        for (int k = 0; k < D; ++k) result[begin + i][k] = moved[i][k];
    } else {
      rows.resize(count * D);
      for (std::size_t i = 0; i < count; ++i)
        for (int k = 0; k < D; ++k) rows[i * D + k] = moved[i][k];
      writeTable(out, rows.data(), count, D, ' ');
    }
    if (distortionOut) {
      deformer.jacobians(deformed, J.data());
      rows.resize(count * distortionColumns);
      for (std::size_t i = 0; i < count; ++i) {
        rows[i * distortionColumns] = distortionRatio(J[i]);
        if constexpr (D == 2) rows[i * distortionColumns + 1] = conformalityResidual(J[i]);
      }
      writeTable(*distortionOut, rows.data(), count, distortionColumns, ' ');
    }
    if (!out || (distortionOut && !*distortionOut)) outputs.commit();  // throws the write error
  });
  if (model) {
    // "-": standard output, in the input mesh's format.
    const MeshFileFormat format =
        opt.out == "-" ? model->sourceFormat() : meshFileFormatOf(opt.out);
    const std::string bytes = model->encode(format, result);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  outputs.commit();
  reportBindWarnings(warnings);
}

int runDeform(const DeformOptions& opt) {
  if (opt.points.empty() == opt.mesh.empty())
    throw InvalidInput("deform needs exactly one of --points and --mesh");
  std::vector<std::string> warnings;
  const LoadedCage rest = loadCage(opt.cage, warnings);
  addSelfIntersectionWarning(rest, opt.cage, warnings);
  const LoadedCage deformed = loadDeformedCage(rest, opt.deformedCage);
  std::unique_ptr<Mesh> model;
  std::vector<glm::dvec3> points;
  if (!opt.mesh.empty()) {
    model = std::make_unique<Mesh>(readMesh(opt.mesh));
    if (opt.out != "-") meshFileFormatOf(opt.out);  // refuse an unknown format before any work
    points = model->points();
    warnings.insert(warnings.end(), model->warnings().begin(), model->warnings().end());
  } else {
    points = readPointsFile(opt.points, rest.dim);
  }
  printWarnings(warnings);
  if (rest.dim == 2)
    deformAndWrite<2>(rest.cage2, deformed.cage2, points, model.get(), opt);
  else
    deformAndWrite<3>(rest.cage3, deformed.cage3, points, model.get(), opt);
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
  cmd->add_option("--mesh", opt->mesh,
                  "Mesh (OBJ, glTF); output keeps every element, format by "
                  "the --out extension");
  cmd->add_option("--method", opt->method, knownMethodNames())->required();
  cmd->add_option(
      "--scale-blend", opt->scaleBlend,
      "Blend t of the stretch factors, s = t s_j + (1 - t), in [0, 1] (green; default 1)");
  cmd->add_option("--exit-faces", opt->exitFaces, "Comma-separated zero-based exit faces (green)");
  addMeshSizeOption(cmd, opt->meshSize);
  cmd->add_option("--distortion-out", opt->distortionOut,
                  "Per point: sigma_max/sigma_min of the Jacobian (2D: then the conformality "
                  "residual; '-': standard output)");
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  cmd->add_option("--out", opt->out,
                  "Output file ('-': standard output; a mesh then in its input format)")
      ->required();
  addMaxMemoryOption(cmd, opt->maxMemory);
  addBlockPointsOption(cmd, opt->blockPoints);
  return {cmd, [opt] { return runDeform(*opt); }};
}

}  // namespace gc
