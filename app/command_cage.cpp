// `greencage cage`: a cage generated around a model; from a picture (--picture), a 2D cage round
// its shape, written as .cage2 (or 2D OBJ), with its figures on stderr.
#include <cctype>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/command.h"
#include "core/cagegen/picture_cage.h"
#include "core/io/cage_io.h"
#include "core/io/image.h"
#include "core/io/output_files.h"
#include "core/util/errors.h"

namespace gc {
namespace {

struct CageOptions {
  std::string picture;  ///< the source: a picture (the one source so far)
  std::string out;
  std::optional<int> vertices;
  std::optional<double> offset;
  std::string shapeFrom = "auto";
  int alphaThreshold = PictureShapeOptions{}.alphaThreshold;
  int colourTolerance = PictureShapeOptions{}.colourTolerance;
};

/// Whether `path` names a 2D cage format: .cage2, .obj (any letter case), or "-" (.cage2 text on
/// standard output).
bool asCage2(const std::string& path) {
  const auto endsWith = [&](const std::string& ext) {
    if (path.size() < ext.size()) return false;
    for (std::size_t k = 0; k < ext.size(); ++k)
      if (std::tolower(static_cast<unsigned char>(path[path.size() - ext.size() + k])) != ext[k])
        return false;
    return true;
  };
  if (path == "-" || endsWith(".cage2")) return true;
  if (endsWith(".obj")) return false;
  throw InvalidInput(path + ": a 2D cage is written as .cage2 or .obj (or '-' for standard output)");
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
  CageFile raw = cageFileFrom(cage);
  raw.name = outputName(opt.out);
  raw.warnings.clear();
  OutputFiles outputs;
  outputs.open(opt.out) << "# greencage cage --picture: " << report.vertices
                        << " vertices around the shape of " << opt.picture << "\n"
                        << encodeCage(raw, cage2);
  outputs.commit();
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

}  // namespace

Command addCageCommand(CLI::App& app) {
  auto opt = std::make_shared<CageOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cage",
      "Generate a cage around a model. --picture: a 2D cage (.cage2, or .obj polylines) around "
      "the picture's shape (alpha at least the threshold, or without transparency colour away "
      "from the border's), in its world coordinates (x in [0, width], y in [0, height], y up); "
      "every shape pixel strictly inside, outer loops counter-clockwise, holes clockwise.");
  // The model to put a cage around (one source is given).
  cmd->add_option("--picture", opt->picture, "Picture (PNG, JPEG)")->required();
  cmd->add_option("--out", opt->out, "Output cage: .cage2 or .obj ('-': .cage2 on standard output)")
      ->required();
  cmd->add_option("--vertices", opt->vertices,
                  "About this many cage vertices (at most, when the shape allows; 3..100000; "
                  "default 24)");
  cmd->add_option("--offset", opt->offset,
                  "Margin between the shape and the cage, in pixels (1..1000; default 4)");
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
  return {cmd, [opt] { return runPictureCage(*opt); }};
}

}  // namespace gc
