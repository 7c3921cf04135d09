// The per-point contract shared by every coordinate kind (Green, Mean Value; 2D and 3D).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/coordinates/coordinate_matrix.h"
#include "core/geometry/cage.h"

namespace gc {

/// Evaluates the generalised barycentric coordinates of single points with respect to one rest
/// cage. Construction may precompute per-cage data; evaluate() is const and thread-safe (no shared
/// mutable state), so one kernel serves every binding thread.
template <int D>
class CoordinateKernel {
 public:
  using Vec = typename Cage<D>::Vec;
  virtual ~CoordinateKernel() = default;

  /// Number of coefficients per point: Green nv + nf (phi_0..phi_{nv-1}, psi_0..psi_{nf-1});
  /// Mean Value nv (lambda_0..lambda_{nv-1}).
  virtual int numCoefficients() const = 0;

  /// Figures of the kernel's setup for statistics panels, e.g. {"mesh nodes", n},
  /// {"factorisation seconds", t}, {"bytes", b}; none for closed-form kernels.
  virtual std::vector<std::pair<std::string, double>> setupFigures() const { return {}; }

  /// Writes numCoefficients() values to coeffs. When grads is not null, also writes
  /// D * numCoefficients() values, coefficient-major: grads[c * D + k] = d coeff_c / d eta_k.
  /// Returns true when eta lies on the cage (closer than kOnCageRelativeTolerance * diameter);
  /// then the coefficients are the principal value (Green) or the boundary interpolant (MVC) and the
  /// gradients are finite but not meaningful. Never writes NaN or inf for finite eta.
  virtual bool evaluate(const Vec& eta, double* coeffs, double* grads) const = 0;

  /// Many points at once (a kernel may vectorise across points): coeffs is count x
  /// numCoefficients() row-major, onCage[i] as evaluate() returns. grads, when not null, holds the
  /// gradients in D * numCoefficients() columns of count values (a batch of points fills them with
  /// whole vector stores, and the binding copies them into its tiles as runs):
  ///   grads[(c * D + k) * count + i] = d coeff_c / d eta_k at etas[i].
  /// One pass computes both, so a bind with gradients shares every term with the coefficients.
  virtual void evaluateMany(const Vec* etas, int count, double* coeffs, double* grads, bool* onCage) const {
    const std::size_t nc = static_cast<std::size_t>(numCoefficients()), n = static_cast<std::size_t>(count);
    if (!grads) {
      for (std::size_t i = 0; i < n; ++i) onCage[i] = evaluate(etas[i], coeffs + i * nc, nullptr);
      return;
    }
    // Gradient rows of kRows points at a time, then written out as runs of kRows values per
    // column (one cache line each, instead of a line per value).
    constexpr std::size_t kRows = 8;
    const std::size_t width = D * nc;
    std::vector<double> rows(kRows * width);
    for (std::size_t first = 0; first < n; first += kRows) {
      const std::size_t m = std::min(kRows, n - first);
      for (std::size_t i = 0; i < m; ++i)
        onCage[first + i] = evaluate(etas[first + i], coeffs + (first + i) * nc, rows.data() + i * width);
      for (std::size_t j = 0; j < width; ++j)
        for (std::size_t i = 0; i < m; ++i) grads[j * n + first + i] = rows[i * width + j];
    }
  }

  /// evaluateMany() with the gradients stored as floats straight into rows [firstRow, firstRow +
  /// count) of gradients[k] (d coeff / d eta_k, numCoefficients() columns): for a bind of single
  /// precision. A kernel may compute them in float arithmetic (float accuracy relative to the
  /// row's largest gradient, as their storage has); the coefficients stay double. This default
  /// takes evaluate()'s double gradients, a tile's points at a time, and writes each column's run
  /// of them into the tile.
  virtual void evaluateManyFloatGradients(const Vec* etas, int count, double* coeffs,
                                          std::array<GradientMatrix<float>, D>& gradients,
                                          std::size_t firstRow, bool* onCage) const {
    constexpr std::size_t kTile = GradientMatrix<float>::kTile;
    const std::size_t nc = static_cast<std::size_t>(numCoefficients()), width = D * nc;
    const std::size_t n = static_cast<std::size_t>(count);
    thread_local std::vector<double> rows;
    rows.resize(kTile * width);
    for (std::size_t done = 0; done < n;) {
      const std::size_t row = firstRow + done, t = row / kTile, offset = row % kTile;
      const std::size_t m = std::min(n - done, gradients[0].tileRows(t) - offset);
      for (std::size_t i = 0; i < m; ++i)
        onCage[done + i] = evaluate(etas[done + i], coeffs + (done + i) * nc, rows.data() + i * width);
      for (int k = 0; k < D; ++k)
        for (std::size_t c = 0; c < nc; ++c) {
          float* out = gradients[static_cast<std::size_t>(k)].tileColumn(t, c) + offset;
          const double* in = rows.data() + c * D + static_cast<std::size_t>(k);
          for (std::size_t i = 0; i < m; ++i) out[i] = static_cast<float>(in[i * width]);
        }
      done += m;
    }
  }
};

}  // namespace gc
