// Binding (parallel, cancellable), full and partial deformation, Jacobians.
#include "core/deform/cage_deformer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <type_traits>

#include "core/util/errors.h"
#include "core/coordinates/linear_combination.h"
#include "core/util/parallel_for.h"

namespace gc {
namespace {

constexpr std::size_t kPointsPerChunk = 128;
/// A chunk's coefficients and gradients should stay in the core's cache (256 KiB of doubles),
/// between the kernel writing them and the copy into the bound matrices reading them back.
constexpr double kChunkScratchBytes = 256.0 * 1024;

/// Points per parallel chunk: kPointsPerChunk, fewer (whole 16-point gradient tiles, at least
/// one) when that many points' coefficients and double gradients would outgrow kChunkScratchBytes
/// (float gradients go straight to their matrices).
std::size_t pointsPerChunk(std::size_t coefficients, int dim, bool doubleGradients) {
  const double perPoint = 8.0 * double(coefficients) * (doubleGradients ? 1.0 + dim : 1.0);
  const std::size_t fit = std::size_t(kChunkScratchBytes / std::max(perPoint, 1.0)) / 16 * 16;
  return std::clamp<std::size_t>(fit, 16, kPointsPerChunk);
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

template <int D>
CageDeformer<D>::CageDeformer(std::unique_ptr<DeformationMethod<D>> method)
    : method_(std::move(method)) {}

template <int D>
template <typename Real>
void CageDeformer<D>::bindInto(Storage<Real>& storage, const CoordinateKernel<D>& kernel,
                               const std::vector<Vec>& points, const BindOptions& options,
                               BindStats& stats, const Cage<D>& rest) {
  const std::size_t n = points.size(), nc = static_cast<std::size_t>(kernel.numCoefficients());
  const int threads = resolveThreads(options.threads);
  storage.weights = CoordinateMatrix<Real>(n, nc);
  if (options.gradients)
    for (auto& g : storage.gradients) g = GradientMatrix<Real>(n, nc);
  std::atomic<std::size_t> onCage{0}, outside{0};
  double probe = 0.0;
  // Asked with no vertices: whether the method knows the winding number from its coordinates.
  const bool countsOutside = method_->windingFromCoordinates(nullptr, 0, probe);
  const std::size_t nv = rest.numVertices();
  const auto t0 = std::chrono::steady_clock::now();
  // Float gradients are written by the kernel into their matrices; double ones go through a
  // buffer of the chunk's.
  constexpr bool kSingle = std::is_same_v<Real, float>;
  parallelFor(
      n, pointsPerChunk(nc, D, options.gradients && !kSingle), threads,
      [&](std::size_t begin, std::size_t end) {
        const int count = static_cast<int>(end - begin);
        // Coefficients and gradients of the chunk from one pass of the kernel, into buffers each
        // thread keeps (a fresh gradient buffer per chunk is large enough for malloc to map and
        // zero new pages every time: that cost as much as the gradients themselves).
        thread_local std::vector<double> coeffs, grads;
        thread_local std::unique_ptr<bool[]> flagStore;
        thread_local std::size_t flagCapacity = 0;
        coeffs.resize(static_cast<std::size_t>(count) * nc);
        if (options.gradients && !kSingle) grads.resize(static_cast<std::size_t>(count) * nc * D);
        if (flagCapacity < static_cast<std::size_t>(count)) {
          flagStore.reset(new bool[static_cast<std::size_t>(count)]);
          flagCapacity = static_cast<std::size_t>(count);
        }
        bool* flags = flagStore.get();
        const Vec* at = points.data() + begin;
        if constexpr (kSingle) {
          if (options.gradients)
            kernel.evaluateManyFloatGradients(at, count, coeffs.data(), storage.gradients, begin, flags);
          else
            kernel.evaluateMany(at, count, coeffs.data(), nullptr, flags);
        } else {
          kernel.evaluateMany(at, count, coeffs.data(), options.gradients ? grads.data() : nullptr, flags);
        }
        std::size_t local = 0, localOutside = 0;
        for (int i = 0; i < count; ++i) {
          double* row = coeffs.data() + static_cast<std::size_t>(i) * nc;
          double winding = 1.0;
          if (countsOutside && !flags[i] && method_->windingFromCoordinates(row, nv, winding))
            localOutside += winding < 0.5 - 1e-9 ? 1 : 0;
          if (flags[i] && options.interiorOnCage)
            method_->toInteriorLimit(rest, points[begin + std::size_t(i)], row);
          local += flags[i] ? 1 : 0;
        }
        storage.weights.setRows(begin, static_cast<std::size_t>(count), coeffs.data(), nc);
        if (options.gradients && !kSingle)
          for (int k = 0; k < D; ++k)
            storage.gradients[k].setColumns(begin, static_cast<std::size_t>(count),
                                            grads.data() + static_cast<std::size_t>(k) * count,
                                            static_cast<std::size_t>(D) * count);
        onCage += local;
        outside += localOutside;
      },
      options.progress, options.cancel);
  stats.seconds = secondsSince(t0);
  stats.pointsOnCage = onCage.load();
  stats.outsideCounted = countsOutside;
  stats.pointsOutside = outside.load();
}

namespace {

/// The last kernel with a setup (harmonic's mesh and solves) made in the process, for its key
/// (DeformationMethod::kernelKey) and rest cage.
template <int D>
struct SharedKernel {
  std::mutex mutex;
  std::string key;
  Cage<D> rest;
  std::shared_ptr<const CoordinateKernel<D>> kernel;
  std::vector<std::pair<std::string, double>> figures;
};

template <int D>
SharedKernel<D>& sharedKernel() {
  static SharedKernel<D> shared;
  return shared;
}

template <int D>
bool sameCage(const Cage<D>& a, const Cage<D>& b) {
  return a.vertices == b.vertices && a.faces == b.faces;
}

}  // namespace

template <int D>
void CageDeformer<D>::bind(const Cage<D>& rest, const std::vector<Vec>& points,
                           const BindOptions& options) {
  if (points.empty()) throw InvalidInput("there are no points to bind");
  const bool costly = method_->info().cost.setupSeconds(D) > 0.0;
  bool reuse = kernel_ && sameCage(kernelRest_, rest);
  if (!reuse && costly) {
    SharedKernel<D>& shared = sharedKernel<D>();
    std::lock_guard<std::mutex> lock(shared.mutex);
    if (shared.kernel && shared.key == method_->kernelKey() && sameCage(shared.rest, rest)) {
      kernel_ = shared.kernel;
      kernelRest_ = rest;
      kernelFigures_ = shared.figures;
      reuse = true;
    } else {
      // Another cage's kernel: let it go before the new one is made (its memory is freed unless
      // a deformer still holds it), so the two are not in memory together.
      shared.kernel.reset();
      shared.rest = Cage<D>();
    }
  }
  // A kernel with a setup (Harmonic's mesh and solves) takes the first half of the bar.
  const double setupShare = !reuse && costly ? 0.5 : 0.0;
  double setupSeconds = 0.0;
  if (!reuse) {
    KernelSetup setup;
    setup.cancel = options.cancel;
    setup.threads = options.threads;
    std::string lastPhase;
    setup.progress = [&](const std::string& phase, double fraction) {
      if (options.phase && phase != lastPhase) options.phase(phase);
      lastPhase = phase;
      if (options.progress) options.progress(setupShare * std::clamp(fraction, 0.0, 1.0));
    };
    const auto t0 = std::chrono::steady_clock::now();
    std::shared_ptr<const CoordinateKernel<D>> fresh = method_->makeKernel(rest, setup);
    setupSeconds = secondsSince(t0);
    kernelFigures_ = fresh->setupFigures();
    kernel_ = std::move(fresh);
    kernelRest_ = rest;
    if (costly) {
      SharedKernel<D>& shared = sharedKernel<D>();
      std::lock_guard<std::mutex> lock(shared.mutex);
      shared.key = method_->kernelKey();
      shared.rest = rest;
      shared.kernel = kernel_;
      shared.figures = kernelFigures_;
    }
  }
  const CoordinateKernel<D>* kernel = kernel_.get();
  if (options.phase) options.phase("evaluation");
  BindOptions pass = options;
  if (options.progress && setupShare > 0.0)
    pass.progress = [&](double f) { options.progress(setupShare + (1.0 - setupShare) * f); };
  BindStats stats;
  stats.points = points.size();
  stats.setupSeconds = setupSeconds;
  stats.setupFigures = kernelFigures_;
  if (options.precision == Precision::Double) {
    Storage<double> fresh;
    bindInto(fresh, *kernel, points, pass, stats, rest);
    double_ = std::move(fresh);
    single_ = Storage<float>();
  } else {
    Storage<float> fresh;
    bindInto(fresh, *kernel, points, pass, stats, rest);
    single_ = std::move(fresh);
    double_ = Storage<double>();
  }
  rest_ = rest;
  precision_ = options.precision;
  numPoints_ = points.size();
  numCoefficients_ = static_cast<std::size_t>(kernel->numCoefficients());
  hasGradients_ = options.gradients;
  stats_ = stats;
  threads_ = options.threads;
  lastCoefficients_.clear();
}

template <int D>
void CageDeformer<D>::coordinateRow(std::size_t p, double* out) const {
  for (std::size_t c = 0; c < numCoefficients_; ++c)
    out[c] = precision_ == Precision::Double ? double_.weights.get(p, c)
                                             : static_cast<double>(single_.weights.get(p, c));
}

template <int D>
void CageDeformer<D>::deform(const Cage<D>& deformed, Vec* out) {
  if (!bound()) throw InvalidInput("deform() before bind()");
  method_->cageCoefficients(rest_, deformed, lastCoefficients_);
  if (precision_ == Precision::Double)
    combineAll(double_.weights, lastCoefficients_, out, resolveThreads(threads_));
  else
    combineAll(single_.weights, lastCoefficients_, out, resolveThreads(threads_));
}

template <int D>
void CageDeformer<D>::setMethod(std::unique_ptr<DeformationMethod<D>> method) {
  if (!method) throw InvalidInput("CageDeformer::setMethod: no method");
  method_ = std::move(method);
  lastCoefficients_.clear();
}

template <int D>
void CageDeformer<D>::deformPartial(const Cage<D>& deformed, Vec* inOut) {
  if (lastCoefficients_.empty()) {
    deform(deformed, inOut);
    return;
  }
  std::vector<Vec> fresh;
  method_->cageCoefficients(rest_, deformed, fresh);
  std::vector<std::size_t> columns;
  std::vector<Vec> deltas;
  for (std::size_t c = 0; c < fresh.size(); ++c)
    if (fresh[c] != lastCoefficients_[c]) {
      columns.push_back(c);
      deltas.push_back(fresh[c] - lastCoefficients_[c]);
    }
  if (precision_ == Precision::Double)
    combineColumns(double_.weights, columns, deltas, inOut, resolveThreads(threads_));
  else
    combineColumns(single_.weights, columns, deltas, inOut, resolveThreads(threads_));
  lastCoefficients_ = std::move(fresh);
}

template <int D>
void CageDeformer<D>::jacobians(const Cage<D>& deformed, Mat* out) const {
  if (!hasGradients_) throw InvalidInput("jacobians() needs a bind with gradients");
  std::vector<Vec> C;
  method_->cageCoefficients(rest_, deformed, C);
  if (precision_ == Precision::Double)
    combineJacobians(double_.gradients, C, out, resolveThreads(threads_));
  else
    combineJacobians(single_.gradients, C, out, resolveThreads(threads_));
}

template <int D>
std::size_t CageDeformer<D>::coordinateBytes() const {
  return double_.weights.bytes() + single_.weights.bytes();
}

template <int D>
std::size_t CageDeformer<D>::gradientBytes() const {
  std::size_t b = 0;
  for (int k = 0; k < D; ++k) b += double_.gradients[k].bytes() + single_.gradients[k].bytes();
  return b;
}

template class CageDeformer<2>;
template class CageDeformer<3>;

}  // namespace gc
