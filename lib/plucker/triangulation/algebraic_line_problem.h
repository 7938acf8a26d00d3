#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/geometry/plucker_line.h"
#include "plucker/triangulation/line_triangulation_result.h"
#include "plucker/types.h"

namespace plucker {

// One view of a line track: the camera, its image size (for the normalisation), and measured points on
// the image line. A segment observation contributes its two endpoints; a point-set observation all its
// points. Pixel coordinates are those of P.
struct LineObservation {
  Matrix34d P = Matrix34d::Zero();
  double width = 0.0;
  double height = 0.0;
  std::vector<Eigen::Vector2d> points;
};

// The algebraic cost a(L) = LᵀAL of Wu et al. (2015, Eq. 6), defined so that it is reproducible: the
// paper leaves the scaling open and neither the unit-norm constraint nor the algebraic error is
// invariant to the world frame. plucker fixes it as follows.
//  1. Per track, the world similarity T (X_world = T·X_norm = scale·X_norm + center) that moves the
//     centroid of the track's camera centres to the origin and their mean distance from it to 1.
//  2. Per view of width w and height h, s = max(w, h)/2 and N = [1/s 0 −w/(2s); 0 1/s −h/(2s); 0 0 1].
//  3. Each view's line projection matrix is computed from N·P·T and scaled to unit Frobenius norm; the
//     measurements are the normalised homogeneous points N·x.
//  A = Σᵢ 𝒫ᵢᵀ (Σⱼ xᵢⱼ xᵢⱼᵀ) 𝒫ᵢ. LIN, LINa and OPTa solve min LᵀAL s.t. LᵀKL = 0, |L| = 1 in that
//  frame; ToWorld() maps the solution back.
struct AlgebraicLineProblem {
  Matrix6d A = Matrix6d::Zero();
  int num_views = 0;
  // Back-projection planes (normalised frame) of the least-squares image lines of the first two views.
  // With two views the algebraic problem is degenerate — every line through either camera centre that
  // lies in the other view's plane has zero cost, and the noise cannot break the tie — so all algebraic
  // methods return the intersection of these planes instead: the unique line whose images are the two
  // fitted lines, which is what the algebraic minimiser tends to as the views become three or more.
  Eigen::Vector4d first_planes[2];
  double scale = 1.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();

  PluckerLine ToWorld(const PluckerLine& line_in_norm) const {
    return TransformLine(line_in_norm, scale, center);
  }
  // The inverse of ToWorld: a world line expressed in the normalised frame, unit norm.
  PluckerLine ToNormalized(const PluckerLine& line_in_world) const;
};

// Builds the problem. Returns kOk, or a status whose message names the view at fault: fewer than two
// views, non-finite input, a view with fewer than two distinct points (it saw the line as a point, as
// when the line passes through its centre), coincident camera centres, or a camera at infinity.
TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views,
                                              AlgebraicLineProblem* problem, std::string* message);

}  // namespace plucker

namespace plucker {

// Packs a normalised-frame solution into a result: cost LᵀAL and Klein residual in the normalised frame,
// the line mapped to the world frame. Reports kFailed rather than returning a non-finite line.
LineTriangulation MakeLineTriangulation(const AlgebraicLineProblem& problem, const Vector6d& line_in_norm);

// Two views: the intersection of the back-projected least-squares planes (see first_planes).
LineTriangulation TriangulateTwoViews(const AlgebraicLineProblem& problem);

// Runs `solve` (Matrix6d A → normalised-frame line in `result`) on the problem built from `views`.
template <typename Solver>
LineTriangulation TriangulateWith(const std::vector<LineObservation>& views, Solver&& solve) {
  AlgebraicLineProblem problem;
  LineTriangulation result;
  result.status = BuildAlgebraicLineProblem(views, &problem, &result.message);
  if (result.status != TriangulationStatus::kOk) return result;
  if (problem.num_views == 2) return TriangulateTwoViews(problem);
  return solve(problem);
}

}  // namespace plucker
