#include "plucker/steps/refinement_policy.h"

#include "plucker/ceres/cost_functions.h"

namespace plucker {
namespace steps {

std::string NoOpRefinementReason(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model,
                                 bool points_at_optimum, bool lines_at_optimum) {
  if (!options.constant_poses || !HoldsAllIntrinsics(options)) return "";
  // A robust loss re-weighs each point's and line's own observations, so it can move them; a line weight
  // (one factor over a whole line's residuals) cannot.
  // (An automatic loss is the plain one here: the cameras are held.)
  const auto robust = [](const ResidualLoss& loss) { return loss.loss != RobustLoss::kNone && !loss.automatic; };
  if (robust(PointLoss(options)) || robust(LineLoss(options)) || options.weight_lines_by_length) {
    return "";
  }
  const bool has_points = !model.points3D.empty();
  const bool has_lines = !model.lines3D.empty();
  if (has_points && !points_at_optimum) return "";
  if (has_lines && !lines_at_optimum) return "";
  if (has_points) {
    for (const auto& [id, camera] : model.cameras) {
      if (!plucker::internal::IsUndistortedModel(camera.model_id)) return "";
    }
  }
  return "poses and intrinsics are fixed, so every point and line is its own problem, and each is already at "
         "its reprojection-error minimum (" +
         std::string(has_points ? "points from an optimal method" : "no points") + ", " +
         (has_lines ? "lines from ml" : "no lines") + ")";
}

}  // namespace steps
}  // namespace plucker
