// Uniform-grid point location in triangle and tetrahedron meshes.
#include "core/harmonic/simplex_locator.h"

#include <algorithm>
#include <limits>

namespace gc {

template <int D>
SimplexLocator<D>::SimplexLocator(const SimplexMesh<D>& mesh, double tolerance)
    : mesh_(mesh), tolerance_(tolerance) {
  std::vector<Vec> lo(mesh.numCells()), hi(mesh.numCells());
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    lo[c] = hi[c] = mesh.nodes[std::size_t(mesh.cells[c][0])];
    for (int k = 1; k <= D; ++k) {
      lo[c] = glm::min(lo[c], mesh.nodes[std::size_t(mesh.cells[c][std::size_t(k)])]);
      hi[c] = glm::max(hi[c], mesh.nodes[std::size_t(mesh.cells[c][std::size_t(k)])]);
    }
    lo[c] -= Vec(tolerance);
    hi[c] += Vec(tolerance);
  }
  grid_ = BoxGrid<D>(lo, hi, 1.0);
}

template <int D>
int SimplexLocator<D>::locate(const Vec& p, Bary& bary) const {
  using Mat = glm::mat<D, D, double, glm::defaultp>;
  const auto [first, last] = grid_.candidates(p);
  // The barycentrics of p in cell c; false for a degenerate cell.
  auto barycentrics = [&](int c, Bary& b) {
    const auto& cell = mesh_.cells[std::size_t(c)];
    const Vec x0 = mesh_.nodes[std::size_t(cell[0])];
    Mat e;
    for (int k = 0; k < D; ++k) e[k] = mesh_.nodes[std::size_t(cell[std::size_t(k) + 1])] - x0;
    if (glm::determinant(e) == 0.0) return false;
    const Vec l = glm::inverse(e) * (p - x0);
    double sum = 0.0;
    for (int k = 0; k < D; ++k) sum += (b[std::size_t(k) + 1] = l[k]);
    b[0] = 1.0 - sum;
    return true;
  };
  Bary b;
  for (const int* it = first; it != last; ++it)
    if (barycentrics(*it, b) && *std::min_element(b.begin(), b.end()) >= 0.0) {
      bary = b;
      return *it;
    }
  // In no cell (outside, or on a facet by rounding): the cell whose clamped barycentrics give the
  // point nearest p, when that is within the tolerance.
  int best = -1;
  double bestDistance = tolerance_;
  for (const int* it = first; it != last; ++it) {
    if (!barycentrics(*it, b)) continue;
    double sum = 0.0;
    for (double& x : b) sum += (x = std::max(x, 0.0));
    Vec q(0.0);
    for (int k = 0; k <= D; ++k)
      q += (b[std::size_t(k)] /= sum) *
           mesh_.nodes[std::size_t(mesh_.cells[std::size_t(*it)][std::size_t(k)])];
    const double d = glm::length(q - p);
    if (d <= bestDistance) {
      bestDistance = d;
      best = *it;
      bary = b;
    }
  }
  return best;
}

template class SimplexLocator<2>;
template class SimplexLocator<3>;

}  // namespace gc
