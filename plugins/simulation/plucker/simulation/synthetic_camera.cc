#include "plucker/simulation/synthetic_camera.h"

#include <Eigen/Geometry>

namespace plucker {
namespace simulation {

colmap::Rigid3d LookAtPose(const Eigen::Vector3d& center, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - center).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitX());  // looking along `up`
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  colmap::Rigid3d pose;
  pose.rotation = Eigen::Quaterniond(R);
  pose.translation = -R * center;
  return pose;
}

std::vector<double> DefaultCameraParams(int model_id, double focal, double width, double height) {
  const double cx = width / 2, cy = height / 2;
  switch (model_id) {
    case 0: return {focal, cx, cy};
    case 1: return {focal, focal * 1.01, cx, cy};
    case 2: return {focal, cx, cy, 0.02};
    case 3: return {focal, cx, cy, 0.02, -0.005};
    case 4: return {focal, focal * 1.01, cx, cy, 0.02, -0.005, 0.001, -0.0005};
    case 5: return {focal, focal, cx, cy, 0.01, -0.002, 0.0005, -0.0001};
    case 6: return {focal, focal, cx, cy, 0.02, -0.005, 0.001, -0.0005, 0.001, 0.005, -0.001, 0.0002};
    case 7: return {focal, focal, cx, cy, 0.3};
    case 8: return {focal, cx, cy, 0.01};
    case 9: return {focal, cx, cy, 0.01, -0.002};
    default: return {focal, focal, cx, cy, 0.01, -0.002, 0.0005, -0.0001, 0.0002, -0.0001, 0.0003, -0.0002};
  }
}

}  // namespace simulation
}  // namespace plucker
