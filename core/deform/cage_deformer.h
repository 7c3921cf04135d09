// Bind once, deform many: coordinates of all model points for one rest cage, full and partial
// deformation, and per-point Jacobians from stored coordinate gradients.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/coordinates/coordinate_matrix.h"
#include "core/coordinates/linear_combination.h"
#include "core/deform/deformation_method.h"

namespace gc {

/// How coordinates are stored: the command line uses Double; the interactive path may use Single
/// (4 bytes per coefficient, deformation within 1e-6 of the double result relative to cage size).
enum class Precision { Double, Single };

struct BindOptions {
  int threads = 0;                          ///< 0: every hardware thread
  bool gradients = false;                   ///< also store coordinate gradients (for Jacobians)
  Precision precision = Precision::Double;
  std::function<void(double)> progress;     ///< fraction done, serialised calls from any thread
  /// The name of each phase as it starts: the kernel's setup phases (Harmonic: "meshing",
  /// "factorisation", "solves", "gradients"), then "evaluation" (the pass over the points);
  /// serialised calls, from any thread.
  std::function<void(const std::string&)> phase;
  const std::atomic<bool>* cancel = nullptr;///< set to stop; bind() then throws Cancelled
  /// Points on the cage take the coordinates of the limit from inside the cage
  /// (DeformationMethod::toInteriorLimit), so that they move with the interior; otherwise the
  /// kernel's own value (Green: the principal value, which maps them to w f at rest).
  bool interiorOnCage = false;
};

struct BindStats {
  std::size_t points = 0;
  std::size_t pointsOnCage = 0;     ///< points closer than 1e-12 of the cage diameter to the cage
  /// Points outside the cage (winding below 1/2, not on it), counted from the coordinates when the
  /// method knows the winding number from them (DeformationMethod::windingFromCoordinates).
  bool outsideCounted = false;
  std::size_t pointsOutside = 0;
  /// The bind's one pass over the points: coordinates, and their gradients when asked for.
  double seconds = 0.0;
  /// The kernel's setup before that pass (0 when the kernel of the previous bind was reused).
  double setupSeconds = 0.0;
  /// The kernel's CoordinateKernel::setupFigures() (mesh size, factorisation time, ...).
  std::vector<std::pair<std::string, double>> setupFigures;
};

template <int D>
class CageDeformer {
 public:
  using Vec = typename Cage<D>::Vec;
  using Mat = glm::mat<D, D, double, glm::defaultp>;

  explicit CageDeformer(std::unique_ptr<DeformationMethod<D>> method);

  const DeformationMethod<D>& method() const { return *method_; }

  /// Replaces the method by one whose kernel is the same as the bound one's (the same method and
  /// exit faces, e.g. Green with another stretch blend): the stored coordinates stay valid. The
  /// next deformPartial() is a full deform().
  void setMethod(std::unique_ptr<DeformationMethod<D>> method);

  /// Computes and stores the coordinates (and optionally gradients) of `points` for the validated
  /// rest cage. On Cancelled or any exception the previous binding is kept unchanged. The kernel
  /// of the previous bind is reused when the rest cage is the same (binding in blocks sets up
  /// a Harmonic kernel once); the setup takes the first part of options.progress. A kernel with
  /// a setup is also kept for the process (the last one made), so that another deformer binding
  /// the same method, options and rest cage (the editor's bind with gradients after one without)
  /// reuses it.
  void bind(const Cage<D>& rest, const std::vector<Vec>& points, const BindOptions& options);

  bool bound() const { return numPoints_ > 0; }
  bool hasGradients() const { return hasGradients_; }
  std::size_t numPoints() const { return numPoints_; }
  std::size_t numCoefficients() const { return numCoefficients_; }
  const BindStats& stats() const { return stats_; }
  const Cage<D>& restCage() const { return rest_; }

  /// The stored coordinates of point p (numCoefficients() doubles).
  void coordinateRow(std::size_t p, double* out) const;

  /// out[p] = f(points[p]) for the deformed cage (same faces as the rest cage); out has
  /// numPoints() entries. Remembers the cage coefficients for deformPartial().
  void deform(const Cage<D>& deformed, Vec* out);

  /// Updates inOut, the result of the previous deform()/deformPartial(), for a new deformed cage,
  /// touching only the coefficients that changed (paper section 5). Equal to deform() up to
  /// rounding (1e-12 relative).
  void deformPartial(const Cage<D>& deformed, Vec* inOut);

  /// The Jacobian of the map at every point (requires gradients): J = sum_c C_c grad(coeff_c)^T.
  void jacobians(const Cage<D>& deformed, Mat* out) const;

  /// Bytes held by the coordinates and by the gradients.
  std::size_t coordinateBytes() const;
  std::size_t gradientBytes() const;

  /// Thread count used by deform(), partial updates and Jacobians (0: all).
  void setThreads(int threads) { threads_ = threads; }

  /// The kernel of the last bind (null before one); a kernel with a setup may also be held by
  /// the process for the next bind of the same cage (see bind()).
  const std::shared_ptr<const CoordinateKernel<D>>& kernel() const { return kernel_; }

 private:
  template <typename Real>
  struct Storage {
    CoordinateMatrix<Real> weights;
    std::array<GradientMatrix<Real>, D> gradients;  ///< gradients[k](p, c) = d coeff_c / d eta_k
  };
  template <typename Real>
  void bindInto(Storage<Real>& storage, const CoordinateKernel<D>& kernel,
                const std::vector<Vec>& points, const BindOptions& options, BindStats& stats,
                const Cage<D>& rest);

  std::unique_ptr<DeformationMethod<D>> method_;
  Cage<D> rest_;
  std::shared_ptr<const CoordinateKernel<D>> kernel_;  ///< the last bind's kernel, for kernelRest_
  Cage<D> kernelRest_;
  std::vector<std::pair<std::string, double>> kernelFigures_;
  Precision precision_ = Precision::Double;
  Storage<double> double_;
  Storage<float> single_;
  std::size_t numPoints_ = 0, numCoefficients_ = 0;
  bool hasGradients_ = false;
  BindStats stats_;
  int threads_ = 0;
  std::vector<Vec> lastCoefficients_;
};

}  // namespace gc
