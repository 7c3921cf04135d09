// Scene models: meshes, pictures and checkerboards.
#include "core/scene/scene_models.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "core/io/bounded_read.h"
#include "core/io/gltf_io.h"
#include "core/io/obj_io.h"
#include "core/util/errors.h"
#include "core/util/file_extension.h"

namespace gc {

namespace {

constexpr const char* kCheckerboardPrefix = "checkerboard:";

/// "checkerboard:NxM" -> (N, M); InvalidInput otherwise.
std::pair<int, int> parseCheckerboardSpec(const std::string& spec) {
  const std::string body = spec.substr(std::string(kCheckerboardPrefix).size());
  const std::size_t x = body.find_first_of("xX");
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 4 || !std::all_of(s.begin(), s.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c));
        }))
      return -1;
    return std::stoi(s);
  };
  const int n = x == std::string::npos ? -1 : number(body.substr(0, x));
  const int m = x == std::string::npos ? -1 : number(body.substr(x + 1));
  if (n < 1 || n > 256 || m < 1 || m > 256)
    throw InvalidInput("'" + spec +
                       "': expected checkerboard:NxM with N and M from 1 to 256 squares");
  return {n, m};
}

// ---------------------------------------------------------------------------------------------
// OBJ models: per-vertex colours (`v x y z r g b`) and texture coordinates, which ObjModel only
// counts, are read from the kept file text.

/// The numbers of each `v` and `vt` statement of an OBJ text (comments removed).
void scanObjVertexData(const std::string& text, std::vector<std::vector<double>>& v,
                       std::vector<glm::dvec2>& vt) {
  std::size_t pos = 0;
  std::vector<double> numbers;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] != 'v') continue;
    const bool isVt = a + 1 < line.size() && line[a + 1] == 't';
    const std::size_t afterKey = a + (isVt ? 2 : 1);
    if (afterKey < line.size() && !std::isspace(static_cast<unsigned char>(line[afterKey])))
      continue;
    numbers.clear();
    const char* p = line.c_str() + afterKey;
    for (;;) {
      char* next = nullptr;
      const double value = std::strtod(p, &next);
      if (next == p) break;
      numbers.push_back(value);
      p = next;
    }
    if (isVt) {
      vt.emplace_back(numbers.empty() ? 0.0 : numbers[0], numbers.size() > 1 ? numbers[1] : 0.0);
    } else {
      v.push_back(numbers);
    }
  }
}

SceneModel loadObjModel(const std::string& path, std::vector<std::string>& warnings) {
  ObjModel obj = readObjFile(path);
  SceneModel model;
  model.positions = obj.positions;
  model.triangles = triangulateObjFaces(obj);
  std::vector<std::vector<double>> v;
  std::vector<glm::dvec2> vt;
  scanObjVertexData(obj.text, v, vt);
  if (v.size() == obj.positions.size()) {
    std::size_t coloured = 0;
    for (const auto& numbers : v) coloured += numbers.size() == 6 ? 1 : 0;
    if (coloured == v.size()) {
      model.colours.reserve(v.size());
      for (const auto& n : v) model.colours.emplace_back(float(n[3]), float(n[4]), float(n[5]));
    } else if (coloured > 0) {
      warnings.push_back(path + ": only " + std::to_string(coloured) + " of " +
                         std::to_string(v.size()) + " vertices have colours; colours ignored");
    }
  }
  // Per-vertex texture coordinates from the face corners (OBJ's v runs up; ours down the image).
  if (!obj.cornerVt.empty() && vt.size() == obj.numTexcoords) {
    const bool everyCorner =
        std::all_of(obj.cornerVt.begin(), obj.cornerVt.end(), [](int t) { return t >= 0; });
    if (everyCorner) {
      std::vector<int> vtOf(obj.positions.size(), -1);
      bool seams = false;
      for (std::size_t c = 0; c < obj.cornerV.size(); ++c) {
        int& assigned = vtOf[obj.cornerV[c]];
        if (assigned < 0) {
          assigned = obj.cornerVt[c];
        } else if (assigned != obj.cornerVt[c] && vt[assigned] != vt[obj.cornerVt[c]]) {
          seams = true;
        }
      }
      if (seams)
        warnings.push_back(path +
                           ": texture seams (a vertex with several `vt`) are not kept; "
                           "each vertex takes its first");
      model.texcoords.reserve(obj.positions.size());
      for (int t : vtOf)
        model.texcoords.emplace_back(t < 0 ? glm::vec2(0.0f)
                                           : glm::vec2(float(vt[t].x), float(1.0 - vt[t].y)));
    } else {
      warnings.push_back(path + ": some faces have no `vt`; texture coordinates ignored");
    }
  }
  return model;
}

}  // namespace

bool isCheckerboardSpec(const std::string& spec) {
  return spec.rfind(kCheckerboardPrefix, 0) == 0;
}

bool isPictureFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

// -------------------------------------------------------------------------------------------------

Image makeCheckerboardImage(int squaresX, int squaresY) {
  if (squaresX < 1 || squaresX > 256 || squaresY < 1 || squaresY > 256)
    throw InvalidInput("checkerboard: " + std::to_string(squaresX) + "x" +
                       std::to_string(squaresY) + " squares (each count must be from 1 to 256)");
  const int side = std::max(1, std::min(32, 4096 / std::max(squaresX, squaresY)));
  Image image(squaresX * side, squaresY * side);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int column = x / side, rowFromBottom = (image.height - 1 - y) / side;
      const std::uint8_t v = (column + rowFromBottom) % 2 == 0 ? 30 : 235;
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  return image;
}

SceneModel makeImageModel(std::shared_ptr<const Image> image, const Similarity2& placement) {
  if (!image || image->width <= 0 || image->height <= 0 ||
      image->rgba.size() != std::size_t(image->width) * image->height * 4)
    throw InvalidInput("an empty or malformed image cannot be a model");
  const Image& im = *image;
  const int w = im.width, h = im.height;
  const double cell = std::max(w, h) / 64.0;
  const int nx = std::clamp(static_cast<int>(std::lround(w / cell)), 1, 256);
  const int ny = std::clamp(static_cast<int>(std::lround(h / cell)), 1, 256);

  // Which cells hold a visible pixel.
  std::vector<char> keep(std::size_t(nx) * ny, 1);
  bool transparent = false;
  for (std::size_t i = 3; i < im.rgba.size() && !transparent; i += 4) transparent = im.rgba[i] == 0;
  if (transparent) {
    std::size_t kept = 0;
    for (int j = 0; j < ny; ++j) {
      // World y in [j h / ny, (j + 1) h / ny] is rows [h - (j + 1) h / ny, h - j h / ny) from the
      // top.
      const int r0 = std::max(0, static_cast<int>(std::floor(h - double(j + 1) * h / ny)));
      const int r1 = std::min(h, static_cast<int>(std::ceil(h - double(j) * h / ny)));
      for (int i = 0; i < nx; ++i) {
        const int c0 = std::max(0, static_cast<int>(std::floor(double(i) * w / nx)));
        const int c1 = std::min(w, static_cast<int>(std::ceil(double(i + 1) * w / nx)));
        bool visible = false;
        for (int r = r0; r < r1 && !visible; ++r)
          for (int c = c0; c < c1 && !visible; ++c) visible = im.pixel(c, r)[3] != 0;
        keep[std::size_t(j) * nx + i] = visible;
        kept += visible ? 1 : 0;
      }
    }
    if (kept == 0) std::fill(keep.begin(), keep.end(), 1);
  }

  SceneModel model;
  model.texture = image;
  model.placement = placement;
  std::vector<int> index(std::size_t(nx + 1) * (ny + 1), -1);
  auto cellKept = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < ny && keep[std::size_t(j) * nx + i];
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      if (!(cellKept(i - 1, j - 1) || cellKept(i, j - 1) || cellKept(i - 1, j) || cellKept(i, j)))
        continue;
      index[std::size_t(j) * (nx + 1) + i] = static_cast<int>(model.positions.size());
      const glm::dvec2 p = placement.apply({double(w) * i / nx, double(h) * j / ny});
      model.positions.emplace_back(p.x, p.y, 0.0);
      model.texcoords.emplace_back(float(double(i) / nx), float(1.0 - double(j) / ny));
    }
  auto at = [&](int i, int j) { return index[std::size_t(j) * (nx + 1) + i]; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!cellKept(i, j)) continue;
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      model.triangles.push_back({a, b, c});
      model.triangles.push_back({a, c, d});
    }
  return model;
}

SceneModel loadSceneModel(const std::string& pathOrProcedural, std::vector<std::string>& warnings) {
  if (isCheckerboardSpec(pathOrProcedural)) {
    const auto [n, m] = parseCheckerboardSpec(pathOrProcedural);
    return makeImageModel(std::make_shared<const Image>(makeCheckerboardImage(n, m)));
  }
  if (isPictureFile(pathOrProcedural))
    return makeImageModel(std::make_shared<const Image>(readImageFile(pathOrProcedural)));
  const std::string ext = lowerExtension(pathOrProcedural);
  if (ext == "obj") return loadObjModel(pathOrProcedural, warnings);
  if (ext == "gltf" || ext == "glb") {
    GltfMesh mesh = readGltfFile(pathOrProcedural);
    warnings.insert(warnings.end(), mesh.warnings.begin(), mesh.warnings.end());
    SceneModel model;
    model.positions = std::move(mesh.points);
    model.triangles = std::move(mesh.triangles);
    return model;
  }
  throw InvalidInput(
      pathOrProcedural +
      ": unsupported model format (use .obj, .gltf, .glb, .png, .jpg or checkerboard:NxM)");
}

bool isImageGrid(const SceneModel& model) {
  return model.texture && isImageGrid(model, makeImageModel(model.texture, model.placement));
}

bool isImageGrid(const SceneModel& model, const SceneModel& grid) {
  return grid.positions == model.positions && grid.triangles == model.triangles &&
         grid.texcoords == model.texcoords && model.colours.empty();
}

bool isPictureModel(const SceneModel& model) {
  return model.texture && (model.clippedToCage || isImageGrid(model));
}

}  // namespace gc
