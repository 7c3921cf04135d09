// The deformation-method contract (what a coordinate kind contributes) and the method registry.
#pragma once

#include <glm/glm.hpp>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/coordinates/coordinate_kernel.h"

namespace gc {

/// A method's bind cost, for estimates before a bind starts (the editor then learns from its
/// binds): about points x faces x secondsPerPointFace on one thread, times gradientFactor when the
/// gradients are bound too. Each method sets its own from the reference machine's figures
/// (README), a little above them; these defaults are for a method that does not.
struct BindCost {
  double secondsPerPointFace = 25e-9;
  double gradientFactor = 2.5;
  /// A fixed cost of the kernel's setup before any point, 2D and 3D (harmonic: meshing,
  /// factorisation and solves, for a cage at the default mesh size; a finer mesh costs about
  /// (default / size)^D times more), 0 for closed forms.
  double setupSeconds2d = 0.0, setupSeconds3d = 0.0;
  double setupSeconds(int dim) const { return dim == 2 ? setupSeconds2d : setupSeconds3d; }
};

/// Everything a layer needs to know about a method, from the registry (one entry per method).
struct MethodInfo {
  std::string name;         ///< command-line and scene-file name: "green", "mvc"
  std::string label;        ///< human-readable: "Green Coordinates"
  std::string shortLabel;   ///< in view labels, legends and panels: "Green", "MVC"
  std::string description;  ///< one sentence
  /// The columns of a row of `greencage coords`: "lambda_0..lambda_{nv-1}".
  std::string coordinateColumns = "one weight per cage vertex";
  glm::vec3 colour{0.5f};   ///< the method's colour in view labels and histograms (RGB in [0, 1])
  bool supports2d = true;   ///< defined for 2D cages
  bool supports3d = true;   ///< defined for 3D cages
  /// Defined outside the cage (Green's exterior through exit faces, MVC's extrapolation); a method
  /// that is not leaves points outside at their rest position.
  bool definedOutside = true;
  /// Points outside the cage are placed right only through exit faces (Green: without them the
  /// exterior formula sends them towards 0).
  bool outsideNeedsExitFaces = false;
  /// What happens to misplaced points outside, for warnings: "without exit faces Green sends
  /// them towards 0".
  std::string outsideNote = "they are left at their rest position";
  bool supportsScaleBlend = false;  ///< accepts the s_j blend t (paper figure 7)
  bool supportsExitFaces = false;   ///< accepts exit faces (paper section 4)
  bool supportsMeshSize = false;    ///< accepts the interior mesh size (harmonic coordinates)
  /// With supportsMeshSize: the mesh size when none is given, 2D and 3D.
  double defaultMeshSize2d = 0.0, defaultMeshSize3d = 0.0;
  double defaultMeshSize(int dim) const { return dim == 2 ? defaultMeshSize2d : defaultMeshSize3d; }
  BindCost cost;
};

/// Method parameters; unset means the default. Setting one the method does not support is an error.
struct MethodOptions {
  std::optional<double> scaleBlend;  ///< t in [0, 1], default 1
  std::vector<int> exitFaces;        ///< zero-based face indices
  /// The interior mesh's target cell size relative to the cage diameter, in [kMinMeshSize,
  /// kMaxMeshSize]; unset: the method's default.
  std::optional<double> meshSize;
};

/// What a kernel's setup may use: a cancel flag (set to stop; the setup then throws Cancelled)
/// and a progress report of its phases (fraction of the setup done, in [0, 1]; serialised calls,
/// from any thread).
struct KernelSetup {
  const std::atomic<bool>* cancel = nullptr;
  int threads = 0;  ///< threads of the setup's parallel parts (0: every hardware thread)
  std::function<void(const std::string& phase, double fraction)> progress;
};

/// The range of MethodOptions::meshSize.
constexpr double kMinMeshSize = 0.001;
constexpr double kMaxMeshSize = 0.5;

/// A space deformation f(eta) = sum_c coeff_c(eta) C_c, linear in cage-dependent vectors C_c.
template <int D>
class DeformationMethod {
 public:
  using Vec = typename Cage<D>::Vec;
  virtual ~DeformationMethod() = default;
  virtual const MethodInfo& info() const = 0;
  /// The per-point coordinate kernel for a validated rest cage. A kernel with a costly setup
  /// (Harmonic: meshing and solves) checks setup.cancel and reports setup.progress.
  virtual std::unique_ptr<CoordinateKernel<D>> makeKernel(const Cage<D>& rest,
                                                          const KernelSetup& setup) const = 0;
  /// What besides the rest cage decides the kernel (its method and the options it depends on),
  /// so that a costly kernel is set up once for them (CageDeformer).
  virtual std::string kernelKey() const { return info().name; }
  /// The kernel's numCoefficients() for `rest`, without making the kernel.
  virtual std::size_t numCoefficients(const Cage<D>& rest) const = 0;
  /// The vectors C_c (numCoefficients of them) for the deformed cage: MVC the vertices; Green the
  /// vertices then s_j n(t'_j) per face (eq. 11 / 12; a collapsed face contributes 0).
  virtual void cageCoefficients(const Cage<D>& rest, const Cage<D>& deformed,
                                std::vector<Vec>& C) const = 0;
  /// The winding number of the cage around a point, from its coordinates `coeffs` (as the kernel
  /// gives them, for a cage of `numVertices` vertices), when the method knows it from them (Green
  /// without exit faces: the sum of phi, exactly); false otherwise.
  virtual bool windingFromCoordinates(const double* coeffs, std::size_t numVertices,
                                      double& winding) const {
    (void)coeffs;
    (void)numVertices;
    (void)winding;
    return false;
  }
  /// Turns the coordinates `coeffs` of a point `eta` on the rest cage (as the kernel gives them)
  /// into their limit from inside the cage, where the method's coordinates jump across the cage
  /// (Green's principal value); the default keeps them (coordinates continuous there, as MVC's).
  virtual void toInteriorLimit(const Cage<D>& rest, const Vec& eta, double* coeffs) const {
    (void)rest;
    (void)eta;
    (void)coeffs;
  }
};

/// Whether points outside the cage are misplaced by the method (not defined outside, or needing
/// exit faces and `haveExitFaces` false), so that callers count them and warn with outsideNote.
bool warnsOutsideCage(const MethodInfo& info, bool haveExitFaces);

/// Every registered method, in menu order.
const std::vector<MethodInfo>& deformationMethods();

/// The registered methods' names, "green, mvc", for messages and help texts.
std::string knownMethodNames();

/// The registered method called `name`; throws InvalidInput naming the known ones otherwise.
const MethodInfo& methodInfo(const std::string& name);

/// Creates the named method; throws InvalidInput for an unknown name, an option the method does not
/// support ("--scale-blend is for green only"), or an option value out of range.
template <int D>
std::unique_ptr<DeformationMethod<D>> makeDeformationMethod(const std::string& name,
                                                            const MethodOptions& options);

}  // namespace gc
