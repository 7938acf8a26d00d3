#pragma once

// Step: refine a model in place with the Ceres bundle adjuster (plucker/ceres/bundle_adjuster.h).
//
// Stages (StageProgress): "refine", counting solver iterations out of options.max_iterations.
//
// Example:
//   BundleAdjustmentOptions options;               // the CLI's defaults: poses and intrinsics held
//   options.constant_poses = false;
//   steps::RefineReport report;
//   Status status = steps::Refine(options, &model, &report);
//   if (!status.ok()) std::cerr << status.message() << "\n";   // refused or failed: model untouched
//   std::cerr << report.summary.Report();

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/steps/stage_progress.h"

namespace plucker {
namespace steps {

struct RefineReport {
  BundleAdjustmentSummary summary;
  // Points and lines seen from fewer than two distinct centres, left as they were, one message each.
  std::vector<std::string> warnings;
};

// Runs the adjuster; afterwards the lines' extents follow their observations again (poses and lines
// moved). An error, with the model untouched, when the adjuster refuses the model or Ceres fails.
Status Refine(const BundleAdjustmentOptions& options, colmap::Reconstruction* model, RefineReport* report,
              const StageProgress& progress = {});

}  // namespace steps
}  // namespace plucker
