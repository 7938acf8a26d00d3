#include "plucker/triangulation/plucker_correction.h"

#include <Eigen/Dense>
#include <cmath>

namespace plucker {

namespace {

// Below this, a = ū + v̄ or b = ū − v̄ is treated as zero (the input is at unit norm).
constexpr double kDegenerate = 1e-12;

// A unit vector orthogonal to `x`, chosen from the coordinate axis least aligned with it.
Eigen::Vector3d AnyOrthogonal(const Eigen::Vector3d& x) {
  Eigen::Index axis;
  x.cwiseAbs().minCoeff(&axis);
  return x.cross(Eigen::Vector3d::Unit(axis)).normalized();
}

}  // namespace

Vector6d LinaCorrection(const Vector6d& l_bar) {
  const Vector6d l = l_bar.normalized();
  const Eigen::Vector3d u = l.head<3>();
  const Eigen::Vector3d v = l.tail<3>();
  const Eigen::Vector3d a = u + v;
  const Eigen::Vector3d b = u - v;
  const double na = a.norm();
  const double nb = b.norm();
  Vector6d out;
  if (na > kDegenerate && nb > kDegenerate) {
    const Eigen::Vector3d ea = a / na;
    const Eigen::Vector3d eb = b / nb;
    out << 0.5 * (ea + eb), 0.5 * (ea - eb);
    return out;
  }
  // Eq. (18b): ū = ±v̄ with |ū| = 1/√2. Every L = √2(ūᵀd·d ; ±(ū − ūᵀd·d)), |d| = 1, is nearest.
  // d at 45° between ū and a fixed orthogonal axis gives |u| = |v| = 1/√2.
  const double sign = (nb <= kDegenerate) ? 1.0 : -1.0;   // b = 0 ⇔ ū = v̄.
  const Eigen::Vector3d ubar = (sign > 0 ? a : b) / 2.0;  // ū itself, from whichever of a, b is not zero.
  const Eigen::Vector3d e = ubar.normalized();
  const Eigen::Vector3d d = (e + AnyOrthogonal(e)).normalized();
  const Eigen::Vector3d along = ubar.dot(d) * d;
  out << std::sqrt(2.0) * along, sign * std::sqrt(2.0) * (ubar - along);
  return out.normalized();
}

Vector6d SvdCorrection(const Vector6d& l_bar) {
  Eigen::Matrix<double, 3, 2> C;
  C.col(0) = l_bar.head<3>();
  C.col(1) = l_bar.tail<3>();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<double, 3, 2> U = svd.matrixU().leftCols<2>();
  const Eigen::Matrix2d Z = svd.singularValues().asDiagonal() * svd.matrixV().transpose();
  // With w₁ = (c, s), w₂ = (−s, c): (w₁ᵀz₁)² + (w₂ᵀz₂)² = |T·(c, s)|², T = [z₁ᵀ; (z₂y, −z₂x)].
  Eigen::Matrix2d T;
  T << Z(0, 0), Z(1, 0), Z(1, 1), -Z(0, 1);
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd_t(T, Eigen::ComputeFullV);
  const Eigen::Vector2d w1 = svd_t.matrixV().col(0);
  const Eigen::Vector2d w2(-w1(1), w1(0));
  const double x = w1.dot(Z.col(0));
  const double y = w2.dot(Z.col(1));
  Vector6d out;
  out << x * (U * w1), y * (U * w2);
  return out.normalized();
}

}  // namespace plucker
