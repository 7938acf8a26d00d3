#pragma once

// Solutions that are artefacts of the camera centres, and what every line method does about them.
//
// Why: the algebraic cost LᵀAL sums, per view, the measured points' residuals to the projection 𝒫ᵢL of
// the line. That projection vanishes when L passes through view i's centre, so such a line is not
// measured by that view at all. When all centres lie on one line — a camera moving straight (video:
// sideways, forward, along its optical axis) — that line, the camera path, passes through every centre
// and has zero cost, exactly, with or without noise: it ties with (noise-free) or beats (noisy) the true
// line, and LIN/LINa/OPTa return it or a mixture of it. Wu et al. (2015) assume views in general
// position; plucker does not.
//
// What (CheckAgainstCameraCenters, run by every method on its own solution; `ml` starts from OPTa's):
//  - A solution within kCenterClearance of a camera centre (normalised frame: the centres' mean distance
//    from their centroid is 1) is not a solution and is replaced.
//  - When the centres are (nearly) collinear (AlgebraicLineProblem::PathDeviation() < kNearlyCollinear,
//    three views or more), the path-excluded solution competes: the algebraic optimum with the path
//    factored out (PathExcludedLine), exact on noise-free data with exactly collinear centres.
//  - A solution through a centre with no path-excluded replacement: the intersection of the two most
//    non-parallel back-projected planes (BestPlanePairLine).
//  Among the candidates clear of every centre, the one with the least reprojection error (the sum of
//  squared perpendicular pixel distances of the measured points, the ML objective) is kept; if it is not
//  the method's own solution, LineTriangulation::note says so. If none is clear, the track is kDegenerate.
// Tracks whose back-projected planes are all (nearly) one plane — the line coplanar with the camera
// centres, which a collinear path makes common — are kDegenerate before any of this, from
// BuildAlgebraicLineProblem (LineTriangulationOptions::min_plane_angle_deg).
// Cost on a track in general position: one pass over the views (a cross product and a compare each).

#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// A line closer than this to a camera centre (normalised units) passes through it.
constexpr double kCenterClearance = 1e-6;
// Centres closer than this to their path (normalised units) are treated as (nearly) collinear.
constexpr double kNearlyCollinear = 0.05;

// The smallest distance from a normalised-frame line to a camera centre of the problem (normalised
// units: the centres' mean distance from their centroid is 1), and the view it belongs to.
double NearestCenterDistance(const AlgebraicLineProblem& problem, const Vector6d& line_in_norm, int* view);

// The path-excluded solution (normalised frame). With T = (0; e) the camera path (through the origin of
// the normalised frame along problem.path_direction), every line is x + c·T with x ⊥ T, and when the
// centres are collinear A·T = 0, so the cost of x + c·T is xᵀAx whatever c: the least-cost x is the
// smallest eigenvector of A restricted to T⊥, and c follows from the Klein constraint,
// c = −xᵀKx / (2·xᵀKT). Normalising by |x| rather than |x + c·T| is what keeps the solution away from
// T. False when xᵀKT ≈ 0: the line is coplanar with the path, and c is undetermined.
bool PathExcludedLine(const AlgebraicLineProblem& problem, Vector6d* line_in_norm);

// The intersection of the two views' back-projected least-squares planes at the largest angle
// (normalised frame).
Vector6d BestPlanePairLine(const std::vector<LineObservation>& views, const AlgebraicLineProblem& problem);

// Σ over views and measured points of the squared perpendicular distance (pixels of each view's P) to
// the image of the world line; +∞ if the line passes through a centre (its image is undefined).
double LineReprojectionCost(const std::vector<LineObservation>& views, const PluckerLine& line_in_world);

}  // namespace plucker
