// The P1 Dirichlet solver in 2D and 3D: exact for linear data, convergent for smooth harmonic
// data (Re z^3, x^2 - y^2), nodal gradients, cancel.
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/harmonic/harmonic_solve.h"
#include "core/harmonic/interior_mesh.h"
#include "core/util/errors.h"
#include "support/harmonic_cages.h"

using namespace gc;

namespace {

template <int D, typename F>
std::vector<double> boundaryData(const SimplexMesh<D>& mesh, const std::vector<int>& boundary,
                                 F f) {
  std::vector<double> v;
  for (int b : boundary) v.push_back(f(mesh.nodes[std::size_t(b)]));
  return v;
}

template <int D, typename F>
double maxNodeError(const SimplexMesh<D>& mesh, const std::vector<double>& u, F f) {
  double e = 0;
  for (std::size_t v = 0; v < mesh.numNodes(); ++v)
    e = std::max(e, std::abs(u[v] - f(mesh.nodes[v])));
  return e;
}

double reZ3(const glm::dvec2& p) {
  return p.x * p.x * p.x - 3 * p.x * p.y * p.y;
}

}  // namespace

TEST_CASE("P1 harmonic solves converge to Re(z^3) on graded 2D meshes", "[harmonic]") {
  const Cage2 cage = test::lPolygon20Cage();
  std::vector<double> sizes = {0.04, 0.02, 0.01}, errors;
  for (double s : sizes) {
    InteriorMeshOptions o;
    o.relativeSize = s;
    const SimplexMesh<2> mesh = meshCageInterior(cage, o);
    const HarmonicSolver<2> solver(mesh);
    const auto u = solver.solve(boundaryData(mesh, solver.boundaryNodes(), reZ3), 1);
    errors.push_back(maxNodeError(mesh, u, reZ3));
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log(errors[k - 1] / errors[k]) / std::log(sizes[k - 1] / sizes[k]);
    INFO("size " << sizes[k] << " error " << errors[k] << " order " << order);
    CHECK(errors[k] < errors[k - 1]);
    CHECK(order > 1.3);  // measured 1.6 (max over the nodes of unstructured meshes)
  }
  CHECK(errors.back() < 1e-3);
}

TEST_CASE("P1 harmonic solves on tetrahedra: linear data exact, e^x cos y at second order",
          "[harmonic]") {
  // (x^2 - y^2 is solved exactly at the nodes of this structured mesh: no test of convergence.)
  auto quadratic = [](const glm::dvec3& p) { return std::exp(p.x) * std::cos(p.y); };
  auto linear = [](const glm::dvec3& p) { return 0.3 + p.x - 2 * p.y + 0.5 * p.z; };
  std::vector<double> errors;
  for (int n : {4, 8, 16}) {
    const SimplexMesh<3> mesh = test::cubeTetMesh(n);
    const HarmonicSolver<3> solver(mesh);
    CHECK(solver.numInteriorNodes() == std::size_t((n - 1) * (n - 1) * (n - 1)));
    // Two columns at once: the quadratic and the linear data, row-major.
    const auto q = boundaryData(mesh, solver.boundaryNodes(), quadratic);
    const auto l = boundaryData(mesh, solver.boundaryNodes(), linear);
    std::vector<double> both;
    for (std::size_t b = 0; b < q.size(); ++b) {
      both.push_back(q[b]);
      both.push_back(l[b]);
    }
    const auto u = solver.solve(both, 2);
    std::vector<double> uq(mesh.numNodes()), ul(mesh.numNodes());
    for (std::size_t v = 0; v < mesh.numNodes(); ++v) {
      uq[v] = u[2 * v];
      ul[v] = u[2 * v + 1];
    }
    CHECK(maxNodeError(mesh, ul, linear) < 1e-12);
    errors.push_back(maxNodeError(mesh, uq, quadratic));
    // Gradients of the linear column: exact at every node.
    const auto g = nodalGradients(mesh, ul, 1);
    for (std::size_t v = 0; v < mesh.numNodes(); ++v) {
      CHECK(g[v * 3 + 0] == Approx(1.0).margin(1e-10));
      CHECK(g[v * 3 + 1] == Approx(-2.0).margin(1e-10));
      CHECK(g[v * 3 + 2] == Approx(0.5).margin(1e-10));
    }
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    INFO("error " << errors[k - 1] << " -> " << errors[k]);
    CHECK(errors[k] < errors[k - 1]);
    CHECK(std::log2(errors[k - 1] / errors[k]) > 1.5);
  }
}

TEST_CASE("nodal gradients are continuous averages that converge for smooth data", "[harmonic]") {
  const Cage2 cage = test::regularPolygonCage(9);
  std::vector<double> errors;
  for (double s : {0.02, 0.01}) {
    InteriorMeshOptions o;
    o.relativeSize = s;
    const SimplexMesh<2> mesh = meshCageInterior(cage, o);
    const HarmonicSolver<2> solver(mesh);
    const auto u = solver.solve(boundaryData(mesh, solver.boundaryNodes(), reZ3), 1);
    const auto g = nodalGradients(mesh, u, 1);
    double e = 0;
    for (std::size_t v = 0; v < mesh.numNodes(); ++v) {
      const glm::dvec2 p = mesh.nodes[v];
      if (glm::length(p) > 0.8)
        continue;  // interior nodes (averages are one-sided at the boundary)
      e = std::max(e, glm::length(glm::dvec2(g[2 * v], g[2 * v + 1]) -
                                  glm::dvec2(3 * (p.x * p.x - p.y * p.y), -6 * p.x * p.y)));
    }
    errors.push_back(e);
  }
  INFO("gradient errors " << errors[0] << " -> " << errors[1]);
  CHECK(errors[1] < 0.75 * errors[0]);  // first order on unstructured meshes (measured 0.59)
  CHECK(errors[1] < 0.05);
}

TEST_CASE("a set cancel flag stops the solves", "[harmonic]") {
  const SimplexMesh<3> mesh = test::cubeTetMesh(4);
  const HarmonicSolver<3> solver(mesh);
  std::atomic<bool> cancel{true};
  const std::vector<double> data(solver.boundaryNodes().size() * 3, 1.0);
  CHECK_THROWS_AS(solver.solve(data, 3, 0, &cancel), Cancelled);
  CHECK_THROWS_AS(solver.solve({1.0}, 1), InvalidInput);
}

TEST_CASE("the solves give the same values on one thread and on several", "[harmonic]") {
  // 3D: batches of columns on CHOLMOD workspaces of their own; 40 columns make three batches.
  const SimplexMesh<3> mesh = test::cubeTetMesh(5);
  const HarmonicSolver<3> solver(mesh);
  const std::size_t nb = solver.boundaryNodes().size(), columns = 40;
  std::vector<double> data(nb * columns);
  for (std::size_t b = 0; b < nb; ++b) {
    const glm::dvec3 p = mesh.nodes[std::size_t(solver.boundaryNodes()[b])];
    for (std::size_t c = 0; c < columns; ++c)
      data[b * columns + c] = std::sin(double(c) + p.x) * p.y + double(c % 7) * p.z;
  }
  const std::vector<double> one = solver.solve(data, columns, 1);
  const std::vector<double> several = solver.solve(data, columns, 4);
  CHECK(one == several);
  // Linear data is reproduced exactly in every column (each batch solved in full).
  std::vector<double> linear(nb * columns);
  for (std::size_t b = 0; b < nb; ++b) {
    const glm::dvec3 p = mesh.nodes[std::size_t(solver.boundaryNodes()[b])];
    for (std::size_t c = 0; c < columns; ++c) linear[b * columns + c] = double(c) * p.x - p.y + 2 * p.z;
  }
  const std::vector<double> u = solver.solve(linear, columns, 3);
  double worst = 0;
  for (std::size_t v = 0; v < mesh.numNodes(); ++v)
    for (std::size_t c = 0; c < columns; ++c) {
      const glm::dvec3 p = mesh.nodes[v];
      worst = std::max(worst, std::abs(u[v * columns + c] - (double(c) * p.x - p.y + 2 * p.z)));
    }
  CHECK(worst < 1e-9);
}
