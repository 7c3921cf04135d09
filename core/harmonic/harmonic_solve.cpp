// P1 finite elements for the harmonic coordinates: stiffness assembly, one sparse LDL^T
// factorisation, Dirichlet solves per column, hat data and nodal gradients.
#include "core/harmonic/harmonic_solve.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#if GREENCAGE_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <algorithm>
#include <chrono>
#include <limits>

#include "core/geometry/point_face_distance.h"
#include "core/harmonic/box_grid.h"
#include "core/harmonic/cage_face_hat.h"
#include "core/harmonic/simplex_geometry.h"
#include "core/util/errors.h"
#include "core/util/parallel_for.h"

namespace gc {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

template <int D>
std::vector<int> meshBoundaryNodes(const SimplexMesh<D>& mesh) {
  // Facets as sorted node tuples; a facet seen once is on the boundary.
  using Facet = std::array<int, D>;
  std::vector<Facet> facets;
  facets.reserve(mesh.numCells() * (D + 1));
  for (const auto& cell : mesh.cells)
    for (int skip = 0; skip <= D; ++skip) {
      Facet f;
      for (int k = 0, m = 0; k <= D; ++k)
        if (k != skip) f[std::size_t(m++)] = cell[std::size_t(k)];
      std::sort(f.begin(), f.end());
      facets.push_back(f);
    }
  std::sort(facets.begin(), facets.end());
  std::vector<char> onBoundary(mesh.numNodes(), 0);
  for (std::size_t i = 0; i < facets.size();) {
    std::size_t j = i + 1;
    while (j < facets.size() && facets[j] == facets[i]) ++j;
    if (j - i == 1)
      for (int v : facets[i]) onBoundary[std::size_t(v)] = 1;
    i = j;
  }
  std::vector<int> nodes;
  for (std::size_t v = 0; v < onBoundary.size(); ++v)
    if (onBoundary[v]) nodes.push_back(int(v));
  return nodes;
}

template <int D>
std::vector<double> cageHatValues(const SimplexMesh<D>& mesh, const std::vector<int>& boundaryNodes,
                                  const Cage<D>& cage) {
  using Vec = typename Cage<D>::Vec;
  const std::size_t nv = cage.numVertices(), nf = cage.numFaces();
  // The faces' boxes, padded so that a node on a face finds it among its bucket's candidates.
  const double pad = 1e-9 * std::max(cageDiameter(cage), 1e-300);
  const BoxGrid<D> grid = cageFaceGrid(cage, pad);
  std::vector<double> values(boundaryNodes.size() * nv, 0.0);
  for (std::size_t b = 0; b < boundaryNodes.size(); ++b) {
    const Vec& p = mesh.nodes[std::size_t(boundaryNodes[b])];
    std::size_t best = nf;
    double bestDistance = std::numeric_limits<double>::infinity();
    const auto [first, last] = grid.candidates(p);
    for (const int* j = first; j != last; ++j) {
      const double d = pointFaceDistance(cage, std::size_t(*j), p);
      if (d < bestDistance) {
        bestDistance = d;
        best = std::size_t(*j);
      }
    }
    if (best == nf || bestDistance > pad)  // not on a face's box: the nearest of all faces
      for (std::size_t j = 0; j < nf; ++j) {
        const double d = pointFaceDistance(cage, j, p);
        if (d < bestDistance) {
          bestDistance = d;
          best = j;
        }
      }
    if (best == nf) continue;
    double hat[D];
    cageFaceHat(cage, best, p, hat);
    for (int k = 0; k < D; ++k)
      values[b * nv + std::size_t(cage.faces[best][std::size_t(k)])] += hat[k];
  }
  return values;
}

template <int D>
std::vector<double> nodalGradients(const SimplexMesh<D>& mesh, const std::vector<double>& values,
                                   std::size_t columns) {
  using Vec = typename SimplexMesh<D>::Vec;
  std::vector<double> grads(mesh.numNodes() * columns * D, 0.0), weight(mesh.numNodes(), 0.0);
  std::vector<double> cellGrad(columns * D);
  std::array<Vec, D + 1> g;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    double volume = 0.0;
    if (!simplexGradients(mesh, c, g, volume)) continue;
    const auto& cell = mesh.cells[c];
    std::fill(cellGrad.begin(), cellGrad.end(), 0.0);
    for (int a = 0; a <= D; ++a) {
      const double* u = values.data() + std::size_t(cell[std::size_t(a)]) * columns;
      for (std::size_t col = 0; col < columns; ++col)
        for (int k = 0; k < D; ++k)
          cellGrad[col * D + std::size_t(k)] += u[col] * g[std::size_t(a)][k];
    }
    for (int a = 0; a <= D; ++a) {
      const std::size_t node = std::size_t(cell[std::size_t(a)]);
      weight[node] += volume;
      double* out = grads.data() + node * columns * D;
      for (std::size_t i = 0; i < columns * D; ++i) out[i] += volume * cellGrad[i];
    }
  }
  for (std::size_t node = 0; node < mesh.numNodes(); ++node)
    if (weight[node] > 0.0)
      for (std::size_t i = 0; i < columns * D; ++i) grads[node * columns * D + i] /= weight[node];
  return grads;
}

namespace {

/// Eigen's simplicial LDL^T with AMD ordering: fast for 2D meshes (little fill); its solves only
/// read the factor, so columns run in parallel, one at a time.
struct SimplicialFactor {
  using SpMat = Eigen::SparseMatrix<double>;
  static constexpr std::size_t kBatch = 1;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> llt;
  bool compute(const SpMat& a) {
    llt.compute(a);
    return llt.info() == Eigen::Success;
  }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const { return llt.solve(b); }
  std::size_t bytes() const {
    return std::size_t(llt.matrixL().nestedExpression().nonZeros()) * (sizeof(double) + sizeof(int)) +
           std::size_t(llt.rows()) * (sizeof(double) + 2 * sizeof(int));
  }
};

#if GREENCAGE_HAVE_CHOLMOD
/// Eigen's CHOLMOD supernodal LL^T, with its factor reachable: Eigen solves through the one
/// CHOLMOD workspace (cholmod_common) of the decomposition, which threads must not share.
class CholmodSupernodal : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};

/// CHOLMOD's supernodal LL^T (BLAS on dense blocks): on 3D meshes of 35K nodes it factors about
/// 5 times faster than the simplicial LDL^T (measured: 2.6 s against 13.3 s with the reference
/// BLAS). Solves take many columns at a time (dense blocks), each call with a CHOLMOD workspace
/// of its own, so batches run in parallel on the one factor (which a solve only reads).
struct SupernodalFactor {
  using SpMat = Eigen::SparseMatrix<double>;
  static constexpr std::size_t kBatch = 16;
  CholmodSupernodal llt;
  std::size_t inUse = 0;
  bool compute(const SpMat& a) {
    llt.compute(a);
    inUse = std::size_t(llt.cholmod().memory_inuse);
    return llt.info() == Eigen::Success;
  }
  Eigen::MatrixXd solve(Eigen::MatrixXd b) const {
    cholmod_common common;
    cholmod_start(&common);
    cholmod_dense view = Eigen::viewAsCholmod(b);
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, const_cast<cholmod_factor*>(llt.factor()), &view, &common);
    if (x == nullptr) {
      cholmod_finish(&common);
      throw std::bad_alloc();
    }
    const Eigen::MatrixXd out = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(
        static_cast<const double*>(x->x), b.rows(), b.cols(), Eigen::OuterStride<>(Eigen::Index(x->d)));
    cholmod_free_dense(&x, &common);
    cholmod_finish(&common);
    return out;
  }
  std::size_t bytes() const { return inUse; }
};
#endif

template <int D>
struct FactorFor {
  using type = SimplicialFactor;
};
#if GREENCAGE_HAVE_CHOLMOD
template <>
struct FactorFor<3> {
  using type = SupernodalFactor;
};
#endif

}  // namespace

template <int D>
struct HarmonicSolver<D>::Impl {
  using SpMat = Eigen::SparseMatrix<double>;
  typename FactorFor<D>::type factor;
  SpMat kib;                  ///< interior rows, boundary columns
  std::vector<int> unknown;   ///< node -> interior index, -1 for fixed or unused nodes
  std::vector<int> interior;  ///< interior index -> node
};

template <int D>
HarmonicSolver<D>::HarmonicSolver(const SimplexMesh<D>& mesh)
    : impl_(std::make_unique<Impl>()),
      numNodes_(mesh.numNodes()),
      boundary_(meshBoundaryNodes(mesh)) {
  using Vec = typename SimplexMesh<D>::Vec;
  if (mesh.cells.empty()) throw InvalidInput("the interior mesh has no cells");
  const auto t0 = std::chrono::steady_clock::now();
  // Unknowns: nodes of some cell that are not on the boundary.
  std::vector<int> boundaryIndex(numNodes_, -1);
  for (std::size_t b = 0; b < boundary_.size(); ++b)
    boundaryIndex[std::size_t(boundary_[b])] = int(b);
  std::vector<char> used(numNodes_, 0);
  for (const auto& cell : mesh.cells)
    for (int v : cell) used[std::size_t(v)] = 1;
  impl_->unknown.assign(numNodes_, -1);
  for (std::size_t v = 0; v < numNodes_; ++v)
    if (used[v] && boundaryIndex[v] < 0) {
      impl_->unknown[v] = int(impl_->interior.size());
      impl_->interior.push_back(int(v));
    }
  const int ni = int(impl_->interior.size()), nb = int(boundary_.size());

  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> kii, kib;
  kii.reserve(mesh.numCells() * (D + 1) * (D + 2) / 2);
  kib.reserve(mesh.numCells() * (D + 1));
  std::array<Vec, D + 1> g;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    double volume = 0.0;
    if (!simplexGradients(mesh, c, g, volume)) continue;
    const auto& cell = mesh.cells[c];
    for (int a = 0; a <= D; ++a) {
      const int ia = impl_->unknown[std::size_t(cell[std::size_t(a)])];
      if (ia < 0) continue;
      for (int b = 0; b <= D; ++b) {
        const double k = volume * glm::dot(g[std::size_t(a)], g[std::size_t(b)]);
        const int node = cell[std::size_t(b)];
        const int ib = impl_->unknown[std::size_t(node)];
        if (ib >= 0) {
          if (ib <= ia) kii.emplace_back(ia, ib, k);  // the lower triangle
        } else if (boundaryIndex[std::size_t(node)] >= 0) {
          kib.emplace_back(ia, boundaryIndex[std::size_t(node)], k);
        }
      }
    }
  }
  typename Impl::SpMat a(ni, ni);
  a.setFromTriplets(kii.begin(), kii.end());
  impl_->kib.resize(ni, nb);
  impl_->kib.setFromTriplets(kib.begin(), kib.end());
  assemblySeconds_ = secondsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  if (ni > 0) {
    if (!impl_->factor.compute(a))
      throw InvalidInput("the interior mesh's Laplacian could not be factored (a degenerate mesh)");
  }
  factorSeconds_ = secondsSince(t1);
}

template <int D>
HarmonicSolver<D>::~HarmonicSolver() = default;

template <int D>
std::size_t HarmonicSolver<D>::numInteriorNodes() const {
  return impl_->interior.size();
}

template <int D>
std::size_t HarmonicSolver<D>::factorBytes() const {
  return impl_->interior.empty() ? 0 : impl_->factor.bytes();
}

template <int D>
std::vector<double> HarmonicSolver<D>::solve(const std::vector<double>& boundaryValues,
                                             std::size_t columns, int threads,
                                             const std::atomic<bool>* cancel,
                                             const std::function<void(double)>& progress) const {
  const std::size_t nb = boundary_.size(), ni = impl_->interior.size();
  if (boundaryValues.size() != nb * columns)
    throw InvalidInput("HarmonicSolver::solve: boundary values of the wrong size");
  std::vector<double> out(numNodes_ * columns, 0.0);
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t c = 0; c < columns; ++c)
      out[std::size_t(boundary_[b]) * columns + c] = boundaryValues[b * columns + c];
  if (ni == 0 || columns == 0) return out;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> ub(boundaryValues.data(), Eigen::Index(nb),
                                      Eigen::Index(columns));
  const Eigen::MatrixXd rhs = -(impl_->kib * ub);
  auto store = [&](const Eigen::MatrixXd& x, std::size_t first) {
    for (Eigen::Index c = 0; c < x.cols(); ++c)
      for (std::size_t i = 0; i < ni; ++i)
        out[std::size_t(impl_->interior[i]) * columns + first + std::size_t(c)] = x(Eigen::Index(i), c);
  };
  // Batches of columns in parallel (the factor is only read): single columns for the simplicial
  // factor, dense blocks for the supernodal one; cancel checked between batches.
  const std::size_t batch = FactorFor<D>::type::kBatch;
  const std::size_t batches = (columns + batch - 1) / batch;
  parallelFor(
      batches, 1, resolveThreads(threads),
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const std::size_t first = k * batch, n = std::min(batch, columns - first);
          store(impl_->factor.solve(rhs.middleCols(Eigen::Index(first), Eigen::Index(n))), first);
        }
      },
      progress, cancel);
  return out;
}

template std::vector<int> meshBoundaryNodes<2>(const SimplexMesh<2>&);
template std::vector<int> meshBoundaryNodes<3>(const SimplexMesh<3>&);
template std::vector<double> cageHatValues<2>(const SimplexMesh<2>&, const std::vector<int>&,
                                              const Cage2&);
template std::vector<double> cageHatValues<3>(const SimplexMesh<3>&, const std::vector<int>&,
                                              const Cage3&);
template std::vector<double> nodalGradients<2>(const SimplexMesh<2>&, const std::vector<double>&,
                                               std::size_t);
template std::vector<double> nodalGradients<3>(const SimplexMesh<3>&, const std::vector<double>&,
                                               std::size_t);
template class HarmonicSolver<2>;
template class HarmonicSolver<3>;

}  // namespace gc
