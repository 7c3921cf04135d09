// Fuzz target: scene JSON through parseScene, the parts it names taken from a folder of small
// fixed files (models, pictures, 2D and 3D cages and poses) written once per process.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/cage_io.h"
#include "core/io/gltf_io.h"
#include "core/io/image.h"
#include "core/io/obj_io.h"
#include "core/scene/scene_file.h"
#include "fuzz_support.h"
#include "support/temp_folder.h"

using namespace gc;

namespace {

/// The folder the fuzzed scenes name their parts in: m.obj (3D mesh), f.obj (flat mesh with `vt`),
/// g.gltf, p.png (picture), c.cage2 / d.cage2 (2D rest / deformed cage), c.obj / d.obj (3D).
const std::string& partsFolder() {
  static const gc::test::TempFolder folder("fuzz_scene");
  static const std::string dir = [] {
    const std::string d = folder.path.string();
    auto write = [&](const char* name, const std::string& bytes) {
      writeFileAtomically(d + "/" + name, bytes);
    };
    const std::vector<glm::dvec3> tetra = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<std::array<int, 3>> tetraFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    write("m.obj", encodePlainObj(tetra, tetraFaces));
    write("f.obj",
          "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
          "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    write("g.gltf", encodePlainGltf(tetra, tetraFaces, {}, false));
    Image picture(3, 2);
    for (std::size_t i = 0; i < picture.rgba.size(); ++i) picture.rgba[i] = std::uint8_t(40 * i);
    write("p.png", encodePng(picture));
    write("c.cage2", "-1 -1\n3 -1\n3 3\n-1 3\n");
    write("d.cage2", "-1 -1\n4 -1\n3 4\n-1 3\n");
    const std::vector<glm::dvec3> big = {{-1, -1, -1}, {3, -1, -1}, {-1, 3, -1}, {-1, -1, 3}};
    write("c.obj", encodePlainObj(big, tetraFaces));
    write("d.obj",
          encodePlainObj({{-1, -1, -1}, {4, -1, -1}, {-1, 3, -1}, {-1, -1, 3}}, tetraFaces));
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  // Only parts in the folder: no path out of it (a scene could name /dev/zero or any file).
  if (text.find_first_of("/\\") != std::string_view::npos) return 0;
  Scene scene;
  if (!fuzz::acceptsInput([&] { scene = parseScene(text, "fuzz.json", partsFolder()); })) return 0;
  FUZZ_CHECK(scene.dim == 2 || scene.dim == 3);
  const std::size_t numFaces =
      scene.dim == 2 ? scene.restCage2.numFaces() : scene.restCage3.numFaces();
  FUZZ_CHECK(numFaces > 0);
  for (int f : scene.exitFaces) FUZZ_CHECK(f >= 0 && std::size_t(f) < numFaces);
  if (scene.dim == 2) {
    FUZZ_CHECK(scene.deformedCage2.faces == scene.restCage2.faces);
  } else {
    FUZZ_CHECK(scene.deformedCage3.faces == scene.restCage3.faces);
  }
  for (const auto& t : scene.model.triangles)
    for (int v : t) FUZZ_CHECK(v >= 0 && std::size_t(v) < scene.model.positions.size());
  return 0;
}
