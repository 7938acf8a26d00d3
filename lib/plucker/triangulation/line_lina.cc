#include "plucker/triangulation/line_lina.h"

#include <Eigen/Eigenvalues>

#include "plucker/triangulation/plucker_correction.h"

namespace plucker {

Vector6d SolveLina(const Matrix6d& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(A);
  return LinaCorrection(eigen.eigenvectors().col(0));
}

LineTriangulation TriangulateLineLina(const std::vector<LineObservation>& views) {
  return TriangulateWith(views, [](const AlgebraicLineProblem& problem) {
    return MakeLineTriangulation(problem, SolveLina(problem.A));
  });
}

}  // namespace plucker
