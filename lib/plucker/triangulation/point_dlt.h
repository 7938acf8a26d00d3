#pragma once

#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// The normalised homogeneous linear solution over all views (HZ §12.2 with the normalisation of
// point_problem.h): minimises the algebraic error, not the reprojection error. No iterations.
PointTriangulation TriangulatePointDlt(const std::vector<PointObservation>& views);

}  // namespace plucker
