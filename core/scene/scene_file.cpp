// Scene files: version-1 JSON reading with field-by-field checks, and saving with procedural parts
// written next to the scene (the models a scene names are in scene_models.cpp).
#include "core/scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "core/deform/deformation_method.h"
#include "core/geometry/cage_validation.h"
#include "core/io/atomic_file.h"
#include "core/io/bounded_read.h"
#include "core/io/cage_io.h"
#include "core/io/cage_loading.h"
#include "core/io/gltf_io.h"
#include "core/io/obj_io.h"
#include "core/scene/demo_scenes.h"
#include "core/scene/picture_clip.h"
#include "core/scene/scene_models.h"
#include "core/scene/scene_view.h"
#include "core/util/errors.h"

namespace gc {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Errors that name the scene file and the field.

/// Runs f; an InvalidInput or IoError it throws is rethrown, same type, as "file: field: message".
template <typename F>
auto inField(const std::string& file, const std::string& field, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InvalidInput& e) {
    throw InvalidInput(file + ": " + field + ": " + e.what());
  } catch (const IoError& e) {
    throw IoError(file + ": " + field + ": " + e.what());
  }
}

/// Typed access to the fields of one JSON object of a scene file; every failure names the file and
/// the field ("camera.target").
class FieldReader {
 public:
  FieldReader(const Json& object, std::string file, std::string prefix)
      : object_(object), file_(std::move(file)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InvalidInput(file_ + ": " + prefix_ + key + ": " + problem);
  }

  const Json* find(const std::string& key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  const Json& required(const std::string& key) const {
    const Json* j = find(key);
    if (!j) fail(key, "missing (a required field)");
    return *j;
  }

  void expect(const std::string& key, const Json& j, bool ok, const char* what) const {
    if (!ok) fail(key, std::string("must be ") + what + ", not " + j.type_name());
  }

  std::string string(const std::string& key) const {
    const Json& j = required(key);
    expect(key, j, j.is_string(), "a string");
    const std::string s = j.get<std::string>();
    if (s.empty()) fail(key, "must not be empty");
    return s;
  }

  std::string string(const std::string& key, const std::string& fallback) const {
    return find(key) ? string(key) : fallback;
  }

  double number(const std::string& key, double fallback) const {
    const Json* j = find(key);
    if (!j) return fallback;
    return numberOf(key, *j);
  }

  double numberOf(const std::string& key, const Json& j) const {
    expect(key, j, j.is_number(), "a number");
    const double d = j.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
  }

  long long integerOf(const std::string& key, const Json& j) const {
    expect(key, j, j.is_number_integer(), "an integer");
    if (j.is_number_unsigned() && j.get<unsigned long long>() > 1000000000ULL) fail(key, "is too large");
    return j.get<long long>();
  }

  bool flag(const std::string& key, bool fallback) const {
    const Json* j = find(key);
    if (!j) return fallback;
    expect(key, *j, j->is_boolean(), "true or false");
    return j->get<bool>();
  }

  template <int N>
  glm::vec<N, double, glm::defaultp> vector(const std::string& key,
                                            const glm::vec<N, double, glm::defaultp>& fallback) const {
    const Json* j = find(key);
    if (!j) return fallback;
    const char* what = N == 2 ? "an array of 2 numbers" : "an array of 3 numbers";
    expect(key, *j, j->is_array(), what);
    if (j->size() != N) fail(key, std::string("must be ") + what + ", not " + std::to_string(j->size()));
    glm::vec<N, double, glm::defaultp> v(0.0);
    for (int k = 0; k < N; ++k) {
      expect(key, (*j)[k], (*j)[k].is_number(), what);
      v[k] = (*j)[k].get<double>();
      if (!std::isfinite(v[k])) fail(key, "must be finite");
    }
    return v;
  }

  const std::string& file() const { return file_; }

 private:
  const Json& object_;
  std::string file_;
  std::string prefix_;
};

Camera readCamera(const Json& j, const std::string& file) {
  FieldReader camera(j, file, "camera.");
  Camera c;
  c.autoFrame = camera.flag("auto_frame", c.autoFrame);
  c.target = camera.vector<3>("target", c.target);
  c.distance = camera.number("distance", c.distance);
  if (c.distance <= 0) camera.fail("distance", "must be positive");
  c.yaw = camera.number("yaw", c.yaw);
  c.pitch = camera.number("pitch", c.pitch);
  c.fovY = camera.number("fov_y", c.fovY);
  if (c.fovY <= 0 || c.fovY >= 180) camera.fail("fov_y", "must be between 0 and 180 degrees");
  c.center = camera.vector<2>("center", c.center);
  c.viewHeight = camera.number("view_height", c.viewHeight);
  if (c.viewHeight <= 0) camera.fail("view_height", "must be positive");
  return c;
}

/// "picture_placement": {"scale": s, "offset": [x, y]}, both optional (the identity's values).
Similarity2 readPlacement(const Json& j, const std::string& file,
                          std::vector<std::string>& warnings) {
  FieldReader placement(j, file, "picture_placement.");
  Similarity2 s;
  s.scale = placement.number("scale", s.scale);
  if (s.scale <= 0) placement.fail("scale", "must be positive");
  s.offset = placement.vector<2>("offset", s.offset);
  for (const auto& item : j.items())
    if (item.key() != "scale" && item.key() != "offset")
      warnings.push_back(file + ": unknown field 'picture_placement." + item.key() + "' ignored");
  return s;
}

std::string resolvePath(const std::string& baseDir, const std::string& relative) {
  const fs::path p(relative);
  if (p.is_absolute() || baseDir.empty()) return p.string();
  return (fs::path(baseDir) / p).string();
}

template <int D>
const Cage<D>& cageOf(const LoadedCage& c) {
  if constexpr (D == 2) {
    return c.cage2;
  } else {
    return c.cage3;
  }
}

template <int D>
bool sameCage(const Cage<D>& a, const Cage<D>& b) {
  return a.vertices == b.vertices && a.faces == b.faces;
}

Scene parseSceneText(std::string_view text, const std::string& path, const std::string& baseDir) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) what.erase(0, bracket + 2);
    throw InvalidInput(path + ": not valid JSON: " + what);
  }
  if (!root.is_object()) throw InvalidInput(path + ": a scene file must hold a JSON object, not " +
                                            std::string(root.type_name()));
  const FieldReader f(root, path, "");

  Scene scene;
  scene.name = path;
  scene.baseDir = baseDir;

  // Scalar fields first, so that a typo is reported before any model is read.
  {
    const Json* version = f.find("version");
    if (!version) f.fail("version", "missing (this GreenCage reads version " + std::to_string(kSceneFileVersion) + ")");
    const long long v = f.integerOf("version", *version);
    if (v != kSceneFileVersion)
      f.fail("version", "unknown version " + std::to_string(v) + " (this GreenCage reads version " +
                            std::to_string(kSceneFileVersion) + ")");
  }
  {
    const long long dim = f.integerOf("dim", f.required("dim"));
    if (dim != 2 && dim != 3) f.fail("dim", "must be 2 or 3, not " + std::to_string(dim));
    scene.dim = static_cast<int>(dim);
  }
  scene.modelPath = f.string("model");
  scene.texturePath = f.string("texture", "");
  scene.cagePath = f.string("cage");
  scene.deformedCagePath = f.string("deformed_cage", "");
  scene.method = f.string("method", scene.method);
  inField(path, "method", [&] { checkView({scene.method}, scene.dim); });
  scene.scaleBlend = f.number("scale_blend", scene.scaleBlend);
  if (scene.scaleBlend < 0 || scene.scaleBlend > 1) f.fail("scale_blend", "must be in [0, 1]");
  if (f.find("mesh_size")) {
    scene.meshSize = f.number("mesh_size", 0.0);
    if (!(*scene.meshSize >= kMinMeshSize && *scene.meshSize <= kMaxMeshSize)) {
      char range[96];
      std::snprintf(range, sizeof range, "must be in [%g, %g] (relative to the cage diameter)",
                    kMinMeshSize, kMaxMeshSize);
      f.fail("mesh_size", range);
    }
  }
  if (const Json* exits = f.find("exit_faces")) {
    f.expect("exit_faces", *exits, exits->is_array(), "an array of face indices");
    for (const Json& e : *exits) {
      const long long face = f.integerOf("exit_faces", e);
      if (face < 0) f.fail("exit_faces", "face " + std::to_string(face) + " is negative");
      scene.exitFaces.push_back(static_cast<int>(face));
    }
  }
  // "view": a method name, "side-by-side", or a list of 1-4 method names; without it, the method.
  if (const Json* view = f.find("view")) {
    if (view->is_array()) {
      std::vector<std::string> names;
      for (const Json& name : *view) {
        f.expect("view", name, name.is_string(), "a list of method names");
        names.push_back(name.get<std::string>());
      }
      inField(path, "view", [&] { checkView(names, scene.dim); });
      scene.view = names;
    } else {
      const std::string text = f.string("view");
      inField(path, "view", [&] {
        scene.view = parseView(text);
        checkView(scene.view, scene.dim);
      });
    }
  } else {
    scene.view = {scene.method};
  }
  DisplayOptions& d = scene.display;
  d.distortion = f.flag("distortion", d.distortion);
  d.histogram = f.flag("histogram", d.histogram);
  d.showCage = f.flag("show_cage", d.showCage);
  d.showRestCage = f.flag("show_rest_cage", d.showRestCage);
  d.wireframe = f.flag("wireframe", d.wireframe);
  scene.clipPicture = f.flag("clip_picture", scene.clipPicture);
  d.distortionMax = f.number("distortion_max", d.distortionMax);
  if (d.distortionMax <= 1) f.fail("distortion_max", "must be greater than 1");
  if (const Json* camera = f.find("camera")) {
    f.expect("camera", *camera, camera->is_object(), "an object");
    scene.camera = readCamera(*camera, path);
  }
  const Json* placementField = f.find("picture_placement");
  Similarity2 placement;
  if (placementField) {
    f.expect("picture_placement", *placementField, placementField->is_object(), "an object");
    placement = readPlacement(*placementField, path, scene.warnings);
  }
  struct PoseSpec {
    std::string name, path;
  };
  std::vector<PoseSpec> poseSpecs;
  if (const Json* poses = f.find("poses")) {
    f.expect("poses", *poses, poses->is_array(), "an array of {\"name\", \"cage\"} objects");
    for (std::size_t k = 0; k < poses->size(); ++k) {
      const Json& p = (*poses)[k];
      const std::string key = "poses[" + std::to_string(k) + "]";
      f.expect(key, p, p.is_object(), "an object");
      const FieldReader pose(p, path, key + ".");
      poseSpecs.push_back({pose.string("name", "pose " + std::to_string(k + 1)), pose.string("cage")});
    }
  }
  static const std::set<std::string> known = {
      "version", "dim", "model", "texture", "cage", "deformed_cage", "poses", "method",
      "scale_blend", "exit_faces", "mesh_size", "view", "distortion", "histogram", "show_cage",
      "show_rest_cage", "wireframe", "distortion_max", "clip_picture", "picture_placement",
      "camera"};
  for (const auto& item : root.items())
    if (!known.count(item.key()))
      scene.warnings.push_back(path + ": unknown field '" + item.key() + "' ignored");

  // The model.
  const std::string modelFile =
      isCheckerboardSpec(scene.modelPath) ? scene.modelPath : resolvePath(scene.baseDir, scene.modelPath);
  const bool picture = isCheckerboardSpec(scene.modelPath) || isPictureFile(scene.modelPath);
  if (picture && scene.dim != 2)
    f.fail("model", "'" + scene.modelPath + "' is a picture, a 2D model, but the scene's dim is 3");
  if (picture && !scene.texturePath.empty())
    f.fail("texture", "applies to mesh models only (a picture is its own texture)");
  if (!picture && placementField)
    f.fail("picture_placement",
           "applies to pictures only, not to the mesh '" + scene.modelPath + "'");
  scene.model = inField(path, "model", [&] { return loadSceneModel(modelFile, scene.warnings); });
  if (picture && !placement.isIdentity()) {
    const Image& im = *scene.model.texture;
    const glm::dvec2 far = placement.apply({double(im.width), double(im.height)});
    if (!std::isfinite(far.x) || !std::isfinite(far.y))
      f.fail("picture_placement", "puts the picture's far corner beyond the finite numbers");
    scene.model = makeImageModel(scene.model.texture, placement);
  }
  if (scene.dim == 2) {
    for (const glm::dvec3& p : scene.model.positions)
      if (p.z != 0.0)
        f.fail("model", "'" + scene.modelPath + "' is not in the x-y plane (z != 0) but the scene's dim is 2");
  }
  if (!scene.texturePath.empty()) {
    if (scene.model.texcoords.empty())
      f.fail("texture", "the model '" + scene.modelPath + "' has no texture coordinates (`vt`)");
    const std::string textureFile = resolvePath(scene.baseDir, scene.texturePath);
    scene.model.texture = std::make_shared<const Image>(
        inField(path, "texture", [&] { return readImageFile(textureFile); }));
  }

  // The cages.
  const LoadedCage rest =
      inField(path, "cage", [&] { return loadCage(resolvePath(scene.baseDir, scene.cagePath), scene.warnings); });
  if (rest.dim != scene.dim)
    f.fail("cage", "'" + scene.cagePath + "' is a " + std::to_string(rest.dim) + "D cage but the scene's dim is " +
                       std::to_string(scene.dim));
  auto deformedFrom = [&](const std::string& field, const std::string& file) {
    return inField(path, field, [&] { return loadDeformedCage(rest, resolvePath(scene.baseDir, file)); });
  };
  LoadedCage deformed = scene.deformedCagePath.empty() ? rest : deformedFrom("deformed_cage", scene.deformedCagePath);
  scene.restCage2 = rest.cage2;
  scene.restCage3 = rest.cage3;
  scene.deformedCage2 = deformed.cage2;
  scene.deformedCage3 = deformed.cage3;
  for (std::size_t k = 0; k < poseSpecs.size(); ++k) {
    const LoadedCage pose = deformedFrom("poses[" + std::to_string(k) + "].cage", poseSpecs[k].path);
    scene.poses.push_back({poseSpecs[k].name, pose.cage2, pose.cage3, poseSpecs[k].path});
  }

  const std::size_t numFaces = rest.numFaces();
  std::set<int> seen;
  for (int face : scene.exitFaces) {
    if (static_cast<std::size_t>(face) >= numFaces)
      f.fail("exit_faces", "face " + std::to_string(face) + " out of range (the cage has " +
                               std::to_string(numFaces) + " faces)");
    if (!seen.insert(face).second) f.fail("exit_faces", "face " + std::to_string(face) + " is listed twice");
  }
  // A picture deforms where its cage is (unless the scene keeps the whole picture).
  std::string clipWarning;
  applyPictureClip(scene, &clipWarning);
  if (!clipWarning.empty()) scene.warnings.push_back(path + ": " + clipWarning);
  return scene;
}

// ---------------------------------------------------------------------------------------------
// Saving.

/// JSON text with two-space indentation, arrays of plain values kept on one line ("[1, 2, 3]").
void appendJson(const OrderedJson& j, int indent, std::string& out) {
  const std::string pad(std::size_t(indent) + 2, ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t k = 0;
    for (const auto& item : j.items()) {
      out += pad + OrderedJson(item.key()).dump() + ": ";
      appendJson(item.value(), indent + 2, out);
      out += ++k < j.size() ? ",\n" : "\n";
    }
    out += std::string(std::size_t(indent), ' ') + "}";
  } else if (j.is_array()) {
    const bool flat = std::none_of(j.begin(), j.end(), [](const OrderedJson& e) { return e.is_structured(); });
    out += flat ? "[" : "[\n";
    for (std::size_t k = 0; k < j.size(); ++k) {
      if (!flat) out += pad;
      appendJson(j[k], indent + 2, out);
      if (k + 1 < j.size()) out += flat ? ", " : ",\n";
    }
    out += flat ? "]" : "\n" + std::string(std::size_t(indent), ' ') + "]";
  } else {
    out += j.dump();
  }
}

/// The shortest text that reads back as exactly `v` (of its own type: float or double).
template <typename T>
std::string formatShortest(T v) {
  char buf[40];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

/// A plain OBJ of the model: `v x y z [r g b]`, `vt u v` (OBJ's v up) when it has texcoords, faces.
std::string encodeModelObj(const SceneModel& model) {
  const bool colours = model.colours.size() == model.positions.size() && !model.colours.empty();
  const bool uvs = model.texcoords.size() == model.positions.size() && !model.texcoords.empty();
  std::string out = "# GreenCage scene model: " + std::to_string(model.positions.size()) + " vertices, " +
                    std::to_string(model.triangles.size()) + " triangles\n";
  for (std::size_t i = 0; i < model.positions.size(); ++i) {
    const glm::dvec3& p = model.positions[i];
    out += "v " + formatShortest(p.x) + ' ' + formatShortest(p.y) + ' ' + formatShortest(p.z);
    if (colours)
      for (int k = 0; k < 3; ++k) out += ' ' + formatShortest(model.colours[i][k]);
    out += '\n';
  }
  if (uvs)
    for (const glm::vec2& t : model.texcoords)
      out += "vt " + formatShortest(t.x) + ' ' + formatShortest(1.0 - double(t.y)) + '\n';
  for (const auto& t : model.triangles) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      const std::string index = std::to_string(t[k] + 1);
      out += ' ' + index + (uvs ? '/' + index : std::string());
    }
    out += '\n';
  }
  return out;
}

/// The extension a 2D cage keeps its numbering in: .cage2 when its loops list the vertices in
/// order and no loop ends on its first vertex's position (a .cage2 reader drops such a vertex).
std::string cageExtension(const Cage2& cage) {
  const CageFile raw = cageFileFrom(cage);
  int expected = 0;
  for (const auto& loop : raw.loops) {
    for (int v : loop)
      if (v != expected++) return ".obj";
    if (loop.size() > 1 && raw.vertices[loop.front()] == raw.vertices[loop.back()]) return ".obj";
  }
  return expected == static_cast<int>(raw.vertices.size()) ? ".cage2" : ".obj";
}

std::string cageExtension(const Cage3&) { return ".obj"; }

class SceneWriter {
 public:
  SceneWriter(const Scene& scene, const std::string& path)
      : scene_(scene), dir_(fs::path(path).parent_path()), stem_(fs::path(path).stem().string()) {}

  /// Where a part named `suffix` is written, and its name in the scene file.
  std::string siblingPath(const std::string& suffix) const { return (dir_ / (stem_ + suffix)).string(); }
  std::string siblingName(const std::string& suffix) const { return stem_ + suffix; }

  /// The file a path of the source scene names, or "" when it is not set or not there.
  std::string existing(const std::string& original) const {
    if (original.empty()) return "";
    const std::string p = resolvePath(scene_.baseDir, original);
    std::error_code ec;
    return fs::is_regular_file(p, ec) ? p : "";
  }

  /// `file` as the new scene file names it: relative to its folder where possible.
  std::string reference(const std::string& file) const {
    std::error_code ec;
    const fs::path target = fs::absolute(file, ec).lexically_normal();
    const fs::path base = fs::absolute(dir_.empty() ? fs::path(".") : dir_, ec).lexically_normal();
    const fs::path rel = target.lexically_relative(base);
    return rel.empty() ? target.generic_string() : rel.generic_string();
  }

  std::string modelReference(std::string& textureRef) const {
    const SceneModel& model = scene_.model;
    if (isCheckerboardSpec(scene_.modelPath)) return scene_.modelPath;
    const std::string source = existing(scene_.modelPath);
    if (!source.empty()) {
      if (!scene_.texturePath.empty() || (model.texture && !isPictureFile(scene_.modelPath)))
        textureRef = textureReference();
      return reference(source);
    }
    if (isPictureModel(model)) {  // a picture (placed and clipped again when read)
      writePngFile(siblingPath("-image.png"), *model.texture);
      return siblingName("-image.png");
    }
    writeFileAtomically(siblingPath("-model.obj"), encodeModelObj(model));
    if (model.texture && model.texcoords.size() == model.positions.size()) textureRef = textureReference();
    return siblingName("-model.obj");
  }

  std::string textureReference() const {
    const std::string source = existing(scene_.texturePath);
    if (!source.empty()) return reference(source);
    if (!scene_.model.texture) throw InvalidInput(scene_.name + ": texture '" + scene_.texturePath + "' is not loaded");
    writePngFile(siblingPath("-texture.png"), *scene_.model.texture);
    return siblingName("-texture.png");
  }

  /// Writes the cages (or references the files that still hold them) into `root`.
  template <int D>
  void cages(OrderedJson& root, const Cage<D>& rest, const Cage<D>& deformed,
             const std::vector<std::pair<std::string, const Cage<D>*>>& poses,
             const std::vector<std::string>& posePaths) const {
    std::string restRef;
    LoadedCage restLoaded;
    bool restKept = false;
    if (const std::string source = existing(scene_.cagePath); !source.empty()) {
      try {
        std::vector<std::string> ignored;
        restLoaded = loadCage(source, ignored);
        restKept = restLoaded.dim == D && restLoaded.flipped.empty() && sameCage(cageOf<D>(restLoaded), rest);
      } catch (const Error&) {
        restKept = false;
      }
      if (restKept) restRef = reference(source);
    }
    if (!restKept) {
      const std::string suffix = "-cage" + cageExtension(rest);
      writeCageFile(siblingPath(suffix), rest);
      restRef = siblingName(suffix);
    }
    // A deformed pose: its source file when it still holds it, the rest cage's file when equal,
    // else a new file.
    auto pose = [&](const Cage<D>& cage, const std::string& original, const std::string& suffix) {
      if (restKept) {
        if (const std::string source = existing(original); !source.empty()) {
          try {
            if (sameCage(cageOf<D>(loadDeformedCage(restLoaded, source)), cage)) return reference(source);
          } catch (const Error&) {
          }
        }
      }
      if (sameCage(cage, rest)) return restRef;
      const std::string name = suffix + cageExtension(cage);
      writeCageFile(siblingPath(name), cage);
      return siblingName(name);
    };
    root["cage"] = restRef;
    root["deformed_cage"] = pose(deformed, scene_.deformedCagePath, "-deformed");
    if (!poses.empty()) {
      OrderedJson list = OrderedJson::array();
      for (std::size_t k = 0; k < poses.size(); ++k) {
        OrderedJson p;
        p["name"] = poses[k].first;
        p["cage"] = pose(*poses[k].second, posePaths[k], "-pose" + std::to_string(k + 1));
        list.push_back(p);
      }
      root["poses"] = list;
    }
  }

 private:
  const Scene& scene_;
  fs::path dir_;
  std::string stem_;
};

}  // namespace

Scene parseScene(std::string_view text, const std::string& name, const std::string& baseDir) {
  return parseSceneText(text, name, baseDir);
}

Scene loadScene(const std::string& pathOrDemo) {
  if (pathOrDemo.rfind("demo:", 0) == 0) return makeDemoScene(pathOrDemo);
  return parseSceneText(readTextFile(pathOrDemo), pathOrDemo,
                        fs::path(pathOrDemo).parent_path().string());
}

SavedSceneParts saveScene(const Scene& scene, const std::string& path) {
  if (scene.dim != 2 && scene.dim != 3)
    throw InvalidInput(path + ": cannot save a scene of dimension " + std::to_string(scene.dim));
  const SceneWriter writer(scene, path);
  OrderedJson root;
  root["version"] = kSceneFileVersion;
  root["dim"] = scene.dim;
  std::string textureRef;
  root["model"] = writer.modelReference(textureRef);
  if (!textureRef.empty()) root["texture"] = textureRef;
  if (scene.dim == 2) {
    std::vector<std::pair<std::string, const Cage2*>> poses;
    std::vector<std::string> posePaths;
    for (const ScenePose& p : scene.poses) {
      poses.emplace_back(p.name, &p.cage2);
      posePaths.push_back(p.path);
    }
    writer.cages<2>(root, scene.restCage2, scene.deformedCage2, poses, posePaths);
  } else {
    std::vector<std::pair<std::string, const Cage3*>> poses;
    std::vector<std::string> posePaths;
    for (const ScenePose& p : scene.poses) {
      poses.emplace_back(p.name, &p.cage3);
      posePaths.push_back(p.path);
    }
    writer.cages<3>(root, scene.restCage3, scene.deformedCage3, poses, posePaths);
  }
  root["method"] = scene.method;
  root["scale_blend"] = scene.scaleBlend;
  root["exit_faces"] = scene.exitFaces;
  if (scene.meshSize) root["mesh_size"] = *scene.meshSize;
  if (scene.view.size() == 1 || scene.view == sideBySideMethods())
    root["view"] = viewName(scene.view);
  else
    root["view"] = scene.view;
  const DisplayOptions& d = scene.display;
  root["distortion"] = d.distortion;
  root["histogram"] = d.histogram;
  root["show_cage"] = d.showCage;
  root["show_rest_cage"] = d.showRestCage;
  root["wireframe"] = d.wireframe;
  if (scene.dim == 2) root["clip_picture"] = scene.clipPicture;
  if (scene.dim == 2 && isPictureModel(scene.model)) {
    OrderedJson placement;
    placement["scale"] = scene.model.placement.scale;
    placement["offset"] = {scene.model.placement.offset.x, scene.model.placement.offset.y};
    root["picture_placement"] = placement;
  }
  root["distortion_max"] = d.distortionMax;
  const Camera& c = scene.camera;
  OrderedJson camera;
  camera["auto_frame"] = c.autoFrame;
  camera["target"] = {c.target.x, c.target.y, c.target.z};
  camera["distance"] = c.distance;
  camera["yaw"] = c.yaw;
  camera["pitch"] = c.pitch;
  camera["fov_y"] = c.fovY;
  camera["center"] = {c.center.x, c.center.y};
  camera["view_height"] = c.viewHeight;
  root["camera"] = camera;
  std::string text;
  appendJson(root, 0, text);
  writeFileAtomically(path, text + "\n");
  SavedSceneParts parts;
  parts.modelPath = root["model"].get<std::string>();
  parts.texturePath = textureRef;
  parts.cagePath = root["cage"].get<std::string>();
  parts.deformedCagePath = root["deformed_cage"].get<std::string>();
  if (root.contains("poses"))
    for (const auto& p : root["poses"]) parts.posePaths.push_back(p["cage"].get<std::string>());
  parts.baseDir = fs::path(path).parent_path().string();
  return parts;
}

}  // namespace gc
