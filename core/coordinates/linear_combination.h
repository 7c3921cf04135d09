// The deformation product: out[p] = sum_c W(p, c) * C[c] over a tiled coordinate matrix, full or
// restricted to a few columns (the partial update of paper section 5).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/coordinates/coordinate_matrix.h"

namespace gc {

/// out[p] = sum_c W(p, c) * C[c], accumulated in double; out has W.rows() entries, C W.cols().
template <typename Real, typename Vec>
void combineAll(const CoordinateMatrix<Real>& W, const std::vector<Vec>& C, Vec* out, int threads);

/// out[p] += sum_k W(p, columns[k]) * deltas[k] (deltas in the order of columns).
template <typename Real, typename Vec>
void combineColumns(const CoordinateMatrix<Real>& W, const std::vector<std::size_t>& columns,
                    const std::vector<Vec>& deltas, Vec* out, int threads);

/// out[p][k] = sum_c G[k](p, c) * C[c] for k < D: the Jacobian J = sum_c C_c grad(coeff_c)^T when
/// G[k] holds d coeff / d eta_k (column k of J is the derivative along eta_k).
template <typename Real, typename Vec, typename Mat, std::size_t D>
void combineJacobians(const std::array<GradientMatrix<Real>, D>& G, const std::vector<Vec>& C,
                      Mat* out, int threads);

}  // namespace gc
