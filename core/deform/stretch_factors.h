// Green Coordinates' per-face stretch factors s_j (paper eq. 13 in 2D, eq. 14 in 3D) and blend.
#pragma once

#include <vector>

#include "core/geometry/cage.h"

namespace gc {

/// s_j of face j: 2D |t'_j| / |t_j| (eq. 13); 3D eq. 14,
/// sqrt(|u'|^2|v|^2 - 2(u'.v')(u.v) + |v'|^2|u|^2) / (sqrt(8) area(t_j)) with the REST area,
/// where u, v (u', v') are the rest (deformed) edge vectors from the face's first vertex.
double stretchFactor(const Cage2& rest, const Cage2& deformed, std::size_t j);
double stretchFactor(const Cage3& rest, const Cage3& deformed, std::size_t j);

/// Blended factors for every face: t * s_j + (1 - t) (paper figure 7); t in [0, 1].
template <int D>
std::vector<double> blendedStretchFactors(const Cage<D>& rest, const Cage<D>& deformed, double t);

}  // namespace gc
