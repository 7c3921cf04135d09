// `greencage bench`: binding, deformation, partial-update and Jacobian timings (medians).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_inputs.h"
#include "app/command.h"
#include "app/editor_bench.h"
#include "app/machine_info.h"
#include "app/median.h"
#include "app/render_bench.h"
#include "core/cagegen/cage_benchmark_models.h"
#include "core/cagegen/mesh_cage.h"
#include "core/deform/block_binding.h"
#include "core/io/mesh.h"
#include "core/deform/cage_deformer.h"
#include "core/util/errors.h"
#include "core/util/memory_budget.h"
#include "core/util/page_buffer.h"
#include "core/util/parallel_for.h"
#include "core/geometry/procedural_shapes.h"
#include "core/scene/scene_from_files.h"

namespace gc {
namespace {

struct BenchOptions {
  std::string cage, mesh, method = deformationMethods().front().name, maxMemory;
  std::optional<double> meshSize;
  int runs = 3;
  int threads = 0;
  bool render = false;
  bool editor = false;
  bool editorBind = false;
  int editorFrames = 60;
  bool cages = false;
  int cageVertices = kDefaultCageVertices;
};

template <typename F>
double timeSeconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print(const std::string& prefix, const char* name, double value) {
  std::printf("%s%s: %.6g\n", prefix.c_str(), name, value);
}

/// Times one model/cage pair and prints its figures, each name prefixed by `prefix`.
template <int D>
void benchCase(const std::string& prefix, const Cage<D>& cage,
               const std::vector<typename Cage<D>::Vec>& points, const BenchOptions& opt) {
  using Vec = typename Cage<D>::Vec;
  MethodOptions methodOptions;
  methodOptions.meshSize = opt.meshSize;
  CageDeformer<D> deformer(makeDeformationMethod<D>(opt.method, methodOptions));
  // Every point is bound at once, float coordinates and gradients (half the bytes of boundBytes'
  // doubles; it counts the old binding alive while the next run's is made), then deformed.
  const std::size_t nc = coefficientCount(deformer.method(), cage);
  MemoryEstimate memory;
  memory.add("coordinates and gradients (" + std::to_string(points.size()) + " points x " +
                 std::to_string(nc) + " coefficients, float)",
             boundBytes(points.size(), nc, D, true) / 2);  // float: half of double
  memory.add("results",
             double(points.size()) * (sizeof(Vec) + sizeof(typename CageDeformer<D>::Mat)));
  checkMemory(
      memory, opt.maxMemory,
      "bench " + (prefix.empty() ? std::string("case") : prefix.substr(0, prefix.size() - 1)));
  BindOptions bind;
  bind.threads = opt.threads;
  bind.precision = Precision::Single;
  // Each kind of bind first on fresh pages (as the first bind of a model in a process: every page
  // of the new storage faults in), then, after one more to fill the page cache, `runs` times on
  // reused pages (as every later bind of the same size): the medians of those are the figures.
  // A kernel with a setup (harmonic: meshing, factorisation, solves) makes it in the first bind
  // only: later binds of the same rest cage reuse it.
  std::vector<double> bindTimes, gradientTimes;
  double firstBind = 0, firstGradients = 0;
  BindStats setupStats;
  for (const bool gradients : {false, true}) {
    bind.gradients = gradients;
    dropPageCache();
    const double first = timeSeconds([&] { deformer.bind(cage, points, bind); });
    (gradients ? firstGradients : firstBind) = first;
    if (!gradients) setupStats = deformer.stats();
    deformer.bind(cage, points, bind);
    for (int r = 0; r < opt.runs; ++r) {
      deformer.bind(cage, points, bind);
      (gradients ? gradientTimes : bindTimes).push_back(deformer.stats().seconds);
    }
  }
  // A moderate edit, then one cage vertex moved for the partial update.
  Cage<D> edited = cage;
  const double diam = cageDiameter(cage);
  for (std::size_t i = 0; i < edited.vertices.size(); ++i)
    edited.vertices[i][0] += 0.02 * diam * std::sin(double(i));
  std::vector<Vec> out(points.size());
  std::vector<typename CageDeformer<D>::Mat> jac(points.size());
  const int deformRuns = std::max(5, opt.runs * 5);
  std::vector<double> deformTimes, partialTimes, jacobianTimes;
  for (int r = 0; r < deformRuns; ++r) {
    deformTimes.push_back(timeSeconds([&] { deformer.deform(edited, out.data()); }));
    Cage<D> moved = edited;
    moved.vertices[r % moved.vertices.size()][0] += 0.01 * diam;
    partialTimes.push_back(timeSeconds([&] { deformer.deformPartial(moved, out.data()); }));
    jacobianTimes.push_back(timeSeconds([&] { deformer.jacobians(edited, jac.data()); }));
  }
  const double pairs = double(points.size()) * double(cage.numFaces());
  std::printf("%smethod: %s\n", prefix.c_str(), opt.method.c_str());
  print(prefix, "points", double(points.size()));
  print(prefix, "cage_vertices", double(cage.numVertices()));
  print(prefix, "cage_faces", double(cage.numFaces()));
  print(prefix, "coefficients", double(deformer.numCoefficients()));
  print(prefix, "bind_seconds", median(bindTimes));
  print(prefix, "bind_pairs_per_second", pairs / median(bindTimes));
  print(prefix, "bind_with_gradients_seconds", median(gradientTimes));
  print(prefix, "gradient_cost", median(gradientTimes) / median(bindTimes));
  print(prefix, "first_bind_seconds", firstBind);
  print(prefix, "first_bind_with_gradients_seconds", firstGradients);
  if (!setupStats.setupFigures.empty()) {
    // The first bind's setup, included in first_bind_seconds.
    print(prefix, "setup_seconds", setupStats.setupSeconds);
    for (const auto& [name, value] : setupStats.setupFigures) {
      std::string key = "setup_" + name;
      std::replace(key.begin(), key.end(), ' ', '_');
      print(prefix, key.c_str(), value);
    }
  }
  print(prefix, "deform_seconds", median(deformTimes));
  print(prefix, "partial_deform_seconds", median(partialTimes));
  print(prefix, "jacobian_seconds", median(jacobianTimes));
  print(prefix, "coordinate_bytes", double(deformer.coordinateBytes()));
  print(prefix, "gradient_bytes", double(deformer.gradientBytes()));
  print(prefix, "bytes_per_coefficient", 4);
  std::fflush(stdout);
}

/// Runs `bench` on each of the editor benchmarks' scenes, with the prefix of its figures: the given
/// files (no prefix), or the generated cases as meshes in their cages (`generatedCases` of them:
/// the 173K Armadillo size, then the 1M Raptor size, each made when its turn comes), showing
/// --method.
void forEachEditorBenchScene(const BenchOptions& opt, int generatedCases,
                             const std::function<void(const std::string&, Scene)>& bench) {
  if (!opt.cage.empty()) {
    Scene scene = sceneFromFiles({opt.mesh, opt.cage});
    scene.view = {opt.method};
    scene.meshSize = opt.meshSize;
    bench("", std::move(scene));
    return;
  }
  const glm::dvec3 radii(1.0, 0.7, 1.6);
  auto generated = [&](const std::string& name, const Cage3& cage, const Cage3& mesh) {
    Scene scene;
    scene.dim = 3;
    scene.name = name;
    scene.model.positions = mesh.vertices;
    scene.model.triangles = mesh.faces;
    scene.restCage3 = scene.deformedCage3 = cage;
    scene.view = {opt.method};
    scene.meshSize = opt.meshSize;
    bench(name + ".", std::move(scene));
  };
  generated("armadillo173k", makeUvSphereCage(9, 12, radii),
            makeUvSphereCage(294, 588, radii * 0.8));
  if (generatedCases > 1)
    generated("raptor1m", makeUvSphereCage(2, 7, radii), makeUvSphereCage(707, 1414, radii * 0.6));
}

/// The editor dragging a vertex.
int runEditorBench(const BenchOptions& opt) {
  printRendererLine();
  forEachEditorBenchScene(opt, 2, [&](const std::string& prefix, Scene scene) {
    benchEditorDrag(prefix, std::move(scene), opt.editorFrames, glm::ivec2(1280, 800));
  });
  return 0;
}

/// The editor's binds against the same binds made directly (the 173K case when generated).
int runEditorBindBench(const BenchOptions& opt) {
  printRendererLine();
  forEachEditorBenchScene(opt, 1, [&](const std::string& prefix, Scene scene) {
    benchEditorBind(prefix, std::move(scene), glm::ivec2(1280, 800), opt.runs);
  });
  return 0;
}

/// Generated cages for the benchmark models (and --mesh): time (median), size and every check.
int runCageBench(const BenchOptions& opt) {
  std::vector<BenchmarkModel> models = cageBenchmarkModels();
  // The speed anchor: about 100K vertices (8 capsules of 2 + 64 x 196 vertices: 100,368).
  BenchmarkModel large = makeCapsuleAnimal(64, 196);
  large.name = "animal100k";
  models.push_back(std::move(large));
  if (!opt.mesh.empty()) {
    const Mesh mesh = readMesh(opt.mesh);
    BenchmarkModel m;
    m.name = "mesh";
    m.points = mesh.points();
    m.triangles = mesh.triangles();
    models.push_back(std::move(m));
  }
  for (const BenchmarkModel& m : models) {
    const std::string prefix = m.name + ".";
    MeshCageOptions options;
    options.vertices = opt.cageVertices;
    MeshCageReport report;
    std::vector<double> seconds;
    for (int run = 0; run < opt.runs; ++run) {
      generateMeshCage(m.points, m.triangles, options, &report);
      seconds.push_back(report.seconds);
    }
    print(prefix, "model_vertices", double(m.points.size()));
    print(prefix, "cage_seconds", median(seconds));
    print(prefix, "wrap_seconds", report.wrapSeconds);
    print(prefix, "simplify_seconds", report.simplifySeconds);
    print(prefix, "check_seconds", report.checkSeconds);
    print(prefix, "wrap_attempts", report.attempts);
    print(prefix, "cage_vertices", double(report.vertices));
    print(prefix, "cage_faces", double(report.faces));
    print(prefix, "cage_components", report.components);
    print(prefix, "cage_genus", report.genus);
    print(prefix, "min_winding", report.fit.minWinding);
    print(prefix, "vertices_outside", double(report.fit.verticesOutside));
    print(prefix, "edge_crossings", double(report.fit.edgeCrossings));
    print(prefix, "max_distance", report.fit.maxDistance);
    print(prefix, "mean_distance", report.fit.meanDistance);
    print(prefix, "self_intersections", double(report.selfIntersections));
    std::fflush(stdout);
  }
  return 0;
}

int runBench(const BenchOptions& opt) {
  if (opt.runs < 1) throw InvalidInput("--runs must be at least 1");
  if (opt.cage.empty() != opt.mesh.empty() && !(opt.cages && opt.cage.empty()))
    throw InvalidInput(opt.cages ? "bench --cages takes --mesh (a model to make a cage for), not --cage"
                                 : "bench needs both --cage and --mesh, or neither");
  std::printf("cpu_model: %s\n", cpuModel().c_str());
  std::printf("cores: %d\n", hardwareThreads());
  std::printf("threads: %d\n", resolveThreads(opt.threads));
  std::printf("runs: %d\n", opt.runs);
  if (opt.editor) return runEditorBench(opt);
  if (opt.editorBind) return runEditorBindBench(opt);
  if (opt.cages) return runCageBench(opt);
  if (!opt.cage.empty()) {
    std::vector<std::string> warnings;
    const LoadedCage cage = loadCage(opt.cage, warnings);
    const std::vector<glm::dvec3> points = loadModelPoints(opt.mesh);
    printWarnings(warnings);
    if (cage.dim == 2)
      benchCase<2>("", cage.cage2, toPlanar(points), opt);
    else
      benchCase<3>("", cage.cage3, points, opt);
    return 0;
  }
  // The paper's Table 1 sizes: Armadillo (173K points, cage 110 / 216), Raptor (1M, 16 / 28).
  const glm::dvec3 radii(1.0, 0.7, 1.6);
  const Cage3 armadillo = makeUvSphereCage(9, 12, radii);
  benchCase<3>("armadillo173k.", armadillo, samplePointsInEllipsoid(173000, radii * 0.8, 1), opt);
  const Cage3 raptor = makeUvSphereCage(2, 7, radii);
  benchCase<3>("raptor1m.", raptor, samplePointsInEllipsoid(1000000, radii * 0.6, 2), opt);
  // 2D: 100K points inside a concave 20-vertex star.
  const Cage2 star = makeStarCage(10, 0.55, 1.0);
  benchCase<2>("star2d.", star, samplePointsInCage(star, 100000, 3), opt);
  if (opt.render) {
    // Frame times need triangle meshes: ellipsoid surfaces of 173K and 1M vertices in the cages.
    printRendererLine();
    auto twisted = [](Cage3 c) {
      twistAboutX(c.vertices, -1.0, 1.0, 0.15);
      return c;
    };
    benchFrames("armadillo173k.", armadillo, twisted(armadillo),
                makeUvSphereCage(294, 588, radii * 0.8), opt.method, opt.runs, opt.threads);
    benchFrames("raptor1m.", raptor, twisted(raptor), makeUvSphereCage(707, 1414, radii * 0.6),
                opt.method, opt.runs, opt.threads);
  }
  return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Measure binding, deformation, partial update and Jacobian times (medians). Without files: "
      "generated cases of the paper's Table 1 sizes (173K points in a 110/216 cage, 1M points in "
      "a 16/28 cage) and a 2D one (100K points in a 20-vertex star). Prints one 'name: value' line per figure.");
  cmd->add_option("--cage", opt->cage, "Rest cage (OBJ, .cage2)");
  cmd->add_option("--mesh", opt->mesh, "Model whose vertices are bound (OBJ, glTF) or points file");
  cmd->add_option("--method", opt->method, knownMethodNames())->capture_default_str();
  cmd->add_option("--runs", opt->runs, "Runs per figure (medians)")->capture_default_str();
  addMeshSizeOption(cmd, opt->meshSize);
  cmd->add_option("--threads", opt->threads, "Threads (0: all)")->capture_default_str();
  cmd->add_flag("--editor", opt->editor,
                "Time the editor's frames (1280x800 headless window, UI included) while a cage "
                "vertex is dragged, for the generated cases as meshes or for --cage/--mesh");
  cmd->add_flag("--editor-bind", opt->editorBind,
                "Time the editor's binds (opened in a headless window, drawing as the window does "
                "while binding) beside the same binds made directly, without and with gradients");
  cmd->add_option("--editor-frames", opt->editorFrames, "Frames of the --editor drag")
      ->capture_default_str();
  addMaxMemoryOption(cmd, opt->maxMemory);
  cmd->add_flag("--cages", opt->cages,
                "Time generated cages instead: for models made in code (sphere, a four-legged "
                "animal of capsules, a torus, a thin plate, two boxes, a 100K-vertex animal) and "
                "--mesh when given; prints time, size, enclosure (min winding number at model "
                "vertices, model-edge crossings), distances (/ diagonal) and self-intersections");
  cmd->add_option("--vertices", opt->cageVertices, "Vertex budget of the --cages cages")
      ->capture_default_str();
  cmd->add_flag(
      "--render", opt->render,
      "Also time 1280x720 frames of the generated cases (CPU deformation + upload + draw, "
      "and GPU deformation + draw) on the headless GL");
  return {cmd, [opt] { return runBench(*opt); }};
}

}  // namespace gc
