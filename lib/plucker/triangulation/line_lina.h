#pragma once

#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// LINa (Wu et al. 2015, Table 1): the eigenvector of A's smallest eigenvalue, then the closed-form
// Plücker correction of Proposition 1 (plucker_correction.h). Same line as LIN (Lemma 1), cheaper.
Vector6d SolveLina(const Matrix6d& A);
LineTriangulation TriangulateLineLina(const std::vector<LineObservation>& views);
LineTriangulation TriangulateLineLina(const std::vector<LineObservation>& views,
                                      const LineTriangulationOptions& options);

}  // namespace plucker
