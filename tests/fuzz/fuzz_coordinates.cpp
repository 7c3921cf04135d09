// Fuzz target: a small 2D or 3D cage decoded from the bytes through validateCage, and when it is
// valid, Green (plain and with exit faces) and Mean Value Coordinates at fixed and fuzz-given
// points: every value and gradient finite, and off the cage sum phi equal to the winding number
// (Green), the winding number plus the exit face's 1 outside (exit faces), 1 (MVC).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/cage.h"
#include "core/geometry/cage_validation.h"
#include "core/coordinates/exit_face_extension.h"
#include "core/coordinates/green_coordinates_2d.h"
#include "core/coordinates/green_coordinates_3d.h"
#include "core/coordinates/mean_value_coordinates_2d.h"
#include "core/coordinates/mean_value_coordinates_3d.h"
#include "core/geometry/point_face_distance.h"
#include "core/geometry/winding_number.h"
#include "fuzz_support.h"

using namespace gc;

namespace {

/// The fuzz bytes read in order; zeros once they run out.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// A coordinate on a grid of 1/64 in [-512, 512).
  double coordinate() {
    const int v = int(std::int16_t(std::uint16_t(byte()) | std::uint16_t(byte()) << 8));
    return v / 64.0;
  }
  bool empty() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

/// Mode byte: bits 0-1 the kind of cage, bit 2 free coordinates (else a perturbed template),
/// bit 3 flip every face, bit 4 exit faces.
enum CageKind { kLoops2 = 0, kEdges2 = 1, kTemplate3 = 2, kTriangles3 = 3 };

Cage2 decodeCage2(ByteReader& in, bool loops, double scale) {
  Cage2 cage;
  if (loops) {
    const int numLoops = 1 + in.byte() % 3;
    for (int l = 0; l < numLoops; ++l) {
      const int first = int(cage.vertices.size()), n = 2 + in.byte() % 7;
      for (int k = 0; k < n; ++k) {
        const double x = in.coordinate(), y = in.coordinate();
        cage.vertices.push_back(scale * glm::dvec2(x, y));
        cage.faces.push_back({first + k, first + (k + 1) % n});
      }
    }
  } else {
    const int nv = 2 + in.byte() % 10, ne = in.byte() % 16;
    for (int k = 0; k < nv; ++k) {
      const double x = in.coordinate(), y = in.coordinate();
      cage.vertices.push_back(scale * glm::dvec2(x, y));
    }
    for (int k = 0; k < ne; ++k) cage.faces.push_back({in.byte() % (nv + 1), in.byte() % (nv + 1)});
  }
  return cage;
}

/// Closed triangle meshes, outward: tetrahedron, octahedron, cube, n-gon bipyramid, two tetrahedra.
Cage3 templateCage(int kind, int n) {
  Cage3 c;
  auto tetra = [&c](glm::dvec3 offset) {
    const int b = int(c.vertices.size());
    for (glm::dvec3 v : {glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}})
      c.vertices.push_back(v + offset);
    for (std::array<int, 3> f : {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
      c.faces.push_back({b + f[0], b + f[1], b + f[2]});
  };
  switch (kind) {
    case 0:
      tetra({0, 0, 0});
      break;
    case 1:
      c.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      c.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
      break;
    case 2:
      for (int i = 0; i < 8; ++i) c.vertices.push_back({i & 1, (i >> 1) & 1, (i >> 2) & 1});
      c.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      break;
    case 3: {
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        c.vertices.push_back({std::cos(a), std::sin(a), 0});
      }
      c.vertices.push_back({0, 0, 1});
      c.vertices.push_back({0, 0, -1});
      for (int k = 0; k < n; ++k) {
        c.faces.push_back({k, (k + 1) % n, n});
        c.faces.push_back({(k + 1) % n, k, n + 1});
      }
      break;
    }
    default:
      tetra({0, 0, 0});
      tetra({3, 0, 0});
      break;
  }
  return c;
}

Cage3 decodeCage3(ByteReader& in, CageKind kind, bool freeCoordinates, double scale) {
  Cage3 cage;
  if (kind == kTemplate3) {
    const int which = in.byte() % 5, n = 3 + in.byte() % 6;
    cage = templateCage(which, n);
    for (glm::dvec3& v : cage.vertices) {
      glm::dvec3 d;
      for (int k = 0; k < 3; ++k) d[k] = in.coordinate();
      v = scale * (freeCoordinates ? d : 4.0 * v + d / 16.0);
    }
  } else {
    const int nv = 4 + in.byte() % 8, nf = in.byte() % 20;
    for (int k = 0; k < nv; ++k) {
      glm::dvec3 v;
      for (int j = 0; j < 3; ++j) v[j] = in.coordinate();
      cage.vertices.push_back(scale * v);
    }
    for (int k = 0; k < nf; ++k)
      cage.faces.push_back({in.byte() % (nv + 1), in.byte() % (nv + 1), in.byte() % (nv + 1)});
  }
  return cage;
}

template <int D>
double distanceToCage(const Cage<D>& cage, const typename Cage<D>::Vec& p) {
  double d = INFINITY;
  for (std::size_t j = 0; j < cage.numFaces(); ++j) d = std::min(d, pointFaceDistance(cage, j, p));
  return d;
}

/// The winding number, exactly 0 outside the bounding box (windingNumber itself overflows for
/// points beyond ~1e150).
template <int D>
double windingNumberOracle(const Cage<D>& cage, const typename Cage<D>::Vec& p) {
  for (int k = 0; k < D; ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : cage.vertices) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
    if (p[k] < lo || p[k] > hi) return 0.0;
  }
  return windingNumber(cage, p);
}

template <int D>
typename Cage<D>::Vec faceCentroid(const Cage<D>& cage, std::size_t j) {
  typename Cage<D>::Vec c(0.0);
  for (int v : cage.faces[j]) c += cage.vertices[v] / double(D);
  return c;
}

/// The fixed points (centre, near and far outside, every vertex and face centroid, just inside and
/// outside each face) and then up to 16 points from the remaining bytes (a scale byte, D
/// coordinates).
template <int D>
std::vector<typename Cage<D>::Vec> testPoints(const Cage<D>& cage, ByteReader& in, double scale) {
  using Vec = typename Cage<D>::Vec;
  const Vec centre = cageCenter(cage);
  const double diameter = cageDiameter(cage);
  std::vector<Vec> points = {centre, Vec(0.0)};
  Vec dir(0.0);
  for (int k = 0; k < D; ++k) dir[k] = 1.0 / (k + 1);
  for (double r : {0.75, 2.0, 1e3, 1e6}) points.push_back(centre + r * diameter * dir);
  points.insert(points.end(), cage.vertices.begin(), cage.vertices.end());
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    const Vec c = faceCentroid(cage, j), n = faceNormal(cage, j);
    points.push_back(c);
    for (double h : {-1e-3, 1e-3, -1e-9, 1e-9}) points.push_back(c + h * diameter * n);
  }
  for (int k = 0; k < 16 && !in.empty(); ++k) {
    // Scaled by 2^-64 .. 2^956: from next to the cage out to where squared distances overflow.
    const double far = std::ldexp(scale, int(in.byte()) * 4 - 64);
    Vec p;
    for (int j = 0; j < D; ++j) p[j] = far * in.coordinate();
    points.push_back(p);
  }
  return points;
}

/// Evaluates `kernel` at `p` (values with and without gradients): everything finite; returns
/// sum of the first `numPhi` coefficients, their absolute sum in `absSum`, and on-cage.
template <int D>
double evaluateChecked(const CoordinateKernel<D>& kernel, const typename Cage<D>::Vec& p,
                       int numPhi, double& absSum, bool& onCage) {
  const int nc = kernel.numCoefficients();
  std::vector<double> coeffs(nc), coeffs2(nc), grads(static_cast<std::size_t>(D) * nc);
  onCage = kernel.evaluate(p, coeffs.data(), grads.data());
  FUZZ_CHECK(fuzz::allFinite(coeffs.data(), coeffs.size()));
  FUZZ_CHECK(fuzz::allFinite(grads.data(), grads.size()));
  // (Without gradients the kernel may decide on-cage differently within rounding of the
  // tolerance, so only finiteness is compared here.)
  kernel.evaluate(p, coeffs2.data(), nullptr);
  FUZZ_CHECK(fuzz::allFinite(coeffs2.data(), coeffs2.size()));
  bool many = false;
  kernel.evaluateMany(&p, 1, coeffs2.data(), nullptr, &many);
  FUZZ_CHECK(fuzz::allFinite(coeffs2.data(), coeffs2.size()));
  double sum = 0;
  absSum = 0;
  for (int i = 0; i < numPhi; ++i) {
    sum += coeffs[i];
    absSum += std::abs(coeffs[i]);
  }
  return sum;
}

/// |value - expected| small relative to the magnitudes that went into value.
bool close(double value, double expected, double absSum) {
  return std::abs(value - expected) <= 1e-6 * (1.0 + absSum);
}

template <int D, typename Green, typename Mvc>
void checkCoordinates(Cage<D>& cage, ByteReader& in, bool withExitFaces, double scale) {
  std::vector<int> exitFaces;
  if (withExitFaces) {
    const int count = 1 + in.byte() % 3;
    for (int k = 0; k < count; ++k) exitFaces.push_back(in.byte() % int(cage.numFaces()));
    std::sort(exitFaces.begin(), exitFaces.end());
    exitFaces.erase(std::unique(exitFaces.begin(), exitFaces.end()), exitFaces.end());
  }
  const Green green(cage);
  const Mvc mvc(cage);
  std::unique_ptr<ExitFaceExtension<D>> exits;
  if (withExitFaces)
    exits = std::make_unique<ExitFaceExtension<D>>(std::make_unique<Green>(cage), cage, exitFaces);
  const int nv = int(cage.numVertices());
  const double diameter = cageDiameter(cage);
  for (const auto& p : testPoints(cage, in, scale)) {
    double absSum = 0;
    bool onCage = false;
    const double phi = evaluateChecked<D>(green, p, nv, absSum, onCage);
    // Off the cage (and not so close that the winding number itself is in doubt).
    const bool off = !onCage && distanceToCage(cage, p) > 1e-6 * diameter;
    const double w = windingNumberOracle(cage, p);
    const bool wIsInteger = std::abs(w - std::round(w)) < 1e-6;
    if (off && wIsInteger) FUZZ_CHECK(close(phi, w, absSum));

    const double lambda = evaluateChecked<D>(mvc, p, nv, absSum, onCage);
    // MVC: a partition of unity off a 2D cage; in 3D inside only (outside, sum w may vanish).
    if (off && (D == 2 || (wIsInteger && std::round(w) == 1.0)))
      FUZZ_CHECK(close(lambda, 1.0, absSum));

    if (exits) {
      const int face = exits->nearestExitFace(p);
      FUZZ_CHECK(std::find(exitFaces.begin(), exitFaces.end(), face) != exitFaces.end());
      const double extended = evaluateChecked<D>(*exits, p, nv, absSum, onCage);
      if (off && wIsInteger) FUZZ_CHECK(close(extended, w < 0.5 ? w + 1.0 : w, absSum));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int mode = in.byte();
  const CageKind kind = CageKind(mode & 3);
  const bool freeCoordinates = mode & 4, flip = mode & 8, withExitFaces = mode & 16;
  const double scale = std::ldexp(1.0, int(in.byte() % 33) - 16);
  std::vector<std::string> warnings;
  if (kind == kLoops2 || kind == kEdges2) {
    Cage2 cage = decodeCage2(in, kind == kLoops2, scale);
    if (flip)
      for (auto& f : cage.faces) std::swap(f[0], f[1]);
    if (!fuzz::acceptsInput([&] { validateCage(cage, "fuzz.cage2", warnings); })) return 0;
    FUZZ_CHECK(cage.numFaces() > 0);  // a valid cage has faces
    checkCoordinates<2, GreenCoordinates2D, MeanValueCoordinates2D>(cage, in, withExitFaces, scale);
  } else {
    Cage3 cage = decodeCage3(in, kind, freeCoordinates, scale);
    if (flip)
      for (auto& f : cage.faces) std::swap(f[1], f[2]);
    if (!fuzz::acceptsInput([&] { validateCage(cage, "fuzz.obj", warnings); })) return 0;
    FUZZ_CHECK(cage.numFaces() > 0);
    checkCoordinates<3, GreenCoordinates3D, MeanValueCoordinates3D>(cage, in, withExitFaces, scale);
  }
  return 0;
}
