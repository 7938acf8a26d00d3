#include "plucker/triangulation/line_lin.h"

#include <Eigen/Eigenvalues>

#include "plucker/triangulation/plucker_correction.h"

namespace plucker {

Vector6d SolveLin(const Matrix6d& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(A);
  return SvdCorrection(eigen.eigenvectors().col(0));
}

LineTriangulation TriangulateLineLin(const std::vector<LineObservation>& views) {
  return TriangulateLineLin(views, LineTriangulationOptions());
}

LineTriangulation TriangulateLineLin(const std::vector<LineObservation>& views,
                                     const LineTriangulationOptions& options) {
  return TriangulateWith(views, options, [](const AlgebraicLineProblem& problem) {
    return MakeLineTriangulation(problem, SolveLin(problem.A));
  });
}

}  // namespace plucker
