// Points far from the cage, up to the largest finite doubles: every kernel gives finite coordinates
// with the identities of the far side (sum phi = 0 for Green, sum lambda = 1 for MVC), with and
// without exit faces, one point at a time and in batches.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "core/deform/deformation_method.h"
#include "core/coordinates/exit_face_extension.h"
#include "tests/support/cage_family.h"

using namespace gc;

namespace {

/// Far points in several directions, from 1e3 to 1e308 cage diameters (the cages are unit-sized).
template <int D>
std::vector<typename Cage<D>::Vec> farPoints() {
  std::vector<typename Cage<D>::Vec> points;
  const double exponents[] = {3, 5, 7, 9, 11, 15, 30, 100, 153, 154, 155, 200, 300, 307, 308};
  for (double e : exponents) {
    const double r = std::pow(10.0, e);
    typename Cage<D>::Vec a(0.0), b(0.0);
    a[0] = r;
    b[0] = -0.6 * r;
    b[1] = 0.8 * r;
    points.push_back(a);
    points.push_back(b);
    if constexpr (D == 3) {
      typename Cage<D>::Vec c(0.0);
      c[2] = -r;
      points.push_back(c);
    }
  }
  points.push_back(typename Cage<D>::Vec(std::numeric_limits<double>::max()));
  points.push_back(typename Cage<D>::Vec(-std::numeric_limits<double>::max()));
  return points;
}

template <int D>
Cage<D> farTestCage();
template <>
Cage2 farTestCage<2>() {
  return test::lPolygonCage();
}
template <>
Cage3 farTestCage<3>() {
  return test::lPrismCage();
}

template <int D>
void checkFar(const std::string& method, const MethodOptions& options) {
  const Cage<D> cage = farTestCage<D>();
  const auto kernel = makeDeformationMethod<D>(method, options)->makeKernel(cage, {});
  const int nc = kernel->numCoefficients();
  const int nv = static_cast<int>(cage.numVertices());
  const auto points = farPoints<D>();
  std::vector<double> coeffs(nc), grads(std::size_t(nc) * D);
  std::vector<double> many(points.size() * nc);
  std::unique_ptr<bool[]> onCage(new bool[points.size()]);
  kernel->evaluateMany(points.data(), static_cast<int>(points.size()), many.data(), nullptr, onCage.get());
  for (std::size_t p = 0; p < points.size(); ++p) {
    INFO(method << " " << D << "D, point " << p << " at |x| = " << std::abs(points[p][0]));
    CHECK_FALSE(kernel->evaluate(points[p], coeffs.data(), grads.data()));
    CHECK_FALSE(onCage[p]);
    double sum = 0.0, sumAbs = 0.0, scaleOfX = 0.0;
    typename Cage<D>::Vec reproduced(0.0);
    bool finite = true;
    for (int c = 0; c < nc; ++c) {
      finite = finite && std::isfinite(coeffs[c]) && std::isfinite(many[p * nc + c]);
      for (int k = 0; k < D; ++k) finite = finite && std::isfinite(grads[std::size_t(c) * D + k]);
    }
    REQUIRE(finite);
    for (int i = 0; i < nv; ++i) {
      sum += coeffs[i];
      sumAbs += std::abs(coeffs[i]);
      reproduced += coeffs[i] * cage.vertices[i];
      scaleOfX += std::abs(coeffs[i]) * glm::length(cage.vertices[i]);
    }
    // Far away the coefficients that reproduce eta grow like the distance (MVC; Green through an
    // exit face), so their sums are exact only up to rounding of numbers that large: the bound is
    // relative to sum |coefficient| (and 1e-14 of it is about 45 ulps).
    const double tol = 1e-14 * std::max(1.0, sumAbs);
    if (method == "mvc") {
      CHECK(std::abs(sum - 1.0) <= tol);  // partition of unity
      const double linearTol = 1e-14 * (scaleOfX + glm::length(points[p]));
      CHECK(glm::length(reproduced - points[p]) <= linearTol);  // linear precision
    } else if (options.exitFaces.empty()) {
      CHECK(std::abs(sum) <= 1e-12);  // the winding number outside
    } else {
      CHECK(std::abs(sum - 1.0) <= tol);  // the exit face's affine extension
    }
  }
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("far points: every method gives finite coordinates at any finite distance",
                       "[far]", ((int D), D), 2, 3) {
  SECTION("green") {
    checkFar<D>("green", {});
  }
  SECTION("mvc") {
    checkFar<D>("mvc", {});
  }
  SECTION("green with exit faces") {
    MethodOptions options;
    options.exitFaces = {1, 3, D == 2 ? 4 : 10};
    checkFar<D>("green", options);
  }
}

TEMPLATE_TEST_CASE_SIG("far points: the nearest exit face is found however far the point is",
                       "[far][exit]", ((int D), D), 2, 3) {
  const Cage<D> cage = farTestCage<D>();
  // Edge 1 of the L polygon and triangle 10 of the L prism lie on the x = 2 side, face 3 (the edge
  // x = 1 / a bottom triangle reaching x = 1) elsewhere: a point far along +x is nearest to the
  // x = 2 face at every distance, with no overflow of the distances.
  const int side = D == 2 ? 1 : 10;
  ExitFaceExtension<D> extension(makeDeformationMethod<D>("green", {})->makeKernel(cage, {}), cage,
                                 {3, side});
  for (double e : {1.0, 10.0, 100.0, 153.0, 155.0, 200.0, 300.0, 308.0}) {
    typename Cage<D>::Vec p(0.5);
    p[0] = std::pow(10.0, e);
    INFO("x = 1e" << e);
    CHECK(extension.nearestExitFace(p) == side);
  }
  typename Cage<D>::Vec p(0.5);
  p[0] = std::numeric_limits<double>::max();
  CHECK(extension.nearestExitFace(p) == side);
}

TEST_CASE("far points: MVC 3D gradients of the far-field rule match central differences",
          "[far][gradient]") {
  const Cage3 cage =
      test::lPrismCage();  // diameter 3: the far-field rule starts at 12 from its centre
  const auto kernel = makeDeformationMethod<3>("mvc", {})->makeKernel(cage, {});
  const int nv = kernel->numCoefficients();
  for (double r : {13.0, 40.0, 1e3, 1e6}) {
    const glm::dvec3 eta =
        glm::dvec3(1.0, 1.0, 0.5) + r * glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
    std::vector<double> c(nv), g(3 * nv), cp(nv), cm(nv);
    kernel->evaluate(eta, c.data(), g.data());
    const double h = 1e-4 * r;
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = h;
      kernel->evaluate(eta + e, cp.data(), nullptr);
      kernel->evaluate(eta - e, cm.data(), nullptr);
      for (int i = 0; i < nv; ++i) {
        const double fd = (cp[i] - cm[i]) / (2 * h);
        INFO("r " << r << " vertex " << i << " direction " << k);
        // lambda ~ r / diameter, its derivative ~ 1 / diameter; central differences err by
        // O(h^2) relative (1e-8) plus rounding of lambda (~1e-16 r) over 2h.
        CHECK(std::abs(g[i * 3 + k] - fd) <= 1e-6 * (1.0 + std::abs(fd)));
      }
    }
  }
}
