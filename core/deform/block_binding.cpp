// Block-by-block binding over the whole point set.
#include "core/deform/block_binding.h"

#include <algorithm>
#include <cmath>

namespace gc {

std::size_t roundBlockPoints(std::size_t blockPoints) {
  constexpr std::size_t kTile = CoordinateMatrix<double>::kTile;
  return std::max<std::size_t>(1, (blockPoints + kTile - 1) / kTile) * kTile;
}

std::size_t autoBlockPoints(std::size_t coefficients, int dim, bool gradients) {
  const double perPoint = static_cast<double>(std::max<std::size_t>(coefficients, 1)) * 8.0 *
                          (gradients ? 1.0 + dim : 1.0);
  const double fit = std::floor(kBlockStorageBytes / perPoint / 256.0) * 256.0;
  return static_cast<std::size_t>(std::clamp(fit, 256.0, static_cast<double>(kMaxBlockPoints)));
}

template <int D>
void bindInBlocks(CageDeformer<D>& deformer, const Cage<D>& rest,
                  const std::vector<typename Cage<D>::Vec>& points, const BindOptions& options,
                  std::size_t blockPoints,
                  const std::function<void(std::size_t begin, std::size_t count)>& visit) {
  const std::size_t block = roundBlockPoints(blockPoints);
  if (points.empty()) deformer.bind(rest, points, options);  // its error for no points
  std::vector<typename Cage<D>::Vec> part;
  for (std::size_t begin = 0; begin < points.size(); begin += block) {
    const std::size_t count = std::min(block, points.size() - begin);
    part.assign(points.begin() + static_cast<std::ptrdiff_t>(begin),
                points.begin() + static_cast<std::ptrdiff_t>(begin + count));
    deformer.bind(rest, part, options);
    visit(begin, count);
  }
}

double boundBytes(std::size_t points, std::size_t coefficients, int dim, bool gradients) {
  constexpr double kTile = 256;
  const double rows = std::ceil(static_cast<double>(points) / kTile) * kTile;
  const double coordinates = rows * static_cast<double>(coefficients) * 8.0;
  // bind() builds the new storage before it drops the old one: count both.
  return 2.0 * coordinates * (gradients ? 1.0 + dim : 1.0);
}

template void bindInBlocks<2>(CageDeformer<2>&, const Cage2&, const std::vector<glm::dvec2>&,
                              const BindOptions&, std::size_t,
                              const std::function<void(std::size_t, std::size_t)>&);
template void bindInBlocks<3>(CageDeformer<3>&, const Cage3&, const std::vector<glm::dvec3>&,
                              const BindOptions&, std::size_t,
                              const std::function<void(std::size_t, std::size_t)>&);

}  // namespace gc
