// `greencage cage`: a cage generated around a model: around a mesh (--mesh), a closed 3D cage
// written as OBJ; from a picture (--picture), a 2D cage round its shape, written as .cage2 (or 2D
// OBJ); either with its figures on stderr.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/command.h"
#include "core/cagegen/mesh_cage.h"
#include "core/cagegen/picture_cage.h"
#include "core/io/cage_io.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/io/output_files.h"
#include "core/util/errors.h"

namespace gc {
namespace {

struct CageOptions {
  std::string mesh;     ///< the source: a mesh (3D cage) ...
  std::string picture;  ///< ... or a picture (2D cage)
  std::string out;
  std::optional<int> vertices;
  std::optional<double> offset;
  std::string shapeFrom = "auto";
  std::string method = "wrap";  ///< --mesh: wrap or box
  int alphaThreshold = PictureShapeOptions{}.alphaThreshold;
  int colourTolerance = PictureShapeOptions{}.colourTolerance;
};

/// Whether `path` names a 2D cage format: .cage2, .obj (any letter case), or "-" (.cage2 text on
/// standard output).
bool asCage2(const std::string& path) {
  if (path == "-" || lowerExtension(path) == "cage2") return true;
  if (lowerExtension(path) == "obj") return false;
  throw InvalidInput(path +
                     ": a 2D cage is written as .cage2 or .obj (or '-' for standard output)");
}

/// Writes a generated cage to `out` (atomically; "-": standard output) after a comment line.
void writeGeneratedCage(const std::string& out, const CageFile& cage, const std::string& comment,
                        bool asCage2) {
  CageFile raw = cage;
  raw.name = outputName(out);
  raw.warnings.clear();
  OutputFiles outputs;
  outputs.open(out) << "# " << comment << "\n" << encodeCage(raw, asCage2);
  outputs.commit();
}

PictureShapeSource parseShapeFrom(const std::string& name) {
  if (name == "auto") return PictureShapeSource::Automatic;
  if (name == "alpha") return PictureShapeSource::Alpha;
  if (name == "colour" || name == "color") return PictureShapeSource::Colour;
  throw InvalidInput("--shape-from must be auto, alpha or colour, got '" + name + "'");
}

int runPictureCage(const CageOptions& opt) {
  const bool cage2 = asCage2(opt.out);  // refuse a bad output before any work
  PictureCageOptions options;
  if (opt.vertices) options.vertices = *opt.vertices;
  if (opt.offset) options.margin = *opt.offset;
  options.shape.source = parseShapeFrom(opt.shapeFrom);
  options.shape.alphaThreshold = opt.alphaThreshold;
  options.shape.colourTolerance = opt.colourTolerance;
  const Image picture = readImageFile(opt.picture);
  PictureCageReport report;
  Cage2 cage;
  try {
    cage = generatePictureCage(picture, options, &report);
  } catch (const InvalidInput& e) {
    throw InvalidInput(opt.picture + ": " + e.what());
  }
  writeGeneratedCage(opt.out, cageFileFrom(cage),
                     "greencage cage --picture: " + std::to_string(report.vertices) +
                         " vertices around the shape of " + opt.picture,
                     cage2);
  const std::string text = describePictureCageReport(report);
  std::fprintf(stderr, "greencage: cage around %s -> %s\n%s", opt.picture.c_str(),
               outputName(opt.out).c_str(), text.c_str());
  if (!report.budgetMet)
    std::fprintf(stderr,
                 "greencage: warning: the shape needs more than %d vertices: the cage has %zu "
                 "(%d loops, 3 vertices each at least; a larger --offset merges nearby parts)\n",
                 report.requestedVertices, report.vertices, report.outerLoops + report.holeLoops);
  return 0;
}

int runMeshCage(const CageOptions& opt) {
  if (opt.out != "-" && lowerExtension(opt.out) != "obj")
    throw InvalidInput(opt.out + ": a 3D cage is written as .obj (or '-' for standard output)");
  if (opt.shapeFrom != "auto")
    throw InvalidInput("--shape-from is for --picture, not --mesh");
  MeshCageOptions options;
  options.method = meshCageMethodNamed(opt.method);
  if (opt.vertices) options.vertices = *opt.vertices;
  if (opt.offset) {
    if (!(*opt.offset > 0.0)) throw InvalidInput("--offset must be a distance > 0 in model units");
    options.offset = *opt.offset;
  }
  const Mesh mesh = readMesh(opt.mesh);
  for (const std::string& w : mesh.warnings()) std::fprintf(stderr, "greencage: warning: %s\n", w.c_str());
  MeshCageReport report;
  Cage3 cage;
  try {
    cage = generateMeshCage(mesh.points(), mesh.triangles(), options, &report);
  } catch (const InvalidInput& e) {
    throw InvalidInput(opt.mesh + ": " + e.what());
  }
  writeGeneratedCage(opt.out, cageFileFrom(cage),
                     "greencage cage --mesh: " + std::to_string(report.vertices) + " vertices, " +
                         std::to_string(report.faces) + " triangles around " + opt.mesh,
                     false);
  std::fprintf(stderr,
               "greencage: cage around %s -> %s\n"
               "cage: %s\n"
               "wrap: alpha %.4g, offset %.4g (%.2f%% of the diagonal %.4g), %zu vertices, %d attempt%s; "
               "%.2f s wrapping, %.2f s simplifying, %.2f s checking\n",
               opt.mesh.c_str(), outputName(opt.out).c_str(), describeMeshCageReport(report).c_str(),
               report.alpha, report.offset, 100.0 * report.offset / report.diagonal, report.diagonal,
               report.wrapVertices, report.attempts, report.attempts == 1 ? "" : "s", report.wrapSeconds,
               report.simplifySeconds, report.checkSeconds);
  if (report.vertices > std::size_t(options.vertices) + std::size_t(options.vertices) / 5 + 4)
    std::fprintf(stderr,
                 "greencage: warning: %zu vertices for --vertices %d: fewer would cut into the model "
                 "at this offset (a larger --offset lets the cage get coarser)\n",
                 report.vertices, options.vertices);
  return 0;
}

int runCage(const CageOptions& opt) {
  if (opt.mesh.empty() == opt.picture.empty())
    throw InvalidInput("cage takes one model: --mesh M (a 3D cage) or --picture P (a 2D cage)");
  if (!opt.picture.empty() && opt.method != "wrap")
    throw InvalidInput("--method is for --mesh (wrap or box); a picture's cage is traced");
  return opt.mesh.empty() ? runPictureCage(opt) : runMeshCage(opt);
}

}  // namespace

Command addCageCommand(CLI::App& app) {
  auto opt = std::make_shared<CageOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cage",
      "Generate a cage around a model. --mesh: a closed, 2-manifold, outward-oriented 3D cage "
      "(.obj) without self-intersections that strictly encloses the mesh (any mesh: open, several "
      "parts, non-manifold), following its shape; made by CGAL's alpha wrap at an offset, then "
      "edge collapses that keep it clear of the model. --picture: a 2D cage (.cage2, or .obj polylines) around "
      "the picture's shape (alpha at least the threshold, or without transparency colour away "
      "from the border's), in its world coordinates (x in [0, width], y in [0, height], y up); "
      "every shape pixel strictly inside, outer loops counter-clockwise, holes clockwise.");
  // The model to put a cage around (one source is given).
  cmd->add_option("--mesh", opt->mesh, "Mesh (OBJ, glTF, GLB): a 3D cage around it");
  cmd->add_option("--picture", opt->picture, "Picture (PNG, JPEG): a 2D cage round its shape");
  cmd->add_option("--out", opt->out,
                  "Output cage: --mesh .obj; --picture .cage2 or .obj ('-': standard output)")
      ->required();
  cmd->add_option("--vertices", opt->vertices,
                  "About this many cage vertices. --mesh: 8..5000, default 150 (more when fewer "
                  "would cut into the model); --picture: at most, when the shape allows, 3..100000, "
                  "default 24");
  cmd->add_option("--offset", opt->offset,
                  "Distance between the model and the cage. --mesh: in model units (default 1% "
                  "of the bounding-box diagonal, widened when the budget needs it); --picture: "
                  "pixels (1..1000; default 4)");
  cmd->add_option("--method", opt->method,
                  "--mesh: wrap (CGAL's alpha wrap simplified under checks, following the shape) or "
                  "box (a subdivided box around the model, cells about cubic)")
      ->capture_default_str();
  cmd->add_option("--shape-from", opt->shapeFrom,
                  "auto (alpha when the picture has transparency, else colour), alpha or colour")
      ->capture_default_str();
  cmd->add_option("--alpha-threshold", opt->alphaThreshold,
                  "Shape pixels have alpha at least this (1..255)")
      ->capture_default_str();
  cmd->add_option("--colour-tolerance,--color-tolerance", opt->colourTolerance,
                  "Shape pixels differ from the border colour by more than this in a channel "
                  "(0..254)")
      ->capture_default_str();
  return {cmd, [opt] { return runCage(*opt); }};
}

}  // namespace gc
