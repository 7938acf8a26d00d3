#include "plucker/ceres/gauge_pose_manifold.h"

#include <algorithm>

namespace plucker {

bool GaugePoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  double d[6];
  std::copy(delta, delta + 6, d);
  d[held_] = 0.0;
  return pose_.Plus(x, d, x_plus_delta);
}

bool GaugePoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  if (!pose_.PlusJacobian(x, jacobian)) return false;
  for (int row = 0; row < 7; ++row) jacobian[row * 6 + held_] = 0.0;
  return true;
}

bool GaugePoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  if (!pose_.Minus(y, x, y_minus_x)) return false;
  y_minus_x[held_] = 0.0;
  return true;
}

bool GaugePoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  if (!pose_.MinusJacobian(x, jacobian)) return false;
  for (int col = 0; col < 7; ++col) jacobian[held_ * 7 + col] = 0.0;
  return true;
}

PoseGauge ChoosePoseGauge(const std::vector<colmap::image_t>& image_ids,
                          const std::map<colmap::image_t, Eigen::Vector3d>& centers,
                          const colmap::Reconstruction& model) {
  PoseGauge gauge;
  gauge.first = image_ids.front();
  gauge.second = gauge.first;
  double farthest = -1.0;
  for (const colmap::image_t image_id : image_ids) {
    const double distance = (centers.at(image_id) - centers.at(gauge.first)).norm();
    if (image_id != gauge.first && distance > farthest) {
      farthest = distance;
      gauge.second = image_id;
    }
  }
  const colmap::Image& image = model.images.at(gauge.second);
  const Eigen::Vector3d baseline_in_cam =
      image.cam_from_world.RotationMatrix() * (centers.at(gauge.second) - centers.at(gauge.first));
  Eigen::Index coordinate = 0;
  baseline_in_cam.cwiseAbs().maxCoeff(&coordinate);
  gauge.held_coordinate = static_cast<int>(coordinate);
  return gauge;
}

}  // namespace plucker
