#include "plucker/steps/refine.h"

#include <ceres/iteration_callback.h>

#include "plucker/model/model_line_triangulation.h"

namespace plucker {
namespace steps {

namespace {

// Solver iterations as StageProgress calls.
class IterationProgress : public ceres::IterationCallback {
 public:
  IterationProgress(const StageProgress& progress, int max_iterations)
      : progress_(progress), max_iterations_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    progress_("refine", summary.iteration, max_iterations_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const StageProgress& progress_;
  int max_iterations_;
};

}  // namespace

Status Refine(const BundleAdjustmentOptions& options_in, colmap::Reconstruction* model, RefineReport* report,
              const StageProgress& progress) {
  *report = RefineReport();
  BundleAdjustmentOptions options = options_in;
  IterationProgress iterations(progress, options.max_iterations);
  if (progress) options.callbacks.push_back(&iterations);
  report->summary = AdjustBundle(options, model);
  const BundleAdjustmentSummary& summary = report->summary;
  if (!summary.ok) return Status::Error("refinement failed: " + summary.message);
  for (colmap::point3D_t id : summary.unobservable_points) {
    report->warnings.push_back("point " + std::to_string(id) +
                               " is unobservable (fewer than two distinct centres); left as is");
  }
  for (colmap::line3D_t id : summary.unobservable_lines) {
    report->warnings.push_back("line " + std::to_string(id) +
                               " is unobservable (fewer than two distinct centres); left as is");
  }
  model::UpdateLineExtents(model);
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
