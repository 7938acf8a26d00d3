#pragma once

// How well a line track's views determine its 3D line: the line counterpart of a point's triangulation
// angle, measured as the uncertainty the views leave in the line's least determined direction.
//
// Why: a line seen nearly end-on, from views whose back-projected planes are almost one plane, or by
// segments much shorter than the line, fits its segments to a fraction of a pixel while its depth or
// direction is almost free. In a joint adjustment such a line is a nearly flat block; on Strecha's
// scenes ~1 % of the mapped lines were of this kind and they stalled or slowed the cameras' solve
// (docs/ceres.md). steps::Refine keeps them out of the cameras' solve (plucker/steps/refine.h).
//
// Conventions.
// - The line is given by its 3D segment (p1, p2), world frame, p1 ≠ p2; only the segment's line and its
//   length matter (its midpoint c = (p1 + p2)/2 is the pivot, h = |p2 − p1|/2 its half length).
// - The residuals are those of the bundle adjuster's line cost: for every measured point x of every view
//   (LineObservation, pixel coordinates of P), the signed perpendicular distance in pixels from x to the
//   projection of the line, l = (P·p1) × (P·p2) normalised so that l₁² + l₂² = 1.
// - The line moves in metric coordinates δ = (a, b, α, β), all in world units: with unit e1, e2 ⟂ the
//   direction u = (p2 − p1)/|p2 − p1| (e2 = u × e1), the segment translates by a·e1 + b·e2 and rotates
//   about c so that p1 moves by −(α·e1 + β·e2) and p2 by +(α·e1 + β·e2) (to first order). So each
//   coordinate is how far an endpoint moves: depth and direction uncertainty in one unit.
// - information = JᵀJ, J the 4-column Jacobian of the residuals in δ at δ = 0. With independent noise
//   of 1 px on each residual, δ's covariance is information⁻¹; `sigma` = 1/√λ_min(information) is the
//   standard deviation along the least determined combination (world units per pixel of noise); depth
//   is the median distance from c to the views' camera centres, relative_sigma = sigma / depth.
//   Multiply by the residuals' noise (e.g. 0.35 px) for the expected error.
// - A view whose camera centre is on the line, or whose projection of the line has no direction, adds
//   nothing. With fewer than two useful views, or a rank-deficient information (e.g. every plane the
//   same), sigma and relative_sigma are +∞.

#include <Eigen/Core>
#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

struct LineConditioning {
  Eigen::Matrix4d information = Eigen::Matrix4d::Zero();
  double sigma = 0.0;           // world units per pixel of noise
  double depth = 0.0;           // world units
  double relative_sigma = 0.0;  // sigma / depth, per pixel of noise
  int views_used = 0;
};

LineConditioning MeasureLineConditioning(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                         const std::vector<LineObservation>& views);

}  // namespace plucker
