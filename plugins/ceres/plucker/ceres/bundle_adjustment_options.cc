#include "plucker/ceres/bundle_adjustment_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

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

ResidualLoss AutomaticLoss() { return ResidualLoss{RobustLoss::kCauchy, 1.0, true}; }

bool ParseResidualLoss(const std::string& text, ResidualLoss* loss, std::string* error) {
  if (text == "auto") {
    *loss = AutomaticLoss();
    return true;
  }
  ResidualLoss parsed;
  const size_t colon = text.find(':');
  if (!ParseRobustLoss(text.substr(0, colon), &parsed.loss)) {
    *error = "must be auto, none, huber[:PX] or cauchy[:PX], got '" + text + "'";
    return false;
  }
  if (colon != std::string::npos) {
    const std::string scale = text.substr(colon + 1);
    char* end = nullptr;
    parsed.scale_px = std::strtod(scale.c_str(), &end);
    if (scale.empty() || *end != '\0' || !(parsed.scale_px > 0.0) || !std::isfinite(parsed.scale_px)) {
      *error = "the loss scale must be a positive number of pixels, got '" + scale + "' in '" + text + "'";
      return false;
    }
  }
  *loss = parsed;
  return true;
}

namespace {
// %.17g reads back to the same double.
std::string ExactDecimal(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}
}  // namespace

std::string ResidualLossSpec(const ResidualLoss& loss) {
  if (loss.automatic) return "auto";
  switch (loss.loss) {
    case RobustLoss::kNone: return "none";
    case RobustLoss::kHuber: return "huber:" + ExactDecimal(loss.scale_px);
    case RobustLoss::kCauchy: return "cauchy:" + ExactDecimal(loss.scale_px);
  }
  return "none";
}

ResidualLoss SharedLoss(const BundleAdjustmentOptions& options) {
  return ResidualLoss{options.loss, options.loss_scale_px, options.loss_automatic};
}

void SetSharedLoss(const ResidualLoss& loss, BundleAdjustmentOptions* options) {
  options->loss = loss.loss;
  options->loss_scale_px = loss.scale_px;
  options->loss_automatic = loss.automatic;
}

ResidualLoss PointLoss(const BundleAdjustmentOptions& options) {
  return options.point_loss ? *options.point_loss : SharedLoss(options);
}

ResidualLoss LineLoss(const BundleAdjustmentOptions& options) {
  return options.line_loss ? *options.line_loss : SharedLoss(options);
}

bool AutomaticLossIsPlain(const BundleAdjustmentOptions& options) {
  return options.constant_poses && HoldsAllIntrinsics(options);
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
