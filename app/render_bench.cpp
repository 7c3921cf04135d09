// Frame timings for the CPU and GPU deformation paths.
#include "app/render_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/deform/cage_deformer.h"
#include "core/scene/scene.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gpu_deformer.h"
#include "render/scene_renderer.h"

namespace gc {
namespace {

struct Headless {
  std::unique_ptr<GlContext> context;
  std::string renderer;
};

Headless& headless() {
  static Headless h = [] {
    Headless x;
    x.context = createHeadlessContext("auto");
    x.renderer = loadGl(*x.context);
    return x;
  }();
  return h;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void printRendererLine() { std::printf("renderer: %s\n", headless().renderer.c_str()); }

const std::string& benchGlRenderer() {
  Headless& h = headless();
  h.context->makeCurrent();
  return h.renderer;
}

void benchFrames(const std::string& prefix, const Cage3& cage, const Cage3& deformed,
                 const Cage3& mesh, const std::string& method, int runs, int threads) {
  headless();
  Scene scene;
  scene.dim = 3;
  scene.name = prefix;
  scene.model.positions = mesh.vertices;
  scene.model.triangles = mesh.faces;
  scene.restCage3 = cage;
  scene.deformedCage3 = deformed;
  scene.view = {method};
  CageDeformer<3> deformer(makeDeformationMethod<3>(method, {}));
  BindOptions bind;
  bind.threads = threads;
  bind.precision = Precision::Single;
  deformer.bind(cage, mesh.vertices, bind);
  const int width = 1280, height = 720;
  Framebuffer target(width, height);
  SceneRenderer renderer;
  // Frame the camera once, then keep it (no per-frame bounds read-back).
  FrameInput frame;
  frame.scene = &scene;
  std::vector<glm::dvec3> positions(mesh.vertices.size());
  deformer.deform(deformed, positions.data());
  frame.of(method).positions = &positions;
  scene.camera = renderer.layout(frame, width, height).front().camera;
  scene.camera.autoFrame = false;
  using Clock = std::chrono::steady_clock;
  std::vector<double> cpu, gpu;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    deformer.deform(deformed, positions.data());
    renderer.render(frame, target);
    glFinish();
    cpu.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::string why;
  if (GpuDeformer::fits(mesh.vertices.size(), deformer.numCoefficients(), &why)) {
    GpuDeformer gpuDeformer(deformer);
    renderer.prepare(scene);
    FrameInput gpuFrame;
    gpuFrame.scene = &scene;
    gpuFrame.gpuPositions = true;
    const unsigned buffer = renderer.modelBuffers(method).positionBuffer();
    for (int r = 0; r < runs; ++r) {
      const auto t0 = Clock::now();
      gpuDeformer.deform(deformer, deformed, buffer);
      renderer.render(gpuFrame, target);
      glFinish();
      gpu.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
  } else {
    std::printf("%sframe_gpu_note: %s\n", prefix.c_str(), why.c_str());
  }
  std::printf("%sframe_size: %dx%d\n", prefix.c_str(), width, height);
  std::printf("%sframe_cpu_seconds: %.6g\n", prefix.c_str(), medianOf(cpu));
  if (!gpu.empty()) std::printf("%sframe_gpu_seconds: %.6g\n", prefix.c_str(), medianOf(gpu));
  std::fflush(stdout);
}

}  // namespace gc
