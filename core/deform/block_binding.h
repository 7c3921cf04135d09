// Binding in blocks: a deformer bound to a few thousand points at a time, so that a job's
// coordinate storage stays bounded whatever its point count.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/deform/cage_deformer.h"

namespace gc {

/// The largest block autoBlockPoints() chooses: 32K points.
constexpr std::size_t kMaxBlockPoints = 32768;

/// The storage one block may take when autoBlockPoints() chooses its size: 64 MiB.
constexpr double kBlockStorageBytes = 64.0 * 1024 * 1024;

/// The command line's block size for a cage of `coefficients` coefficients per point: as many
/// whole 256-point tiles as fit kBlockStorageBytes of coordinates (and gradients), at least one
/// tile, at most kMaxBlockPoints.
std::size_t autoBlockPoints(std::size_t coefficients, int dim, bool gradients);

/// `blockPoints` rounded up to whole 256-point coordinate tiles (at least one tile). Blocks on
/// tile boundaries are evaluated and combined exactly as in one bind of every point, so blocked
/// results are bit-identical to unblocked ones.
std::size_t roundBlockPoints(std::size_t blockPoints);

/// Binds `points` to `rest` block by block (roundBlockPoints(blockPoints) points each, the last
/// one shorter) with `options`, and after each block's bind calls visit(begin, count): `deformer`
/// is then bound to points [begin, begin + count) (deform(), jacobians() and coordinateRow() give
/// that block's results).
template <int D>
void bindInBlocks(CageDeformer<D>& deformer, const Cage<D>& rest,
                  const std::vector<typename Cage<D>::Vec>& points, const BindOptions& options,
                  std::size_t blockPoints,
                  const std::function<void(std::size_t begin, std::size_t count)>& visit);

/// The bytes a deformer bound to `points` points holds: `coefficients` doubles per point for the
/// coordinates, D times that for gradients (tiles padded), plus the binding's scratch.
double boundBytes(std::size_t points, std::size_t coefficients, int dim, bool gradients);

}  // namespace gc
