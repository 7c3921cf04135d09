// Frame-time benchmark of `greencage bench --render`: CPU deformation + upload + draw against GPU
// deformation + draw, on whatever GL the headless context offers.
#pragma once

#include <string>

#include "core/geometry/cage.h"

namespace gc {

/// Times frames of `mesh` (its vertices are the model, bound to `cage`, deformed by `deformed`)
/// at width x height; prints `prefix`frame_cpu_seconds / frame_gpu_seconds medians over `runs`.
void benchFrames(const std::string& prefix, const Cage3& cage, const Cage3& deformed,
                 const Cage3& mesh, const std::string& method, int runs, int threads);

/// Prints `renderer: ...` for the headless context (opens one).
void printRendererLine();

/// The benchmarks' headless context, made current (opened on first use); returns its renderer
/// string (GL_RENDERER, GL_VERSION).
const std::string& benchGlRenderer();

}  // namespace gc
