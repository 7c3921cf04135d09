// Gradients of the barycentric (P1 hat) functions of one simplex and its volume.
#pragma once

#include <array>
#include <cmath>

#include "core/harmonic/simplex_mesh.h"

namespace gc {

/// The constant gradients of the D + 1 barycentric functions of cell c (in its node order) and
/// the cell's volume (area in 2D); returns false (volume 0) for a degenerate cell.
template <int D>
bool simplexGradients(const SimplexMesh<D>& mesh, std::size_t c,
                      std::array<typename SimplexMesh<D>::Vec, D + 1>& grads, double& volume) {
  using Vec = typename SimplexMesh<D>::Vec;
  using Mat = glm::mat<D, D, double, glm::defaultp>;
  const auto& cell = mesh.cells[c];
  const Vec x0 = mesh.nodes[std::size_t(cell[0])];
  Mat e;
  for (int k = 0; k < D; ++k) e[k] = mesh.nodes[std::size_t(cell[std::size_t(k) + 1])] - x0;
  const double det = glm::determinant(e);
  volume = std::abs(det) / (D == 2 ? 2.0 : 6.0);
  if (!(volume > 0.0)) return false;
  // Row k of e^-1 is the gradient of barycentric k + 1.
  const Mat inv = glm::transpose(glm::inverse(e));
  grads[0] = Vec(0.0);
  for (int k = 0; k < D; ++k) {
    grads[std::size_t(k) + 1] = inv[k];
    grads[0] -= inv[k];
  }
  return true;
}

}  // namespace gc
