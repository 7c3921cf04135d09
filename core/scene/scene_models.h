// The models a scene names: meshes (OBJ with per-vertex colours and texture coordinates, glTF),
// pictures (.png, .jpg) and checkerboards ("checkerboard:NxM"), pictures made into textured grids.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/image.h"
#include "core/scene/scene.h"

namespace gc {

/// Whether a model field is a procedural checkerboard ("checkerboard:NxM").
bool isCheckerboardSpec(const std::string& spec);
/// Whether a path names a picture (.png, .jpg, .jpeg; any case).
bool isPictureFile(const std::string& path);

/// The model a scene field names: "checkerboard:NxM", a .png/.jpg/.jpeg picture (both made into
/// a textured grid by makeImageModel), or an .obj/.gltf/.glb mesh (OBJ per-vertex colours
/// `v x y z r g b` and `vt` texture coordinates are kept). Throws IoError / InvalidInput.
SceneModel loadSceneModel(const std::string& pathOrProcedural, std::vector<std::string>& warnings);

/// A picture as a 2D model: the image spans x in [0, width], y in [0, height] pixels, y up, the
/// first row at y = height, placed in the world by `placement` (world = placement(pixel); the
/// identity: one world unit per pixel); a grid of triangles (cells of about 1/64 of the larger
/// side, at most 256 x 256 cells) with texture coordinates into `image` (those of the pixels,
/// whatever the placement). Cells whose pixels are all fully transparent (alpha 0) are left out,
/// with the vertices only they use (a fully transparent image keeps all); vertices are numbered
/// row by row from the bottom, left to right. The model keeps `placement`.
SceneModel makeImageModel(std::shared_ptr<const Image> image, const Similarity2& placement = {});

/// A checkerboard picture of squaresX x squaresY squares (each 1 to 256), opaque, the bottom-left
/// square dark; squares of 32 pixels (fewer when the image would exceed 4096 pixels a side).
Image makeCheckerboardImage(int squaresX, int squaresY);

/// Whether `model` is its texture's picture grid at its placement, as makeImageModel makes it.
bool isImageGrid(const SceneModel& model);
/// The same against that grid, made already (makeImageModel(model.texture, model.placement)).
bool isImageGrid(const SceneModel& model, const SceneModel& grid);
/// Whether `model` is a picture: its grid, or the grid clipped to a cage (not a textured mesh).
bool isPictureModel(const SceneModel& model);

}  // namespace gc
