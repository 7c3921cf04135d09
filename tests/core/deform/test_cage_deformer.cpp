// Property tests of binding and deformation through the method registry (Green and MVC, 2D/3D).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include "core/deform/cage_deformer.h"
#include "core/deform/distortion.h"
#include "core/util/errors.h"
#include "core/geometry/winding_number.h"
#include "support/cage_family.h"

using namespace gc;

namespace {

template <int D>
std::vector<typename Cage<D>::Vec> insidePoints(const Cage<D>& cage, unsigned seed, int count) {
  typename Cage<D>::Vec lo = cage.vertices[0], hi = cage.vertices[0];
  for (const auto& v : cage.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  std::vector<typename Cage<D>::Vec> out;
  for (const auto& p : test::randomPointsInBox<D>(seed, count * 8, lo, hi))
    if (windingNumber(cage, p) > 0.99 && out.size() < std::size_t(count)) out.push_back(p);
  return out;
}

template <int D>
CageDeformer<D> bound(const std::string& method, const Cage<D>& cage,
                      const std::vector<typename Cage<D>::Vec>& pts, BindOptions opt = {},
                      MethodOptions mopt = {}) {
  CageDeformer<D> d(makeDeformationMethod<D>(method, mopt));
  d.bind(cage, pts, opt);
  return d;
}

template <int D>
double maxDistance(const std::vector<typename Cage<D>::Vec>& a,
                   const std::vector<typename Cage<D>::Vec>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a[i] - b[i]));
  return m;
}

std::vector<Cage3> cages3() {
  return {test::tetrahedronCage(), test::cubeCage(), test::lPrismCage(), test::torusCage()};
}
std::vector<Cage2> cages2() {
  return {test::starPolygonCage(11), test::squareWithHoleCage(), test::lPolygonCage()};
}

template <int D>
Cage<D> jiggled(Cage<D> c, unsigned seed, double amount) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  const double diam = cageDiameter(c);
  for (auto& v : c.vertices)
    for (int k = 0; k < D; ++k) v[k] += u(rng) * diam;
  return c;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("the rest cage reproduces the model", "[deformer]", ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  for (const auto& cage : cages)
    for (const std::string method : {"green", "mvc"}) {
      const auto pts = insidePoints(cage, 5, 200);
      auto d = bound(method, cage, pts);
      std::vector<typename Cage<D>::Vec> out(pts.size());
      d.deform(cage, out.data());
      INFO(method << " on a cage of " << cage.numVertices() << " vertices");
      CHECK(maxDistance<D>(out, pts) < 1e-10 * cageDiameter(cage));
    }
}

TEMPLATE_TEST_CASE_SIG("Green deformations follow similarities of the cage exactly", "[deformer]",
                       ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  using Vec = typename Cage<D>::Vec;
  for (const auto& cage : cages) {
    auto sim = [](Vec p) {
      if constexpr (D == 2) {
        const double c = std::cos(0.7), s = std::sin(0.7);
        return Vec(2.5 * (c * p.x - s * p.y) + 1.0, 2.5 * (s * p.x + c * p.y) - 3.0);
      } else {
        const double c = std::cos(0.7), s = std::sin(0.7);
        return Vec(2.5 * (c * p.x - s * p.z) + 1.0, 2.5 * p.y - 3.0, 2.5 * (s * p.x + c * p.z) + 0.5);
      }
    };
    Cage<D> moved = cage;
    for (auto& v : moved.vertices) v = sim(v);
    const auto pts = insidePoints(cage, 9, 100);
    auto d = bound("green", cage, pts);
    std::vector<Vec> out(pts.size()), expect(pts.size());
    d.deform(moved, out.data());
    for (std::size_t i = 0; i < pts.size(); ++i) expect[i] = sim(pts[i]);
    CHECK(maxDistance<D>(out, expect) < 1e-9 * cageDiameter(moved));
  }
}

TEMPLATE_TEST_CASE_SIG("partial update equals full deformation", "[deformer]", ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  for (const auto& cage : cages)
    for (const std::string method : {"green", "mvc"})
      for (Precision prec : {Precision::Double, Precision::Single}) {
        const auto pts = insidePoints(cage, 3, 150);
        BindOptions opt;
        opt.precision = prec;
        auto d = bound(method, cage, pts, opt);
        std::vector<typename Cage<D>::Vec> partial(pts.size()), full(pts.size());
        Cage<D> edited = jiggled(cage, 1, 0.05);
        d.deform(edited, partial.data());
        edited.vertices[1] += typename Cage<D>::Vec(0.1);
        d.deformPartial(edited, partial.data());
        d.deform(edited, full.data());
        double scale = 0;
        for (const auto& p : full) scale = std::max(scale, glm::length(p));
        CHECK(maxDistance<D>(partial, full) <= 1e-12 * scale);
      }
}

TEMPLATE_TEST_CASE_SIG("a bind with gradients stores the same coordinates as one without",
                       "[deformer]", ((int D), D), 2, 3) {
  // Distortion colours on or off must not move the model: the one pass that computes gradients
  // gives the coefficients of the pass without, to the bit (inside, outside and near the cage),
  // except 3D MVC, whose vectorised pass with gradients sums the weights in another order (one
  // division serves 1/s^2 and 1/(s^2 + c^2), the face factor multiplies q first): there they
  // agree to rounding: 1e-12 of the largest coefficient inside, 1e-9 outside, where the formula
  // amplifies it (the tolerances of the kernel's own tests).
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  for (const auto& cage : cages) {
    typename Cage<D>::Vec lo = cage.vertices[0], hi = cage.vertices[0];
    for (const auto& v : cage.vertices) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    auto pts = test::randomPointsInBox<D>(9, 300, lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo));
    pts.push_back(cage.vertices[0]);
    pts.push_back(0.5 * (cage.vertices[0] + cage.vertices[1]));
    for (const std::string method : {"green", "mvc"}) {
      INFO(method << ", cage of " << cage.numVertices() << " vertices");
      BindOptions values, withGradients;
      values.precision = withGradients.precision = Precision::Double;
      withGradients.gradients = true;
      auto a = bound(method, cage, pts, values), b = bound(method, cage, pts, withGradients);
      std::vector<double> ra(a.numCoefficients()), rb(b.numCoefficients());
      const bool toTheBit = method == "green" || D == 2;
      std::size_t differing = 0;
      for (std::size_t p = 0; p < pts.size(); ++p) {
        a.coordinateRow(p, ra.data());
        b.coordinateRow(p, rb.data());
        double largest = 1.0, worst = 0.0;
        for (std::size_t c = 0; c < ra.size(); ++c) {
          largest = std::max(largest, std::abs(ra[c]));
          worst = std::max(worst, std::abs(ra[c] - rb[c]));
        }
        const double tol = windingNumber(cage, pts[p]) > 0.25 ? 1e-12 : 1e-9;
        differing += (toTheBit ? ra == rb : worst <= tol * largest) ? 0 : 1;
      }
      CHECK(differing == 0);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("results do not depend on the thread count", "[deformer]", ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  const auto& cage = cages.back();
  const auto pts = insidePoints(cage, 4, 700);
  for (const std::string method : {"green", "mvc"}) {
    BindOptions one, three;
    one.threads = 1;
    three.threads = 3;
    one.gradients = three.gradients = true;
    auto a = bound(method, cage, pts, one), b = bound(method, cage, pts, three);
    std::vector<double> ra(a.numCoefficients()), rb(b.numCoefficients());
    bool same = true;
    for (std::size_t p = 0; p < pts.size(); ++p) {
      a.coordinateRow(p, ra.data());
      b.coordinateRow(p, rb.data());
      same = same && ra == rb;
    }
    CHECK(same);
    const Cage<D> edited = jiggled(cage, 2, 0.05);
    std::vector<typename CageDeformer<D>::Mat> ja(pts.size()), jb(pts.size());
    a.jacobians(edited, ja.data());
    b.setThreads(2);
    b.jacobians(edited, jb.data());
    CHECK(ja == jb);
  }
}

TEMPLATE_TEST_CASE_SIG("single-precision storage stays within 1e-6 of double", "[deformer]",
                       ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  for (const auto& cage : cages)
    for (const std::string method : {"green", "mvc"}) {
      const auto pts = insidePoints(cage, 8, 200);
      BindOptions single;
      single.precision = Precision::Single;
      auto a = bound(method, cage, pts), b = bound(method, cage, pts, single);
      CHECK(b.coordinateBytes() * 2 == a.coordinateBytes());
      const Cage<D> edited = jiggled(cage, 6, 0.1);
      std::vector<typename Cage<D>::Vec> oa(pts.size()), ob(pts.size());
      a.deform(edited, oa.data());
      b.deform(edited, ob.data());
      CHECK(maxDistance<D>(oa, ob) < 1e-6 * cageDiameter(edited));
    }
}

TEMPLATE_TEST_CASE_SIG("Jacobians match central differences of the deformation", "[deformer]",
                       ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  using Vec = typename Cage<D>::Vec;
  for (const auto& cage : cages)
    for (const std::string method : {"green", "mvc"}) {
      const auto pts = insidePoints(cage, 12, 20);
      const double h = 1e-5 * cageDiameter(cage);
      std::vector<Vec> probes;
      for (const auto& p : pts)
        for (int k = 0; k < D; ++k)
          for (double sgn : {1.0, -1.0}) {
            Vec q = p;
            q[k] += sgn * h;
            probes.push_back(q);
          }
      BindOptions opt;
      opt.gradients = true;
      auto d = bound(method, cage, pts, opt);
      auto dp = bound(method, cage, probes);
      const Cage<D> edited = jiggled(cage, 21, 0.08);
      std::vector<typename CageDeformer<D>::Mat> J(pts.size());
      d.jacobians(edited, J.data());
      std::vector<Vec> moved(probes.size());
      dp.deform(edited, moved.data());
      double worst = 0;
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < D; ++k) {
          const Vec fd = (moved[(i * D + k) * 2] - moved[(i * D + k) * 2 + 1]) / (2 * h);
          worst = std::max(worst, glm::length(fd - J[i][k]) / (1.0 + glm::length(J[i][k])));
        }
      INFO(method);
      CHECK(worst < 1e-5);
    }
}

TEMPLATE_TEST_CASE_SIG("single-precision Jacobians agree with double ones", "[deformer][distortion]",
                       ((int D), D), 2, 3) {
  std::vector<Cage<D>> cages;
  if constexpr (D == 2) cages = cages2(); else cages = cages3();
  for (const auto& cage : cages)
    for (const std::string method : {"green", "mvc"}) {
      const auto pts = insidePoints(cage, 31, 100);  // not a multiple of the 16-point tiles
      BindOptions dbl, sgl;
      dbl.gradients = sgl.gradients = true;
      sgl.precision = Precision::Single;
      auto a = bound(method, cage, pts, dbl), b = bound(method, cage, pts, sgl);
      const Cage<D> edited = jiggled(cage, 8, 0.1);
      std::vector<typename CageDeformer<D>::Mat> ja(pts.size()), jb(pts.size());
      a.jacobians(edited, ja.data());
      b.jacobians(edited, jb.data());
      double worst = 0;
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < D; ++k)
          worst = std::max(worst, glm::length(ja[i][k] - jb[i][k]) / (1.0 + glm::length(ja[i][k])));
      INFO(method);
      CHECK(worst < 1e-5);
    }
}

TEST_CASE("2D Green deformations are conformal", "[deformer][distortion]") {
  for (const auto& cage : cages2()) {
    const auto pts = insidePoints(cage, 13, 200);
    BindOptions opt;
    opt.gradients = true;
    auto d = bound("green", cage, pts, opt);
    std::vector<glm::dmat2> J(pts.size());
    d.jacobians(jiggled(cage, 3, 0.1), J.data());
    double worst = 0;
    for (const auto& j : J) worst = std::max(worst, conformalityResidual(j));
    CHECK(worst < 1e-8);
    // MVC is not conformal for the same edit.
    auto m = bound("mvc", cage, pts, opt);
    m.jacobians(jiggled(cage, 3, 0.1), J.data());
    double mvcWorst = 0;
    for (const auto& j : J) mvcWorst = std::max(mvcWorst, conformalityResidual(j));
    CHECK(mvcWorst > 1e-3);
  }
}

TEST_CASE("a moderate 3D edit keeps Green distortion bounded", "[deformer][distortion]") {
  const Cage3 cage = test::cubeCage();
  const auto pts = insidePoints(cage, 14, 300);
  BindOptions opt;
  opt.gradients = true;
  auto d = bound("green", cage, pts, opt);
  Cage3 edited = cage;
  edited.vertices[7] += glm::dvec3(0.3, 0.2, 0.25);  // pull one corner out
  std::vector<glm::dmat3> J(pts.size());
  d.jacobians(edited, J.data());
  double worst = 0;
  for (const auto& j : J) worst = std::max(worst, distortionRatio(j));
  CHECK(worst > 1.0);
  CHECK(worst < 6.0);
}

TEMPLATE_TEST_CASE_SIG("exit faces: exterior points follow, continuously across the exit face",
                       "[deformer][exit]", ((int D), D), 2, 3) {
  using Vec = typename Cage<D>::Vec;
  Cage<D> cage;
  int exitFace;
  Vec onFace, normal;
  if constexpr (D == 2) {
    cage = test::lPolygonCage();
    exitFace = 1;  // (2,0)->(2,1), the right side
    onFace = Vec(2.0, 0.4);
  } else {
    cage = test::cubeCage();
    exitFace = 10;  // triangle (1,0,0) (1,1,0) (1,1,1) of the x = 1 side
    onFace = Vec(1.0, 0.6, 0.3);
  }
  normal = faceNormal(cage, exitFace);
  MethodOptions mopt;
  mopt.exitFaces = {exitFace};
  const double eps = 1e-7;
  const std::vector<Vec> pts = {onFace - eps * normal, onFace + eps * normal, onFace + 0.5 * normal,
                                onFace + 2.0 * normal};
  auto d = bound("green", cage, pts, {}, mopt);
  std::vector<Vec> out(pts.size());
  d.deform(cage, out.data());
  // At rest every point, inside or out, maps to itself.
  CHECK(maxDistance<D>(out, pts) < 1e-10);
  // A general edit: the two sides of the exit face stay together.
  const Cage<D> edited = jiggled(cage, 17, 0.1);
  d.deform(edited, out.data());
  CHECK(glm::length(out[0] - out[1]) < 1e-5);
  // Without the exit face the exterior collapses to 0 at rest (the plain formula).
  auto plain = bound("green", cage, pts);
  plain.deform(cage, out.data());
  CHECK(glm::length(out[3]) < 1e-10);
}

TEST_CASE("binding can be cancelled and keeps the previous state; progress reaches 1",
          "[deformer][threads]") {
  const Cage3 cage = test::torusCage();
  const auto pts = test::randomPointsInBox<3>(1, 20000, glm::dvec3(-3), glm::dvec3(3));
  CageDeformer<3> d(makeDeformationMethod<3>("green", {}));
  std::vector<double> fractions;
  BindOptions opt;
  opt.progress = [&](double f) { fractions.push_back(f); };
  d.bind(cage, std::vector<glm::dvec3>(pts.begin(), pts.begin() + 1000), opt);
  REQUIRE(!fractions.empty());
  CHECK(fractions.back() == Approx(1.0));
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  std::atomic<bool> cancel{false};
  BindOptions cancelling;
  cancelling.cancel = &cancel;
  cancelling.progress = [&](double f) {
    if (f > 0.1) cancel = true;
  };
  CHECK_THROWS_AS(d.bind(cage, pts, cancelling), Cancelled);
  CHECK(d.numPoints() == 1000);
}

TEST_CASE("the registry lists methods and rejects bad options", "[deformer][registry]") {
  const auto& methods = deformationMethods();
  REQUIRE(methods.size() >= 2);
  CHECK(methods[0].name == "green");
  CHECK(methods[1].name == "mvc");
  MethodOptions blend;
  blend.scaleBlend = 0.5;
  CHECK_THROWS_WITH(makeDeformationMethod<3>("mvc", blend), Catch::Contains("green only"));
  MethodOptions exits;
  exits.exitFaces = {1};
  CHECK_THROWS_WITH(makeDeformationMethod<2>("mvc", exits), Catch::Contains("green only"));
  MethodOptions meshSize;
  meshSize.meshSize = 0.05;
  CHECK_THROWS_WITH(makeDeformationMethod<3>("green", meshSize), Catch::Contains("harmonic only"));
  MethodOptions bad;
  bad.scaleBlend = 1.5;
  CHECK_THROWS_AS(makeDeformationMethod<3>("green", bad), InvalidInput);
  CHECK_THROWS_WITH(makeDeformationMethod<3>("harmonic-misspelt", {}), Catch::Contains("unknown method"));
  MethodOptions outOfRange;
  outOfRange.exitFaces = {99};
  auto m = makeDeformationMethod<3>("green", outOfRange);
  CHECK_THROWS_WITH(m->makeKernel(test::cubeCage(), {}), Catch::Contains("exit face 99"));
}
