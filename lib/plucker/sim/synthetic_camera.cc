#include "plucker/sim/synthetic_camera.h"

#include <Eigen/Dense>

namespace plucker {

Matrix34d LookAtCamera(const Eigen::Vector3d& center, const Eigen::Vector3d& target, double focal, double width,
                       double height, const Eigen::Vector3d& up_hint) {
  const Eigen::Vector3d z = (target - center).normalized();
  Eigen::Vector3d x = z.cross(up_hint);
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitX());  // looking along the hint
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  Eigen::Matrix3d K;
  K << focal, 0.0, width / 2.0, 0.0, focal, height / 2.0, 0.0, 0.0, 1.0;
  Matrix34d Rt;
  Rt << R, -R * center;
  return K * Rt;
}

}  // namespace plucker
