#include "plucker/geometry/projective_camera.h"

#include <Eigen/Dense>

namespace plucker {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return s;
}

Eigen::Matrix3d Cofactor(const Eigen::Matrix3d& M) {
  // Columns of cof(M) are cross products of M's columns: then Mᵀ·cof(M) = det(M)·I.
  Eigen::Matrix3d cofactor;
  cofactor.col(0) = M.col(1).cross(M.col(2));
  cofactor.col(1) = M.col(2).cross(M.col(0));
  cofactor.col(2) = M.col(0).cross(M.col(1));
  return cofactor;
}

Matrix36d LineProjectionMatrix(const Matrix34d& P) {
  const Eigen::Matrix3d M = P.leftCols<3>();
  Matrix36d projection;
  projection << Cofactor(M), Skew(P.col(3)) * M;
  return projection;
}

Eigen::Vector4d CameraCenterHomogeneous(const Matrix34d& P) {
  Eigen::Vector4d center;
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix3d minor;
    int column = 0;
    for (int j = 0; j < 4; ++j) {
      if (j != i) minor.col(column++) = P.col(j);
    }
    center(i) = ((i % 2 == 0) ? 1.0 : -1.0) * minor.determinant();
  }
  return center;
}

Eigen::Vector3d CameraCenter(const Matrix34d& P) {
  // C = −M⁻¹p₄ with M⁻¹ = cof(M)ᵀ / det(M).
  const Eigen::Matrix3d cofactor = Cofactor(P.leftCols<3>());
  const double det = P.col(0).dot(cofactor.col(0));
  return -(cofactor.transpose() * P.col(3)) / det;
}

Eigen::Vector2d ProjectPoint(const Matrix34d& P, const Eigen::Vector3d& point) {
  return (P * point.homogeneous()).hnormalized();
}

Eigen::Vector3d ProjectLine(const Matrix34d& P, const PluckerLine& line) {
  const Eigen::Vector3d l = LineProjectionMatrix(P) * line.coords();
  return l / l.head<2>().norm();
}

}  // namespace plucker
