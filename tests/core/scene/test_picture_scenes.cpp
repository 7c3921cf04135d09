// A picture with its own cage: the scene's model is the picture clipped to the cage (or the whole
// picture when the scene says so), saved as the picture and clipped again when read; a cage in
// other units or with y pointing down is named in a warning.
#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>

#include "core/io/atomic_file.h"
#include "core/io/image.h"
#include "core/scene/picture_cage_fit.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_from_files.h"
#include "support/model_area.h"
#include "support/temp_folder.h"

using namespace gc;
using gc::test::modelArea;
using gc::test::TempFolder;

namespace {

/// A 100 x 100 picture: white, with a black L (rows 10..89 of column band 10..39, and the bottom
/// band rows 60..89 from column 10 to 89), as rows pointing down.
Image lPicture() {
  Image im;
  im.width = im.height = 100;
  im.rgba.assign(100 * 100 * 4, 255);
  for (int y = 10; y < 90; ++y)
    for (int x = 10; x < 90; ++x)
      if (x < 40 || y >= 60)
        for (int k = 0; k < 3; ++k) im.pixel(x, y)[k] = 0;
  return im;
}

}  // namespace

TEST_CASE("a picture scene's model is the picture inside its cage", "[scene][clip]") {
  TempFolder dir("picture");
  writePngFile(dir.file("p.png"), lPicture());
  // The L in world coordinates (y up): the upright over x 10..40, y 10..90; the foot y 10..40.
  dir.write("l.cage2", "10 10\n90 10\n90 40\n40 40\n40 90\n10 90\n");
  const std::string json = R"({"version": 1, "dim": 2, "model": "p.png", "cage": "l.cage2"})";
  const Scene clipped = loadScene(dir.write("s.json", json));
  CHECK(clipped.clipPicture);
  CHECK(clipped.model.clippedToCage);
  CHECK(modelArea(clipped.model) == Approx(80.0 * 30 + 50.0 * 30));
  CHECK(clipped.warnings.empty());

  // Kept whole on request.
  const Scene whole = loadScene(dir.write(
      "w.json", R"({"version": 1, "dim": 2, "model": "p.png", "cage": "l.cage2", "clip_picture": false})"));
  CHECK_FALSE(whole.model.clippedToCage);
  CHECK(modelArea(whole.model) == Approx(100.0 * 100));

  // Saved, the picture is referred to as a picture and the scene clips it again when read.
  std::filesystem::create_directories(dir.file("saved"));
  saveScene(clipped, dir.file("saved/s.json"));
  const std::string text = readFileBytes(dir.file("saved/s.json"));
  CHECK(text.find("\"clip_picture\": true") != std::string::npos);
  CHECK(text.find("\"../p.png\"") != std::string::npos);  // the picture itself, not a mesh
  CHECK(text.find("-model.obj") == std::string::npos);
  const Scene back = loadScene(dir.file("saved/s.json"));
  CHECK(back.model.clippedToCage);
  CHECK(back.model.positions == clipped.model.positions);
  CHECK(back.model.triangles == clipped.model.triangles);
}

TEST_CASE("a picture opened with a cage in picture rows or other units says so", "[scene][clip]") {
  TempFolder dir("picture");
  const Image picture = lPicture();
  writePngFile(dir.file("p.png"), picture);
  // The L's cage written with y pointing down (picture rows): it covers the white instead.
  dir.write("rows.cage2", "10 90\n90 90\n90 60\n40 60\n40 10\n10 10\n");
  const Scene rows = sceneFromFiles({dir.file("p.png"), dir.file("rows.cage2")});
  bool mirrored = false;
  for (const auto& w : rows.warnings) mirrored = mirrored || w.find("mirrored top to bottom") != std::string::npos;
  CHECK(mirrored);
  CHECK(rows.model.clippedToCage);

  // A cage in units of about 1: mostly off the picture; fitted, it covers the picture's middle.
  dir.write("unit.cage2", "-0.5 -0.5\n0.5 -0.5\n0.5 0.5\n-0.5 0.5\n");
  const Scene unit = sceneFromFiles({dir.file("p.png"), dir.file("unit.cage2")});
  bool outside = false;
  for (const auto& w : unit.warnings) outside = outside || w.find("mostly outside the picture") != std::string::npos;
  CHECK(outside);
  const Similarity2 s = fitCageToPicture(unit.restCage2, 100, 100);
  CHECK(s.scale == Approx(95.0));
  CHECK(s.apply({-0.5, -0.5}).x == Approx(2.5));
  CHECK(s.apply({0.5, 0.5}).y == Approx(97.5));

  // The cage that fits gives no advice.
  dir.write("fits.cage2", "10 10\n90 10\n90 40\n40 40\n40 90\n10 90\n");
  CHECK(pictureCageAdvice(picture, sceneFromFiles({dir.file("p.png"), dir.file("fits.cage2")}).restCage2)
            .empty());
}
