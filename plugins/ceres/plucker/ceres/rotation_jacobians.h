#pragma once

// The rotation of ceres::UnitQuaternionRotatePoint, f(q, p) = p + 2w (v × p) + 2 (v (v·p) − |v|² p) for
// q = (w, v) (Hamilton, w first), as a matrix and with its derivative in q: what the analytic cost
// functions (line_reprojection_cost.h, point_reprojection_cost.h) chain through. Exact for any q — the
// derivative of the formula, not of the rotation — so that ambient Jacobians are right also off the unit
// sphere (Ceres differentiates in the ambient space, then projects onto the manifold's tangent space).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace plucker {
namespace internal {

inline Eigen::Matrix3d SkewMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// f(q, p) = R·p.
inline Eigen::Matrix3d RotationOfFormula(const double* q) {
  const Eigen::Vector3d v(q[1], q[2], q[3]);
  return Eigen::Matrix3d::Identity() + 2.0 * q[0] * SkewMatrix(v) +
         2.0 * (v * v.transpose() - v.squaredNorm() * Eigen::Matrix3d::Identity());
}

// ∂f(q, p)/∂q (3×4) at p.
inline Eigen::Matrix<double, 3, 4, Eigen::RowMajor> RotateDerivative(const double* q, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v(q[1], q[2], q[3]);
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> d;
  d.col(0) = 2.0 * v.cross(p);
  d.rightCols<3>() = -2.0 * q[0] * SkewMatrix(p) + 2.0 * v.dot(p) * Eigen::Matrix3d::Identity() +
                     2.0 * v * p.transpose() - 4.0 * p * v.transpose();
  return d;
}

}  // namespace internal
}  // namespace plucker
