#pragma once

#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// Maximum likelihood by Levenberg–Marquardt over X (3 parameters, normalised frame) on the reprojection
// error in scaled coordinates (pixels / f0, the trifocal method's E), started from the DLT solution.
// A local method: it finds the optimum the trifocal correction finds when started in its basin, which
// is what the cross-check relies on. O(M) per iteration.
PointTriangulation TriangulatePointMl(const std::vector<PointObservation>& views);

}  // namespace plucker
