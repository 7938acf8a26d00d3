#include "plucker/ceres/bundle_adjustment_options.h"

#include "plucker/colmap/sensor/camera_models.h"

namespace plucker {

bool ParseRobustLoss(const std::string& name, RobustLoss* loss) {
  if (name == "none") *loss = RobustLoss::kNone;
  else if (name == "huber") *loss = RobustLoss::kHuber;
  else if (name == "cauchy") *loss = RobustLoss::kCauchy;
  else return false;
  return true;
}

bool ParseLinearSolver(const std::string& name, std::optional<ceres::LinearSolverType>* solver) {
  if (name == "auto") solver->reset();
  else if (name == "sparse_schur") *solver = ceres::SPARSE_SCHUR;
  else if (name == "dense_schur") *solver = ceres::DENSE_SCHUR;
  else if (name == "iterative_schur") *solver = ceres::ITERATIVE_SCHUR;
  else return false;
  return true;
}

ResidualLoss PointLoss(const BundleAdjustmentOptions& options) {
  return options.point_loss ? *options.point_loss : ResidualLoss{options.loss, options.loss_scale_px};
}

ResidualLoss LineLoss(const BundleAdjustmentOptions& options) {
  return options.line_loss ? *options.line_loss : ResidualLoss{options.loss, options.loss_scale_px};
}

bool HoldsAllIntrinsics(const BundleAdjustmentOptions& options) {
  return options.constant_intrinsics ||
         !(options.refine_focal_length || options.refine_principal_point || options.refine_extra_params);
}

std::vector<int> ConstantIntrinsics(int model_id, const BundleAdjustmentOptions& options) {
  const int num_params = colmap::CameraModelNumParams(model_id);
  const int num_focal = colmap::CameraModelNumFocalParams(model_id);
  std::vector<int> constant;
  for (int i = 0; i < num_params; ++i) {
    const bool refined = options.constant_intrinsics ? false
                         : i < num_focal             ? options.refine_focal_length
                         : i < num_focal + 2         ? options.refine_principal_point
                                                     : options.refine_extra_params;
    if (!refined) constant.push_back(i);
  }
  return constant;
}

}  // namespace plucker
