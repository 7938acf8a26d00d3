#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// Two-view optimal correction (Kanatani, Sugaya & Niitsuma 2008): the orthogonal projection of the
// two observations onto the epipolar manifold x̂₁ᵀF x̂₀ = 0 in scaled coordinates, iterated as
//   x̂ ← x − J⁺(F(x̂) + J·x̃),  x̃ = x − x̂,
// with the single epipolar constraint (J is 1×4), then X from the consistent corrected points. The
// result minimises the reprojection error (the same optimum as Hartley–Sturm). Exactly two views.
PointTriangulation TriangulatePointTwoView(const std::vector<PointObservation>& views);

// The pair of views (indices, first < second) whose viewing rays — from each camera centre through its
// observation — meet at the largest angle (the largest sine, up to 90°): the best-conditioned pair for
// a two-view method on a longer track. Requires at least two views with finite, non-singular cameras.
std::pair<int, int> BestConditionedViewPair(const std::vector<PointObservation>& views);

struct PointProblem;
// The same on a built problem; used by the trifocal method at M = 2. `corrected` (optional) receives
// the corrected points in pixels.
PointTriangulation TriangulatePointTwoView(const std::vector<PointObservation>& views, const PointProblem& problem,
                                           std::vector<Eigen::Vector2d>* corrected);

}  // namespace plucker
