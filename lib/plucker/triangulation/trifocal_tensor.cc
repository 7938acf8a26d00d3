#include "plucker/triangulation/trifocal_tensor.h"

#include <Eigen/LU>

namespace plucker {

namespace {

// The 2×4 matrix of `p` without row i.
Eigen::Matrix<double, 2, 4> WithoutRow(const Matrix34d& p, int i) {
  Eigen::Matrix<double, 2, 4> out;
  out.row(0) = p.row(i == 0 ? 1 : 0);
  out.row(1) = p.row(i == 2 ? 1 : 2);
  return out;
}

int LeviCivita(int i, int j, int k) {
  if (i == j || j == k || i == k) return 0;
  return ((j - i + 3) % 3 == 1) ? 1 : -1;
}

}  // namespace

TrifocalTensor TrifocalTensorFromCameras(const Matrix34d& a, const Matrix34d& b, const Matrix34d& c) {
  TrifocalTensor t;
  for (int i = 0; i < 3; ++i) {
    Eigen::Matrix4d m;
    m.topRows<2>() = WithoutRow(a, i);
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    for (int q = 0; q < 3; ++q) {
      m.row(2) = b.row(q);
      for (int r = 0; r < 3; ++r) {
        m.row(3) = c.row(r);
        t[i](q, r) = sign * m.determinant();
      }
    }
  }
  return t;
}

Eigen::Matrix3d FundamentalFromCameras(const Matrix34d& a, const Matrix34d& b) {
  Eigen::Matrix3d f;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix4d m;
      m.topRows<2>() = WithoutRow(a, i);
      m.bottomRows<2>() = WithoutRow(b, j);
      f(j, i) = (((i + j) % 2 == 0) ? 1.0 : -1.0) * m.determinant();
    }
  }
  return f;
}

Eigen::Matrix3d TrilinearConstraintContracted(const Eigen::Matrix3d& a, const Eigen::Vector3d& y,
                                              const Eigen::Vector3d& z) {
  Eigen::Matrix3d out;
  for (int p = 0; p < 3; ++p) {
    const int p1 = (p + 1) % 3;
    const int p2 = (p + 2) % 3;
    for (int q = 0; q < 3; ++q) {
      const int q1 = (q + 1) % 3;
      const int q2 = (q + 2) % 3;
      out(p, q) = a(p1, q1) * y(p2) * z(q2) - a(p2, q1) * y(p1) * z(q2) - a(p1, q2) * y(p2) * z(q1) +
                  a(p2, q2) * y(p1) * z(q1);
    }
  }
  return out;
}

Eigen::Matrix3d TrilinearConstraint(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                    const Eigen::Vector3d& z) {
  const Eigen::Matrix3d a = x(0) * t[0] + x(1) * t[1] + x(2) * t[2];
  return TrilinearConstraintContracted(a, y, z);
}

Eigen::Matrix3d TrilinearConstraintNaive(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                         const Eigen::Vector3d& z) {
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              for (int m = 0; m < 3; ++m)
                out(p, q) += LeviCivita(l, j, p) * LeviCivita(m, k, q) * t[i](l, m) * x(i) * y(j) * z(k);
  return out;
}

}  // namespace plucker

namespace plucker {

namespace {

void Store(const Eigen::Matrix3d& m, double* out) {
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) out[3 * p + q] = m(p, q);
}

}  // namespace

void LinearizeTrilinear(const TrifocalTensor& t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, TrilinearValues* values, TrilinearJacobian* jacobian) {
  const Eigen::Matrix3d contracted = a(0) * t[0] + a(1) * t[1] + a(2) * t[2];
  Store(TrilinearConstraintContracted(contracted, b, c), values->data());
  const Eigen::Vector3d e0 = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitY();
  Store(TrilinearConstraintContracted(t[0], b, c), jacobian->col(0).data());
  Store(TrilinearConstraintContracted(t[1], b, c), jacobian->col(1).data());
  Store(TrilinearConstraintContracted(contracted, e0, c), jacobian->col(2).data());
  Store(TrilinearConstraintContracted(contracted, e1, c), jacobian->col(3).data());
  Store(TrilinearConstraintContracted(contracted, b, e0), jacobian->col(4).data());
  Store(TrilinearConstraintContracted(contracted, b, e1), jacobian->col(5).data());
}

}  // namespace plucker
