#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// Reference implementation of the multiview optimal correction exactly as in the paper (§6.2): all
// 9(M − 2) trilinear constraints, the dense Jacobian J (9(M − 2) × 2M) and its pseudoinverse
// truncated to rank 2M − 3 by an SVD, O(M³) per iteration. Same iteration, stopping rule and outputs as
// TriangulatePointTrifocal (point_trifocal.h), which it exists to check. Not for production use.
PointTriangulation TriangulatePointTrifocalDense(const std::vector<PointObservation>& views);

PointTriangulation TriangulatePointTrifocalDense(const std::vector<PointObservation>& views,
                                                 std::vector<Eigen::Vector2d>* corrected);

}  // namespace plucker
