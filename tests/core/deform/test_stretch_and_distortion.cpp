// Tests of the stretch factors (eq. 13 / 14) and the singular-value distortion measures.
#include <catch2/catch.hpp>

#include <random>

#include "core/deform/distortion.h"
#include "core/deform/stretch_factors.h"
#include "support/cage_family.h"

using namespace gc;

TEST_CASE("3D stretch factor uses the rest area and matches the face map's singular values",
          "[stretch]") {
  const Cage3 rest = test::tetrahedronCage();
  Cage3 scaled = rest;
  for (auto& v : scaled.vertices) v *= 3.0;
  for (std::size_t j = 0; j < rest.numFaces(); ++j) CHECK(stretchFactor(rest, scaled, j) == Approx(3.0));
  // A general linear map of face 3: s = sqrt((s1^2 + s2^2) / 2) of the in-plane map.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  Cage3 moved = rest;
  for (auto& v : moved.vertices) v += glm::dvec3(u(rng), u(rng), u(rng)) * 0.3;
  const auto& f = rest.faces[3];
  const glm::dvec3 e1 = rest.vertices[f[1]] - rest.vertices[f[0]],
                   e2 = rest.vertices[f[2]] - rest.vertices[f[0]];
  const glm::dvec3 t1 = glm::normalize(e1), t2 = glm::normalize(e2 - glm::dot(e2, t1) * t1);
  // Face map in orthonormal rest coordinates: columns = images of t1, t2.
  const glm::dvec3 d1 = moved.vertices[f[1]] - moved.vertices[f[0]],
                   d2 = moved.vertices[f[2]] - moved.vertices[f[0]];
  const double a11 = glm::dot(e1, t1), a21 = glm::dot(e2, t1), a22 = glm::dot(e2, t2);
  const glm::dvec3 img1 = d1 / a11, img2 = (d2 - a21 * img1) / a22;
  const glm::dmat3 F(img1, img2, glm::dvec3(0.0));
  const glm::dvec3 s = singularValues(F);
  CHECK(stretchFactor(rest, moved, 3) == Approx(std::sqrt((s[0] * s[0] + s[1] * s[1]) / 2)));
}

TEST_CASE("2D stretch factor is the length ratio and the blend interpolates to 1", "[stretch]") {
  const Cage2 rest = test::lPolygonCage();
  Cage2 moved = rest;
  moved.vertices[1] = {3, 0};
  CHECK(stretchFactor(rest, moved, 0) == Approx(1.5));
  const auto s0 = blendedStretchFactors(rest, moved, 0.0);
  const auto sh = blendedStretchFactors(rest, moved, 0.5);
  CHECK(s0[0] == 1.0);
  CHECK(sh[0] == Approx(1.25));
}

TEST_CASE("singular values and distortion ratios", "[distortion]") {
  const glm::dmat3 diag(glm::dvec3(2, 0, 0), glm::dvec3(0, -5, 0), glm::dvec3(0, 0, 0.5));
  const glm::dvec3 s = singularValues(diag);
  CHECK(s[0] == Approx(5));
  CHECK(s[1] == Approx(2));
  CHECK(s[2] == Approx(0.5));
  CHECK(distortionRatio(diag) == Approx(10));
  // Rotations do not change singular values.
  const double c = std::cos(0.3), sn = std::sin(0.3);
  const glm::dmat3 R(glm::dvec3(c, sn, 0), glm::dvec3(-sn, c, 0), glm::dvec3(0, 0, 1));
  const glm::dvec3 sr = singularValues(R * diag * glm::transpose(R));
  CHECK(sr[0] == Approx(5));
  CHECK(sr[2] == Approx(0.5));
  const glm::dmat3 singular(glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));
  CHECK(std::isinf(distortionRatio(singular)));
  // 2D: a similarity is conformal with ratio 1; a shear is not.
  const glm::dmat2 sim(glm::dvec2(2 * c, 2 * sn), glm::dvec2(-2 * sn, 2 * c));
  CHECK(distortionRatio(sim) == Approx(1.0));
  CHECK(conformalityResidual(sim) < 1e-15);
  const glm::dmat2 shear(glm::dvec2(1, 0), glm::dvec2(1, 1));
  CHECK(conformalityResidual(shear) > 0.1);
  const glm::dvec2 s2 = singularValues(shear);
  CHECK(s2[0] * s2[1] == Approx(1.0));  // det 1
  CHECK(s2[0] == Approx((1 + std::sqrt(5.0)) / 2));
}
