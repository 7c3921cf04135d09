// The size field of the 2D interior mesh: element sizes graded toward the cage vertices, most
// toward reentrant corners, where the harmonic coordinates are least smooth.
#pragma once

#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// h(x) = min(hMax, min_i (hMin_i + g |x - v_i|)) with hMax = s L (s = relativeSize, L the
/// diameter) and the grading g = kDefaultGrading sqrt(s / kDefaultSize), clamped to
/// [kLeastGrading, kMostGrading]. (Where the graded zone meets hMax, at about hMax / g from a
/// vertex, P1 errs by about g^2 whatever hMax is: g falling with s lets the error keep falling,
/// with the graded cells growing like 1 / s rather than the 1 / s^2 of the rest.) Near vertex i,
/// of interior angle alpha_i, the coordinates behave like r^lambda_i with lambda_i = min(1, pi /
/// alpha_i) (the hat data's kink gives 1, a reentrant corner pi / alpha_i < 1), so P1 interpolation
/// errs by about (hMin_i / L)^lambda_i in the element at the vertex; hMin_i = L s^(2 / lambda_i)
/// makes that the s^2 of the elements away from the vertices (never under kSmallestRelativeSize L).
class MeshSizeField2 {
 public:
  static constexpr double kDefaultSize = 0.02, kDefaultGrading = 0.2;
  static constexpr double kLeastGrading = 0.05, kMostGrading = 0.3;
  static constexpr double kSmallestRelativeSize = 1e-7;

  MeshSizeField2(const Cage2& cage, double relativeSize);

  /// The target longest edge of a triangle at x.
  double size(const glm::dvec2& x) const;
  double maxSize() const { return hMax_; }
  /// hMin_i of vertex i.
  double cornerSize(std::size_t i) const { return hMin_[i]; }

 private:
  std::vector<glm::dvec2> vertices_;
  std::vector<double> hMin_;
  double hMax_ = 0.0, grading_ = kDefaultGrading;
  // A uniform grid over the vertices: cells of size cell_, searched `reach_` cells around x.
  glm::dvec2 lo_{0.0};
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1, reach_ = 1;
  std::vector<int> start_,
      items_;  ///< CSR: the vertices of grid cell c are items_[start_[c]..start_[c+1])
};

}  // namespace gc
