// Graded element sizes for the 2D interior mesh.
#include "core/harmonic/mesh_size_field_2d.h"

#include <algorithm>
#include <cmath>

namespace gc {

MeshSizeField2::MeshSizeField2(const Cage2& cage, double relativeSize)
    : vertices_(cage.vertices), hMin_(cage.numVertices(), 0.0) {
  const double diameter = cageDiameter(cage);
  hMax_ = relativeSize * diameter;
  grading_ = std::clamp(kDefaultGrading * std::sqrt(relativeSize / kDefaultSize), kLeastGrading,
                        kMostGrading);
  // The interior angle at each vertex: the caged domain lies left of every edge (outer loops
  // counter-clockwise, holes clockwise), so a right turn from the incoming to the outgoing edge
  // is a reentrant corner.
  std::vector<int> incoming(cage.numVertices(), -1), outgoing(cage.numVertices(), -1);
  for (std::size_t j = 0; j < cage.numFaces(); ++j) {
    outgoing[std::size_t(cage.faces[j][0])] = int(j);
    incoming[std::size_t(cage.faces[j][1])] = int(j);
  }
  const double kPi = 3.14159265358979323846;
  for (std::size_t i = 0; i < cage.numVertices(); ++i) {
    double alpha = kPi;  // the interior angle
    if (incoming[i] >= 0 && outgoing[i] >= 0) {
      const auto& in = cage.faces[std::size_t(incoming[i])];
      const auto& out = cage.faces[std::size_t(outgoing[i])];
      const glm::dvec2 a = cage.vertices[i] - cage.vertices[std::size_t(in[0])];
      const glm::dvec2 b = cage.vertices[std::size_t(out[1])] - cage.vertices[i];
      alpha = kPi - std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    }
    const double lambda = std::min(1.0, kPi / std::max(alpha, 1e-3));
    hMin_[i] = std::min(
        hMax_, diameter * std::max(std::pow(relativeSize, 2.0 / lambda), kSmallestRelativeSize));
  }

  glm::dvec2 hi(0.0);
  if (!vertices_.empty()) lo_ = hi = vertices_[0];
  for (const auto& v : vertices_) {
    lo_ = glm::min(lo_, v);
    hi = glm::max(hi, v);
  }
  // Beyond this distance no vertex brings h under hMax.
  const double reach = std::max(hMax_ / grading_, 1e-300);
  const glm::dvec2 extent = hi - lo_;
  cell_ = std::max({reach, extent.x / 256.0, extent.y / 256.0});
  reach_ = int(std::ceil(reach / cell_));
  nx_ = std::max(1, int(std::floor(extent.x / cell_)) + 1);
  ny_ = std::max(1, int(std::floor(extent.y / cell_)) + 1);
  start_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
  auto cellOf = [&](const glm::dvec2& v) {
    const int x = std::clamp(int((v.x - lo_.x) / cell_), 0, nx_ - 1);
    const int y = std::clamp(int((v.y - lo_.y) / cell_), 0, ny_ - 1);
    return std::size_t(y) * std::size_t(nx_) + std::size_t(x);
  };
  for (const auto& v : vertices_) ++start_[cellOf(v) + 1];
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(vertices_.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    items_[std::size_t(fill[cellOf(vertices_[i])]++)] = int(i);
}

double MeshSizeField2::size(const glm::dvec2& x) const {
  double h = hMax_;
  const int cx = int(std::floor((x.x - lo_.x) / cell_)),
            cy = int(std::floor((x.y - lo_.y) / cell_));
  for (int y = std::max(cy - reach_, 0); y <= std::min(cy + reach_, ny_ - 1); ++y)
    for (int gx = std::max(cx - reach_, 0); gx <= std::min(cx + reach_, nx_ - 1); ++gx) {
      const std::size_t c = std::size_t(y) * std::size_t(nx_) + std::size_t(gx);
      for (int k = start_[c]; k < start_[c + 1]; ++k) {
        const std::size_t i = std::size_t(items_[std::size_t(k)]);
        h = std::min(h, hMin_[i] + grading_ * glm::length(x - vertices_[i]));
      }
    }
  return h;
}

}  // namespace gc
