// The editor's generated cages: Cage > Generate cage starts a background job (3D: around the
// model; 2D: around the picture's shape), each frame takes a finished one into the document as
// one undoable edit.
#include <algorithm>
#include <cstdio>

#include "core/cagegen/mesh_cage.h"
#include "core/cagegen/picture_cage.h"
#include "core/geometry/cage_self_intersections.h"
#include "core/util/errors.h"
#include "ui/editor.h"

namespace gc {

void Editor::startCageGeneration(int vertices, double offset) {
  {
    const Scene& scene = doc_.scene();
    if (generatingCage()) throw InvalidInput("a cage is already being generated (Escape cancels it)");
    if (scene.model.positions.empty()) throw InvalidInput("there is no model to make a cage around");
    if (!(offset >= 0.0)) throw InvalidInput("the cage offset must be >= 0");
    CageGenerationJob::Work work;
    if (scene.dim == 3) {
      if (vertices < kMinCageVertices || vertices > kMaxCageVertices)
        throw InvalidInput("a generated cage has " + std::to_string(kMinCageVertices) + " to " +
                           std::to_string(kMaxCageVertices) + " vertices, not " + std::to_string(vertices));
      // The generator works on copies: the document may change while it runs.
      std::vector<glm::dvec3> points = scene.model.positions;
      std::vector<std::array<int, 3>> triangles = scene.model.triangles;
      double diagonal = 0.0;
      if (!points.empty()) {
        glm::dvec3 lo = points.front(), hi = points.front();
        for (const glm::dvec3& p : points) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
        diagonal = glm::length(hi - lo);
      }
      const double absoluteOffset = offset * diagonal;
      work = [points = std::move(points), triangles = std::move(triangles), vertices, absoluteOffset](
                 const std::atomic<bool>& cancel,
                 const std::function<void(const std::string&, double)>& progress) {
        MeshCageOptions options;
        options.vertices = vertices;
        options.offset = absoluteOffset;
        options.cancel = &cancel;
        options.progress = progress;
        MeshCageReport report;
        GeneratedCage out;
        out.dim = 3;
        out.cage3 = generateMeshCage(points, triangles, options, &report);
        out.summary = describeMeshCageReport(report);
        return out;
      };
    } else {
      if (!scene.model.texture)
        throw InvalidInput("2D cages are generated around a picture's shape; this 2D model has no picture");
      if (vertices < 3 || vertices > 100000)
        throw InvalidInput("a generated 2D cage has 3 to 100000 vertices, not " + std::to_string(vertices));
      // Around the whole picture (its pixels, as the file has them), then placed as the picture is.
      std::shared_ptr<const Image> picture = scene.model.texture;
      const Similarity2 placement = scene.model.placement;
      work = [picture, placement, vertices, offset](const std::atomic<bool>& cancel,
                                                    const std::function<void(const std::string&, double)>& progress) {
        PictureCageOptions options;
        options.vertices = vertices;
        if (offset > 0.0) options.margin = offset;
        progress("tracing", 0.0);
        PictureCageReport report;
        GeneratedCage out;
        out.dim = 2;
        out.cage2 = generatePictureCage(*picture, options, &report);
        if (cancel.load()) throw Cancelled();
        for (glm::dvec2& v : out.cage2.vertices) v = placement.apply(v);
        // The placement rounds the vertices: the loops must still be simple and apart.
        if (!placement.isIdentity()) {
          const SelfIntersections crossings = findSelfIntersections(out.cage2, 1);
          if (crossings.any())
            throw InvalidInput("the cage placed with the picture touches itself (" +
                               describeSelfIntersections(crossings, 2) + "); try a larger margin");
        }
        char line[256];
        std::snprintf(line, sizeof line,
                      "%zu vertices in %d loop%s (%d hole%s) around %zu shape pixels; distance to the "
                      "shape %.1f to %.1f pixels, mean %.1f; %.2f s",
                      report.vertices, report.outerLoops + report.holeLoops,
                      report.outerLoops + report.holeLoops == 1 ? "" : "s", report.holeLoops,
                      report.holeLoops == 1 ? "" : "s", report.shapePixels, report.minDistance,
                      report.maxDistance, report.meanDistance, report.seconds);
        out.summary = line;
        if (!report.budgetMet) out.summary += " (the shape needs more than the " + std::to_string(vertices) + " asked)";
        return out;
      };
    }
    cageJobModel_ = versions().model;
    cageJobDim_ = scene.dim;
    cageJob_ = std::make_unique<CageGenerationJob>(std::move(work), options_.wake);
    log_.info("generating a cage of about " + std::to_string(vertices) + " vertices (Escape cancels)");
  }
}

void Editor::cancelCageGeneration() {
  if (!cageJob_) return;
  // It stops at its next check; the editor does not wait for it.
  cancelledCageJobs_.add(std::move(cageJob_));
  log_.info("cage generation cancelled; the cage is unchanged");
}

void Editor::pollCageGeneration() {
  cancelledCageJobs_.dropFinished();
  if (!cageJob_ || !cageJob_->done()) return;
  std::unique_ptr<CageGenerationJob> job = std::move(cageJob_);
  GeneratedCage cage;
  try {
    cage = job->take();
  } catch (const Cancelled&) {
    log_.info("cage generation cancelled; the cage is unchanged");
    return;
  } catch (const std::exception& e) {
    reportError("could not generate a cage", e);
    return;
  }
  if (versions().model != cageJobModel_ || doc_.scene().dim != cageJobDim_) {
    log_.info("the generated cage was dropped: the model changed while it was made");
    return;
  }
  cancelTransform();
  CageState state = doc_.captureCage();
  if (cage.dim == 3) {
    state.cage3 = {cage.cage3, cage.cage3, {}};
  } else {
    state.cage2 = {cage.cage2, cage.cage2, {}};
    loopPoints_.clear();  // a loop being clicked gives way to the generated cage
    if (tool_ == Tool::DrawLoop) tool_ = Tool::Select;
  }
  takeEditedCage(state);
  selection_.clear();
  commitEdit("generated a cage: " + cage.summary);
}

}  // namespace gc
