#include "plucker/triangulation/smallest_eigenvector.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace plucker {

namespace {

constexpr int kMaxInverseIterations = 12;
constexpr double kMaxRate = 0.3;  // slower than this: the full eigensolver is cheaper and certain

Vector6d FullSolver(const Matrix6d& A) { return Eigen::SelfAdjointEigenSolver<Matrix6d>(A).eigenvectors().col(0); }

}  // namespace

Vector6d SmallestEigenvector(const Matrix6d& A) {
  const double trace = A.trace();
  if (!(trace > 0.0)) return FullSolver(A);
  Matrix6d shifted = A;
  shifted.diagonal().array() += 1e-12 * trace;
  const Eigen::LLT<Matrix6d> llt(shifted);
  if (llt.info() != Eigen::Success) return FullSolver(A);
  // Start from the smallest diagonal direction of the Cholesky factor's inverse: solving with e_k
  // where the pivot is smallest already leans towards the smallest eigenvector.
  Eigen::Index pivot;
  llt.matrixLLT().diagonal().minCoeff(&pivot);
  Vector6d x = Vector6d::Unit(pivot);
  x = llt.solve(x).normalized();
  double previous_step = 2.0;
  for (int iteration = 0; iteration < kMaxInverseIterations; ++iteration) {
    Vector6d next = llt.solve(x).normalized();
    if (next.dot(x) < 0.0) next = -next;
    const double step = (next - x).norm();
    x = next;
    const double rate = step / previous_step;
    if (step == 0.0 || (rate < kMaxRate && step * rate / (1.0 - rate) < 1e-15)) return x;
    if (iteration >= 3 && rate > kMaxRate) break;
    previous_step = step;
  }
  return FullSolver(A);
}

}  // namespace plucker
