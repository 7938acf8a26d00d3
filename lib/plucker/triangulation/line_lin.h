#pragma once

#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// LIN (Bartoli & Sturm 2005): the eigenvector of A's smallest eigenvalue (the unconstrained algebraic
// minimiser, Eq. 8), then the SVD Plücker correction onto the Klein quadric.
Vector6d SolveLin(const Matrix6d& A);
LineTriangulation TriangulateLineLin(const std::vector<LineObservation>& views);
LineTriangulation TriangulateLineLin(const std::vector<LineObservation>& views,
                                     const LineTriangulationOptions& options);

}  // namespace plucker
