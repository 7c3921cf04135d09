// Tests of binding in blocks: results bit-identical to one bind of every point.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/deform/block_binding.h"
#include "core/geometry/procedural_shapes.h"

using namespace gc;

namespace {

/// Every result of a blocked bind equals the one of a single bind, bit for bit.
template <int D>
void checkBlockedEqualsWhole(const std::string& method, const Cage<D>& rest,
                             const Cage<D>& deformed,
                             const std::vector<typename Cage<D>::Vec>& points) {
  using Vec = typename Cage<D>::Vec;
  using Mat = typename CageDeformer<D>::Mat;
  BindOptions bind;
  bind.gradients = true;
  bind.threads = 2;
  CageDeformer<D> whole(makeDeformationMethod<D>(method, {}));
  whole.bind(rest, points, bind);
  std::vector<Vec> moved(points.size());
  std::vector<Mat> J(points.size());
  whole.deform(deformed, moved.data());
  whole.jacobians(deformed, J.data());
  const std::size_t nc = whole.numCoefficients();
  std::vector<double> row(nc), blockRow(nc);

  CageDeformer<D> blocked(makeDeformationMethod<D>(method, {}));
  std::vector<std::size_t> sizes;
  std::size_t mismatches = 0;
  bindInBlocks(blocked, rest, points, bind, 256, [&](std::size_t begin, std::size_t count) {
    sizes.push_back(count);
    std::vector<Vec> part(count);
    std::vector<Mat> partJ(count);
    blocked.deform(deformed, part.data());
    blocked.jacobians(deformed, partJ.data());
    for (std::size_t i = 0; i < count; ++i) {
      mismatches += part[i] != moved[begin + i] ? 1 : 0;
      mismatches += partJ[i] != J[begin + i] ? 1 : 0;
      whole.coordinateRow(begin + i, row.data());
      blocked.coordinateRow(i, blockRow.data());
      mismatches += row != blockRow ? 1 : 0;
    }
  });
  CHECK(sizes == std::vector<std::size_t>{256, 256, 256, 232});
  CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("block sizes are whole coordinate tiles", "[block_binding]") {
  CHECK(roundBlockPoints(0) == 256);
  CHECK(roundBlockPoints(1) == 256);
  CHECK(roundBlockPoints(256) == 256);
  CHECK(roundBlockPoints(257) == 512);
  CHECK(roundBlockPoints(kMaxBlockPoints) == kMaxBlockPoints);
}

TEST_CASE("automatic blocks keep a block's storage near 64 MiB", "[block_binding]") {
  CHECK(autoBlockPoints(20, 3, false) == kMaxBlockPoints);
  const std::size_t big = autoBlockPoints(326, 3, true);  // the Armadillo cage with gradients
  CHECK(big % 256 == 0);
  CHECK(double(big) * 326 * 8 * 4 <= kBlockStorageBytes);
  CHECK(double(big + 256) * 326 * 8 * 4 > kBlockStorageBytes);
  CHECK(autoBlockPoints(1000000, 3, true) == 256);
}

TEST_CASE("bound bytes count coordinates, gradients and the rebinding copy", "[block_binding]") {
  CHECK(boundBytes(256, 10, 3, false) == 2.0 * 256 * 10 * 8);
  CHECK(boundBytes(300, 10, 3, true) == 2.0 * 512 * 10 * 8 * 4);
}

TEST_CASE("binding in blocks gives bit-identical results, 3D Green and MVC", "[block_binding]") {
  const glm::dvec3 radii(1.0, 0.7, 1.6);
  const Cage3 rest = makeUvSphereCage(4, 6, radii);
  Cage3 deformed = rest;
  for (std::size_t i = 0; i < deformed.vertices.size(); ++i)
    deformed.vertices[i] += glm::dvec3(0.1 * std::sin(double(i)), 0.05 * std::cos(3.0 * i), 0.0);
  const std::vector<glm::dvec3> points = samplePointsInEllipsoid(1000, radii * 0.8, 7);
  checkBlockedEqualsWhole<3>("green", rest, deformed, points);
  checkBlockedEqualsWhole<3>("mvc", rest, deformed, points);
}

TEST_CASE("binding in blocks gives bit-identical results, 2D", "[block_binding]") {
  Cage2 rest;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    rest.vertices.emplace_back(std::cos(a), 0.7 * std::sin(a));
    rest.faces.push_back({i, (i + 1) % n});
  }
  Cage2 deformed = rest;
  deformed.vertices[3] += glm::dvec2(0.2, 0.1);
  std::vector<glm::dvec2> points;
  for (int i = 0; i < 1000; ++i)
    points.emplace_back(0.6 * std::cos(0.37 * i) * (i % 7) / 7.0, 0.4 * std::sin(0.91 * i));
  checkBlockedEqualsWhole<2>("green", rest, deformed, points);
  checkBlockedEqualsWhole<2>("mvc", rest, deformed, points);
}

TEST_CASE("binding no points in blocks is refused as bind() refuses it", "[block_binding]") {
  CageDeformer<3> deformer(makeDeformationMethod<3>("green", {}));
  const Cage3 cage = makeUvSphereCage(3, 4, glm::dvec3(1.0));
  CHECK_THROWS(
      bindInBlocks(deformer, cage, {}, BindOptions{}, 256, [](std::size_t, std::size_t) {}));
}
