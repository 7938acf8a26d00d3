#include "plucker/steps/evaluate.h"

#include <cmath>
#include <string>
#include <tuple>

#include "plucker/colmap/scene/model_checks.h"
#include "plucker/evaluation/geometric_line_evaluation.h"
#include "plucker/formats/surface_file.h"

namespace plucker {
namespace steps {

Status Evaluate(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                const evaluation::EvaluationOptions& options_in, EvaluateReport* report) {
  *report = EvaluateReport();
  if (Status status = evaluation::CheckEvaluationInputs(reference, estimate); !status.ok()) {
    const bool reference_side = status.message().rfind("reference: ", 0) == 0;
    report->refused = reference_side ? EvaluateReport::Refused::kReference : EvaluateReport::Refused::kEstimate;
    return status;
  }
  evaluation::EvaluationOptions options = options_in;
  if (options.matching == evaluation::LineMatching::kAuto) {
    options.matching = evaluation::LineIdsShared(reference, estimate) ? evaluation::LineMatching::kIds
                                                                      : evaluation::LineMatching::kGeometric;
  }
  if (options.matching == evaluation::LineMatching::kGeometric) {
    for (const auto& [model, side, refused] : {std::tuple{&reference, "reference", EvaluateReport::Refused::kReference},
                                               std::tuple{&estimate, "estimate", EvaluateReport::Refused::kEstimate}}) {
      if (model->lines3D.empty()) {
        report->refused = refused;
        return Status::Error(
            std::string("the ") + side +
            " has no 3D lines (no rows in lines3D.txt, or no such file): nothing to match by geometry");
      }
    }
  }
  std::string error;
  if (!evaluation::EvaluateModel(reference, estimate, options, &report->evaluation, &error)) {
    report->refused = EvaluateReport::Refused::kComparison;
    return Status::Error(error);
  }
  return Status::Ok();
}

Status EvaluateAgainstSurface(const colmap::Reconstruction& estimate, const evaluation::EvaluationOptions& options,
                              EvaluateReport* report) {
  *report = EvaluateReport();
  if (Status status = colmap::CheckModelForComputation(estimate); !status.ok()) {
    report->refused = EvaluateReport::Refused::kEstimate;
    return Status::Error("estimate: " + status.message());
  }
  std::string error;
  if (!evaluation::EvaluateAgainstSurfaceOnly(estimate, options, &report->evaluation, &error)) {
    report->refused = EvaluateReport::Refused::kComparison;
    return Status::Error(error);
  }
  return Status::Ok();
}

Status ReadReferenceSurface(const std::string& path, SurfaceAs as, double scale, ReferenceSurface* surface,
                            std::vector<std::string>* notes) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    return Status::Error(path + ": the surface scale must be positive and finite");
  }
  formats::SurfaceFile file;
  if (Status status = formats::ReadSurfaceFile(path, &file); !status.ok()) return status;
  *notes = file.notes;
  if (scale != 1.0) {
    for (Eigen::Vector3d& v : file.vertices) v *= scale;
  }
  ReferenceSurface result;
  if (as == SurfaceAs::kMesh) {
    if (file.triangles.empty()) {
      return Status::Error(path + ": no faces: a point cloud, not a mesh (" + std::to_string(file.vertices.size()) +
                           " vertices)");
    }
    if (Status status = ReferenceSurface::FromTriangles(std::move(file.vertices), std::move(file.triangles), &result);
        !status.ok()) {
      return Status::Error(path + ": " + status.message());
    }
  } else {
    if (!file.triangles.empty()) {
      notes->push_back(std::to_string(file.triangles.size()) + " triangles ignored: the vertices are the point cloud");
    }
    result = ReferenceSurface::FromPoints(std::move(file.vertices));
  }
  if (Status status = evaluation::CheckSurfaceForComputation(result); !status.ok()) {
    return Status::Error(path + ": " + status.message() + (scale != 1.0 ? " (after the scale)" : ""));
  }
  *surface = std::move(result);
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
