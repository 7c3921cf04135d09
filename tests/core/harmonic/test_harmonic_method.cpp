// Harmonic Coordinates through the registry and CageDeformer: options, binds with gradients,
// Jacobians, outside points at rest, phases, setup figures, cancel and a failed mesh.
#include <atomic>
#include <catch2/catch.hpp>

#include "core/deform/cage_deformer.h"
#include "core/util/errors.h"
#include "support/harmonic_cages.h"

using namespace gc;

namespace {

MethodOptions meshSize(double s) {
  MethodOptions o;
  o.meshSize = s;
  return o;
}

}  // namespace

TEST_CASE("harmonic is registered with its mesh-size option", "[harmonic][registry]") {
  const MethodInfo& info = methodInfo("harmonic");
  CHECK(info.label == "Harmonic Coordinates");
  CHECK(info.shortLabel == "HC");
  CHECK_FALSE(info.definedOutside);
  CHECK(info.supportsMeshSize);
  CHECK(warnsOutsideCage(info, false));
  CHECK(info.cost.setupSeconds(2) > 0.0);
  CHECK(info.cost.setupSeconds(3) > 0.0);
  CHECK(info.defaultMeshSize(2) > 0.0);
  CHECK(info.defaultMeshSize(3) >= info.defaultMeshSize(2));
  CHECK_FALSE(methodInfo("green").supportsMeshSize);
  CHECK_THROWS_WITH(makeDeformationMethod<2>("mvc", meshSize(0.05)),
                    Catch::Contains("--mesh-size") && Catch::Contains("harmonic only"));
  CHECK_THROWS_WITH(makeDeformationMethod<3>("green", meshSize(0.05)),
                    Catch::Contains("harmonic only"));
  CHECK_THROWS_WITH(makeDeformationMethod<2>("harmonic", meshSize(0.0)),
                    Catch::Contains("[0.001, 0.5]"));
  CHECK_THROWS_AS(makeDeformationMethod<2>("harmonic", meshSize(0.6)), InvalidInput);
  MethodOptions blend;
  blend.scaleBlend = 0.5;
  CHECK_THROWS_WITH(makeDeformationMethod<2>("harmonic", blend), Catch::Contains("green only"));
  const auto m = makeDeformationMethod<3>("harmonic", meshSize(0.5));
  CHECK(m->numCoefficients(test::cubeCage()) == 8 + 3);
  CHECK(makeDeformationMethod<2>("mvc", {})->numCoefficients(test::lPolygonCage()) == 6);
  CHECK(makeDeformationMethod<2>("green", {})->numCoefficients(test::lPolygonCage()) == 12);
}

TEST_CASE("a harmonic bind with gradients: identity at rest, the affine map for a moved cage",
          "[harmonic]") {
  const Cage2 cage = test::lPolygon20Cage();
  std::vector<glm::dvec2> pts = test::pointsInside(cage, 2, 400);
  pts.push_back({3, 3});     // outside
  pts.push_back({-1, 0.5});  // outside
  pts.push_back({2, 0.5});   // on the cage
  CageDeformer<2> d(makeDeformationMethod<2>("harmonic", meshSize(0.05)));
  BindOptions opt;
  opt.gradients = true;
  std::vector<std::string> phases;
  opt.phase = [&](const std::string& p) { phases.push_back(p); };
  double last = -1;
  bool monotone = true;
  opt.progress = [&](double f) {
    monotone = monotone && f >= last - 1e-12;
    last = f;
  };
  d.bind(cage, pts, opt);
  CHECK(monotone);
  CHECK(last == Approx(1.0));
  CHECK(phases ==
        std::vector<std::string>{"meshing", "factorisation", "solves", "gradients", "evaluation"});
  CHECK(d.numCoefficients() == cage.numVertices() + 2);
  CHECK(d.stats().pointsOnCage == 1);
  CHECK(d.stats().setupSeconds > 0.0);
  REQUIRE(!d.stats().setupFigures.empty());
  CHECK(d.stats().setupFigures[0].first == "mesh nodes");

  const glm::dmat2 a(1.2, 0.3, -0.4, 0.9);
  const glm::dvec2 t(0.5, -2.0);
  Cage2 moved = cage;
  for (auto& v : moved.vertices) v = a * v + t;
  std::vector<glm::dvec2> out(pts.size());
  std::vector<glm::dmat2> jac(pts.size());
  for (const bool affine : {false, true}) {
    const Cage2& target = affine ? moved : cage;
    d.deform(target, out.data());
    d.jacobians(target, jac.data());
    for (std::size_t p = 0; p + 3 < pts.size(); ++p) {
      const glm::dvec2 expect = affine ? a * pts[p] + t : pts[p];
      CHECK(glm::length(out[p] - expect) < 1e-9 * 3);
      const glm::dmat2 j = affine ? a : glm::dmat2(1.0);
      for (int c = 0; c < 2; ++c)
        for (int r = 0; r < 2; ++r) CHECK(jac[p][c][r] == Approx(j[c][r]).margin(1e-8));
    }
    // Outside points stay at rest, with the identity as their Jacobian.
    for (std::size_t p = pts.size() - 3; p + 1 < pts.size(); ++p) {
      CHECK(out[p] == pts[p]);
      CHECK(jac[p] == glm::dmat2(1.0));
    }
    // The point on the cage moves with it.
    CHECK(glm::length(out.back() - (affine ? a * pts.back() + t : pts.back())) < 1e-12);
  }
  // A partial update equals a full deform.
  Cage2 partial = moved;
  partial.vertices[3] += glm::dvec2(0.1, 0.05);
  std::vector<glm::dvec2> full(pts.size());
  d.deform(partial, full.data());
  d.deform(moved, out.data());
  d.deformPartial(partial, out.data());
  for (std::size_t p = 0; p < pts.size(); ++p) CHECK(glm::length(out[p] - full[p]) < 1e-12);

  // The same rest cage binds again without a new setup (blocks, rebinds of other points).
  d.bind(cage, std::vector<glm::dvec2>(pts.begin(), pts.begin() + 10), opt);
  CHECK(d.stats().setupSeconds == 0.0);
  CHECK(!d.stats().setupFigures.empty());
}

TEST_CASE("a harmonic bind cancels during the setup and fails on a self-intersecting cage",
          "[harmonic]") {
  const Cage2 cage = test::lPolygon20Cage();
  const std::vector<glm::dvec2> pts = test::pointsInside(cage, 4, 50);
  CageDeformer<2> d(makeDeformationMethod<2>("harmonic", meshSize(0.05)));
  d.bind(cage, pts, {});
  std::atomic<bool> cancel{false};
  BindOptions opt;
  opt.cancel = &cancel;
  opt.phase = [&](const std::string& p) {
    if (p == "factorisation") cancel = true;
  };
  Cage2 other = cage;
  other.vertices[1].y -= 0.1;
  CHECK_THROWS_AS(d.bind(other, pts, opt), Cancelled);
  CHECK(d.restCage().vertices == cage.vertices);  // the previous binding is kept
  CHECK(d.numPoints() == 50);

  Cage2 crossing = cage;
  crossing.vertices[15] = {1.5, 1.5};  // pulls an edge of the upper arm across the lower one
  crossing.vertices[14] = {2.5, 0.5};
  CHECK_THROWS_WITH(d.bind(crossing, pts, {}), Catch::Contains("cross or touch"));
  CHECK(d.numPoints() == 50);
}

TEST_CASE("a harmonic kernel is set up once for a cage and mesh size, whichever deformer binds",
          "[harmonic][deformer]") {
  const Cage2 cage = test::lPolygon20Cage();
  const std::vector<glm::dvec2> points = {{0.2, 0.2}, {0.3, 0.1}};
  CageDeformer<2> first(makeDeformationMethod<2>("harmonic", meshSize(0.07)));
  first.bind(cage, points, {});
  REQUIRE(first.stats().setupSeconds > 0.0);
  // Another deformer (the editor's bind with gradients after one without): the same kernel.
  CageDeformer<2> second(makeDeformationMethod<2>("harmonic", meshSize(0.07)));
  BindOptions withGradients;
  withGradients.gradients = true;
  second.bind(cage, points, withGradients);
  CHECK(second.stats().setupSeconds == 0.0);
  CHECK(second.stats().setupFigures == first.stats().setupFigures);
  std::vector<double> a(second.numCoefficients()), b(first.numCoefficients());
  second.coordinateRow(1, a.data());
  first.coordinateRow(1, b.data());
  CHECK(a == b);
  // Another mesh size, or another cage, sets up a kernel of its own.
  CageDeformer<2> finer(makeDeformationMethod<2>("harmonic", meshSize(0.06)));
  finer.bind(cage, points, {});
  CHECK(finer.stats().setupSeconds > 0.0);
  Cage2 moved = cage;
  moved.vertices[0] += glm::dvec2(-0.01, 0.0);
  CageDeformer<2> other(makeDeformationMethod<2>("harmonic", meshSize(0.06)));
  other.bind(moved, points, {});
  CHECK(other.stats().setupSeconds > 0.0);
}

TEST_CASE("the process lets another cage's harmonic kernel go before it sets up a new one",
          "[harmonic][deformer]") {
  const Cage2 cage = test::lPolygon20Cage();
  const std::vector<glm::dvec2> points = {{0.2, 0.2}, {0.3, 0.1}};
  std::weak_ptr<const CoordinateKernel<2>> earlier;
  {
    CageDeformer<2> first(makeDeformationMethod<2>("harmonic", meshSize(0.08)));
    first.bind(cage, points, {});
    earlier = first.kernel();
  }
  REQUIRE_FALSE(earlier.expired());  // kept for the next bind of this cage
  Cage2 moved = cage;
  moved.vertices[0] += glm::dvec2(-0.01, 0.0);
  CageDeformer<2> second(makeDeformationMethod<2>("harmonic", meshSize(0.08)));
  bool goneWhileMeshing = false;
  BindOptions options;
  options.phase = [&](const std::string& phase) {
    if (phase == "meshing") goneWhileMeshing = earlier.expired();
  };
  second.bind(moved, points, options);
  CHECK(second.stats().setupSeconds > 0.0);
  CHECK(goneWhileMeshing);  // the two kernels were never in memory together
}
