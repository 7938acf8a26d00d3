#include "plucker/ceres/orthonormal_line_manifold.h"

#include <Eigen/Geometry>
#include <cmath>

namespace plucker {
namespace {

// A unit vector orthogonal to the unit vector `v`, chosen from the coordinate axis least aligned with
// it so that the choice is deterministic and well conditioned.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  Eigen::Index axis = 0;
  v.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  return (e - e.dot(v) * v).normalized();
}

// Hamilton product p ⊗ q, both (w, x, y, z).
void QuaternionProduct(const double* p, const double* q, double* pq) {
  pq[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
  pq[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
  pq[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
  pq[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
}

}  // namespace

bool PluckerToOrthonormal(const Vector6d& line, double* x) {
  const double norm = line.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  const Vector6d l = line / norm;
  Eigen::Vector3d m = l.head<3>();
  const Eigen::Vector3d d = l.tail<3>();
  const double d_norm = d.norm();
  Eigen::Matrix3d U;
  // Scale-relative threshold: below it the column is numerically undetermined.
  constexpr double kTiny = 1e-14;
  if (d_norm > kTiny) {
    U.col(1) = d / d_norm;
    m -= m.dot(U.col(1)) * U.col(1);
    const double m_norm = m.norm();
    U.col(0) = m_norm > kTiny ? Eigen::Vector3d(m / m_norm) : Perpendicular(U.col(1));
  } else {  // a line at infinity: only the moment is determined
    U.col(0) = m.normalized();
    U.col(1) = Perpendicular(U.col(0));
  }
  U.col(2) = U.col(0).cross(U.col(1));
  const Eigen::Quaterniond q(U);
  x[0] = q.w();
  x[1] = q.x();
  x[2] = q.y();
  x[3] = q.z();
  x[4] = std::atan2(d_norm, m.norm());
  return true;
}

bool OrthonormalLineManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  // q ⊗ exp(δ/2): right multiplication, U·exp([δ]ₓ) (δ is a rotation vector in U's own frame).
  const double angle = std::sqrt(delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]);
  double q_delta[4] = {1.0, 0.0, 0.0, 0.0};
  if (angle > 0.0) {
    const double s = std::sin(0.5 * angle) / angle;
    q_delta[0] = std::cos(0.5 * angle);
    q_delta[1] = s * delta[0];
    q_delta[2] = s * delta[1];
    q_delta[3] = s * delta[2];
  }
  QuaternionProduct(x, q_delta, x_plus_delta);
  x_plus_delta[4] = x[4] + delta[3];
  return true;
}

bool OrthonormalLineManifold::PlusJacobian(const double* x, double* jacobian) const {
  // d(q ⊗ (1, δ/2))/dδ at 0 = ½ [−vᵀ; w I + [v]ₓ] with q = (w, v).
  Eigen::Map<Eigen::Matrix<double, 5, 4, Eigen::RowMajor>> J(jacobian);
  const double w = x[0], a = x[1], b = x[2], c = x[3];
  J.setZero();
  J.block<4, 3>(0, 0) << -a, -b, -c,  //
      w, -c, b,                       //
      c, w, -a,                       //
      -b, a, w;
  J.block<4, 3>(0, 0) *= 0.5;
  J(4, 3) = 1.0;
  return true;
}

bool OrthonormalLineManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  // z = x* ⊗ y, δ = log(z) as a rotation vector. atan2 keeps the full angle range, so that
  // Plus(x, Minus(y, x)) returns y itself and not −y.
  const double x_conj[4] = {x[0], -x[1], -x[2], -x[3]};
  double z[4];
  QuaternionProduct(x_conj, y, z);
  const double s = std::sqrt(z[1] * z[1] + z[2] * z[2] + z[3] * z[3]);
  if (s > 0.0) {
    const double factor = 2.0 * std::atan2(s, z[0]) / s;
    y_minus_x[0] = factor * z[1];
    y_minus_x[1] = factor * z[2];
    y_minus_x[2] = factor * z[3];
  } else {
    // y = ±x exactly: zero, or a full turn (2π about any axis maps q to −q).
    y_minus_x[0] = z[0] < 0.0 ? 2.0 * M_PI : 0.0;
    y_minus_x[1] = 0.0;
    y_minus_x[2] = 0.0;
  }
  y_minus_x[3] = y[4] - x[4];
  return true;
}

bool OrthonormalLineManifold::MinusJacobian(const double* x, double* jacobian) const {
  // d(2·vec(x* ⊗ y))/dy at y = x = 2 [−v | w I − [v]ₓ].
  Eigen::Map<Eigen::Matrix<double, 4, 5, Eigen::RowMajor>> J(jacobian);
  const double w = x[0], a = x[1], b = x[2], c = x[3];
  J.setZero();
  J.block<3, 4>(0, 0) << -a, w, c, -b,  //
      -b, -c, w, a,                     //
      -c, b, -a, w;
  J.block<3, 4>(0, 0) *= 2.0;
  J(3, 4) = 1.0;
  return true;
}

}  // namespace plucker
