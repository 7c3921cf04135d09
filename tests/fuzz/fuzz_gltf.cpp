// Fuzz target: glTF JSON or GLB bytes through parseGltf, the cage in the asset, and the asset
// written back (GLB and JSON) and read again with the same points.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/cage_io.h"
#include "core/io/gltf_io.h"
#include "fuzz_support.h"
#include "support/temp_folder.h"

using namespace gc;

namespace {

/// The folder external buffers and images resolve in: b.bin, 36 bytes (three float vec3s).
const std::string& assetFolder() {
  static const gc::test::TempFolder folder("fuzz_gltf");
  static const std::string dir = [] {
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    writeFileAtomically(folder.path.string() + "/b.bin",
                        std::string_view(reinterpret_cast<const char*>(xyz), sizeof xyz));
    return folder.path.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::asText(data, size);
  // Only files in the folder: no URI that leaves it ("..", or hidden as %2E or \u002E).
  if (bytes.find("..") != std::string_view::npos || bytes.find('%') != std::string_view::npos ||
      bytes.find("\\u") != std::string_view::npos)
    return 0;
  GltfMesh mesh;
  if (!fuzz::acceptsInput([&] { mesh = parseGltf(bytes, "fuzz.gltf", assetFolder()); })) return 0;
  FUZZ_CHECK(!mesh.points.empty());
  for (const auto& t : mesh.triangles)
    for (int v : t) FUZZ_CHECK(v >= 0 && std::size_t(v) < mesh.points.size());

  fuzz::acceptsInput([&] {
    const CageFile cage = cageFromGltf(mesh);
    for (const auto& t : cage.triangles)
      for (int v : t) FUZZ_CHECK(v >= 0 && std::size_t(v) < cage.vertices.size());
  });

  // Written back (points unchanged), the asset reads again with as many points.
  for (bool binary : {true, false}) {
    std::string encoded;
    if (!fuzz::acceptsInput([&] { encoded = encodeGltf(*mesh.document, mesh.points, binary); }))
      continue;
    GltfMesh again;
    FUZZ_CHECK(fuzz::acceptsInput([&] { again = parseGltf(encoded, "again.glb", assetFolder()); }));
    FUZZ_CHECK(again.points.size() == mesh.points.size());
    FUZZ_CHECK(again.triangles.size() == mesh.triangles.size());
  }
  return 0;
}
