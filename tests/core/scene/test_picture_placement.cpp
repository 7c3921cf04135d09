// A scene's picture placed anew: its model made again at the placement and clipped to the rest
// cage; placed back, the model is the one it had; meshes and bad placements are left alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

#include "core/scene/picture_cage_fit.h"
#include "core/scene/picture_clip.h"
#include "core/scene/picture_placement.h"
#include "core/scene/scene_models.h"
#include "core/util/errors.h"
#include "support/model_area.h"

using namespace gc;

namespace {

/// A 2D scene: an opaque 160 x 80 picture and a square cage of side 0.4 around (-1, -2) (other
/// units, off the picture's pixels), the whole picture kept where the cage misses it.
Scene pictureScene() {
  Image im;
  im.width = 160;
  im.height = 80;
  im.rgba.assign(std::size_t(160) * 80 * 4, 255);
  Scene s;
  s.dim = 2;
  s.model = makeImageModel(std::make_shared<const Image>(std::move(im)));
  s.restCage2.vertices = {{-1.2, -2.2}, {-0.8, -2.2}, {-0.8, -1.8}, {-1.2, -1.8}};
  s.restCage2.faces = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  s.deformedCage2 = s.restCage2;
  applyPictureClip(s);
  return s;
}

}  // namespace

TEST_CASE("a picture placed under its cage is made again there and clipped to the cage",
          "[scene][placement]") {
  Scene s = pictureScene();
  REQUIRE_FALSE(s.model.clippedToCage);  // the cage misses the picture in pixels
  const SceneModel whole = s.model;
  const Similarity2 placement = fitPictureToCage(s.restCage2, 160, 80);
  std::string warning;
  REQUIRE(placePicture(s, placement, &warning));
  CHECK(warning.empty());
  CHECK(s.model.placement == placement);
  CHECK(s.model.clippedToCage);
  CHECK(s.model.texture == whole.texture);
  // The cage lies inside the placed picture (its height is 95% of the picture's): the model is
  // the cage's square.
  CHECK(test::modelArea(s.model) == Approx(0.4 * 0.4).epsilon(1e-12));
  for (const auto& p : s.model.positions) {
    CHECK(p.x >= -1.2 - 1e-12);
    CHECK(p.x <= -0.8 + 1e-12);
    CHECK(p.y >= -2.2 - 1e-12);
    CHECK(p.y <= -1.8 + 1e-12);
  }
  CHECK_FALSE(placePicture(s, placement));  // there already

  // Kept whole on request: the whole picture, placed.
  Scene kept = pictureScene();
  kept.clipPicture = false;
  REQUIRE(placePicture(kept, placement));
  CHECK_FALSE(kept.model.clippedToCage);
  CHECK(isImageGrid(kept.model));
  CHECK(test::modelArea(kept.model) == Approx(160.0 * 80.0 * placement.scale * placement.scale));

  // Placed back at the identity: the model it had, bit for bit.
  REQUIRE(placePicture(s, Similarity2{}, &warning));
  CHECK(s.model.placement.isIdentity());
  CHECK(s.model.positions == whole.positions);
  CHECK(s.model.triangles == whole.triangles);
  CHECK(s.model.texcoords == whole.texcoords);
  CHECK(warning.find("does not overlap the picture") != std::string::npos);
  CHECK(warning.find("Fit picture to cage") != std::string::npos);
}

TEST_CASE("only pictures are placed, and only by a positive finite scale", "[scene][placement]") {
  Scene mesh;
  mesh.dim = 2;
  mesh.model.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.model.triangles = {{0, 1, 2}};
  CHECK_FALSE(placePicture(mesh, Similarity2{2.0, {1.0, 1.0}}));
  CHECK(mesh.model.positions[1] == glm::dvec3(1, 0, 0));

  Scene s = pictureScene();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Similarity2& bad :
       {Similarity2{0.0, {0.0, 0.0}}, Similarity2{-1.0, {0.0, 0.0}}, Similarity2{inf, {0.0, 0.0}},
        Similarity2{1.0, {std::nan(""), 0.0}}}) {
    CHECK_FALSE(isValidPlacement(bad));
    CHECK_THROWS_AS(placePicture(s, bad), InvalidInput);
  }
  CHECK(s.model.placement.isIdentity());
}
