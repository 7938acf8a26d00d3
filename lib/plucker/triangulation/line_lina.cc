#include "plucker/triangulation/line_lina.h"

#include "plucker/triangulation/plucker_correction.h"
#include "plucker/triangulation/smallest_eigenvector.h"

namespace plucker {

Vector6d SolveLina(const Matrix6d& A) { return LinaCorrection(SmallestEigenvector(A)); }

LineTriangulation TriangulateLineLina(const std::vector<LineObservation>& views) {
  return TriangulateLineLina(views, LineTriangulationOptions());
}

LineTriangulation TriangulateLineLina(const std::vector<LineObservation>& views,
                                      const LineTriangulationOptions& options) {
  return TriangulateWith(views, options, [](const AlgebraicLineProblem& problem) {
    return MakeLineTriangulation(problem, SolveLina(problem.A));
  });
}

}  // namespace plucker
