#pragma once

#include "plucker/types.h"

namespace plucker {

// K = [0 I₃; I₃ 0], the matrix of the Klein quadric: LᵀKL = 2·mᵀd.
inline Matrix6d KleinMatrix() {
  Matrix6d K = Matrix6d::Zero();
  K.topRightCorner<3, 3>().setIdentity();
  K.bottomLeftCorner<3, 3>().setIdentity();
  return K;
}

// aᵀKb without forming K.
inline double KleinProduct(const Vector6d& a, const Vector6d& b) {
  return a.head<3>().dot(b.tail<3>()) + a.tail<3>().dot(b.head<3>());
}

// K·x: the halves of x swapped.
inline Vector6d KleinTimes(const Vector6d& x) {
  Vector6d y;
  y << x.tail<3>(), x.head<3>();
  return y;
}

// A − αK without forming K.
inline Matrix6d MinusAlphaKlein(const Matrix6d& A, double alpha) {
  Matrix6d M = A;
  M.topRightCorner<3, 3>().diagonal().array() -= alpha;
  M.bottomLeftCorner<3, 3>().diagonal().array() -= alpha;
  return M;
}

}  // namespace plucker
