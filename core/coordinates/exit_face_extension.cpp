// Exterior extension through exit faces.
#include "core/coordinates/exit_face_extension.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "core/util/errors.h"
#include "core/geometry/point_face_distance.h"

namespace gc {

template <int D>
ExitFaceExtension<D>::ExitFaceExtension(std::unique_ptr<CoordinateKernel<D>> green,
                                        const Cage<D>& rest, std::vector<int> exitFaces)
    : base_(std::move(green)), rest_(rest), unit_(rest) {
  Vec lo = rest.vertices.at(0), hi = lo;
  for (const Vec& v : rest.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  centre_ = 0.5 * lo + 0.5 * hi;
  scale_ = cageDiameter(rest);
  if (!(scale_ > 0.0) || !std::isfinite(scale_)) scale_ = 1.0;
  for (Vec& v : unit_.vertices) v = (v - centre_) / scale_;
  std::set<int> seen;
  for (int l : exitFaces) {
    if (l < 0 || l >= static_cast<int>(rest.numFaces()))
      throw InvalidInput("exit face " + std::to_string(l) + " does not exist (the cage has " +
                         std::to_string(rest.numFaces()) + " faces)");
    if (!seen.insert(l).second)
      throw InvalidInput("exit face " + std::to_string(l) + " is listed twice");
    const auto& f = rest.faces[l];
    glm::mat<D, D, double, glm::defaultp> m;
    for (int k = 1; k < D; ++k) m[k - 1] = rest.vertices[f[k]] - rest.vertices[f[0]];
    m[D - 1] = faceNormal(rest, l);
    exits_.push_back({l, glm::inverse(m)});
  }
}

template <int D>
int ExitFaceExtension<D>::nearestExitFace(const Vec& eta) const {
  if (exits_.empty()) return -1;
  // eta - c scaled by m = max |component| of eta and c, so nothing overflows, whatever the units:
  // w = (eta - c) / m, and eta in the unit frame is q = w (m / s).
  double m = 0.0;
  for (int k = 0; k < D; ++k) m = std::max({m, std::abs(eta[k]), std::abs(centre_[k])});
  const Vec w = m > 0.0 ? eta / m - centre_ / m : Vec(0.0);
  const double ratio = m / scale_, wLength = glm::length(w);
  const bool support = wLength > 0.0 && wLength * ratio > kSupportDiameters;  // inf compares fine
  const Vec q = support ? Vec(0.0) : w * ratio;
  const Vec u = support ? w / wLength : Vec(0.0);
  // key: the distance (near), or minus the face's support toward eta (far); smaller is nearer.
  auto key = [&](int face) {
    if (!support) return pointFaceDistance(unit_, face, q);
    double reach = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < D; ++k)
      reach = std::max(reach, glm::dot(u, unit_.vertices[unit_.faces[face][k]]));
    return -reach;
  };
  int best = exits_.front().face;
  double bestKey = key(best);
  for (const auto& e : exits_) {  // exits_ keeps the listed order; ties go to the lowest index
    const double d = key(e.face);
    if (d < bestKey || (d == bestKey && e.face < best)) {
      bestKey = d;
      best = e.face;
    }
  }
  return best;
}

template <int D>
bool ExitFaceExtension<D>::evaluate(const Vec& eta, double* coeffs, double* grads) const {
  const bool onCage = base_->evaluate(eta, coeffs, grads);
  if (exits_.empty()) return onCage;
  const std::size_t nv = rest_.numVertices();
  double winding = 0.0;
  for (std::size_t i = 0; i < nv; ++i) winding += coeffs[i];
  const double weight = onCage ? 0.5 : (winding < 0.5 ? 1.0 : 0.0);
  if (weight == 0.0) return onCage;
  const int l = nearestExitFace(eta);
  const auto& exit =
      *std::find_if(exits_.begin(), exits_.end(), [&](const ExitFace& e) { return e.face == l; });
  const auto& f = rest_.faces[l];
  const Vec ab = exit.inverse * (eta - rest_.vertices[f[0]]);  // (alpha_1.., beta)
  double alpha0 = 1.0;
  for (int k = 1; k < D; ++k) {
    coeffs[f[k]] += weight * ab[k - 1];
    alpha0 -= ab[k - 1];
  }
  coeffs[f[0]] += weight * alpha0;
  coeffs[nv + l] += weight * ab[D - 1];
  if (grads) {
    // d(ab)/d eta = inverse: row r of the inverse is the gradient of component r.
    for (int k = 0; k < D; ++k) {  // derivative direction
      double sumAlpha = 0.0;
      for (int r = 1; r < D; ++r) {
        const double g = exit.inverse[k][r - 1];  // glm: [column][row]
        grads[f[r] * D + k] += weight * g;
        sumAlpha += g;
      }
      grads[f[0] * D + k] -= weight * sumAlpha;
      grads[(nv + l) * D + k] += weight * exit.inverse[k][D - 1];
    }
  }
  return onCage;
}

template class ExitFaceExtension<2>;
template class ExitFaceExtension<3>;

}  // namespace gc
