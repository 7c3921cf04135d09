// TEMPORARY stand-in for core/harmonic/interior_mesh_3d.cpp (the 3D mesher, written on another
// branch): delete this file when that one is merged.
#include "core/harmonic/interior_mesh.h"
#include "core/util/errors.h"

namespace gc {

SimplexMesh<3> meshCageInterior(const Cage3&, const InteriorMeshOptions&) {
  throw InvalidInput("harmonic coordinates in 3D need the 3D interior mesher, not built yet");
}

}  // namespace gc
