#pragma once

#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// OPTa: the optimal algebraic line, min LᵀAL s.t. LᵀKL = 0, |L| = 1 (Wu et al. 2015, Eq. 7), for a
// symmetric positive semi-definite A, certified by its dual.
//
// Why the dual is exact: the joint numerical range {(LᵀAL, LᵀKL) : |L| = 1} of two quadratic forms on
// the unit sphere of R⁶ is convex (Brickman's theorem), so the problem has zero duality gap:
//   min { LᵀAL : LᵀKL = 0, |L| = 1 } = max_α g(α),  g(α) = λ_min(A − αK).
// g is concave with supergradient −v(α)ᵀKv(α) (v the unit minimum eigenvector): the maximiser is where
// the minimum eigenvector lies on the Klein quadric, which is a stationary point of the Lagrangian of
// Eq. (49) with multipliers (α, β = λ_min). All maximisers lie in |α| ≤ λ_max(A) − λ_min(A).
//
// SolveOpta first runs SolveOptaNewton (line_opta_newton.h): Newton on the Lagrange system from the
// smallest eigenvector of A, certified by a Cholesky factorisation of A − αK − βI (it proves g(α) ≥ the
// returned dual_bound). When that declines — a near-double λ_min (rank-deficient A, a kink of g), no
// convergence, or a stationary point that is not the minimum — it runs SolveOptaDual.
//
// SolveOptaDual: a safeguarded Newton iteration on h(α) = vᵀKv (nondecreasing) from α = 0, one full
// eigendecomposition per step, then the Klein point in the span of the two lowest eigenvectors at α*:
// this is the optimum when λ_min is simple and also when it is double at α* (h jumps there). Every g(α)
// it evaluates is a lower bound on the optimum, so the returned gap cost − max g is a certificate, not
// an estimate.
struct OptaSolution {
  Vector6d line = Vector6d::Zero();  // unit, on the Klein quadric
  double cost = 0.0;                 // LᵀAL
  double dual_bound = 0.0;           // a certified lower bound on the optimum; cost − dual_bound ≥ 0
  double alpha = 0.0;                // the multiplier of the Klein constraint at the optimum
  int iterations = 0;                // Newton steps (SolveOptaNewton) or eigendecompositions after the first
};

OptaSolution SolveOpta(const Matrix6d& A);
OptaSolution SolveOptaDual(const Matrix6d& A);
LineTriangulation TriangulateLineOpta(const std::vector<LineObservation>& views);
LineTriangulation TriangulateLineOpta(const std::vector<LineObservation>& views,
                                      const LineTriangulationOptions& options);
// The same on a problem already built (two views: TriangulateTwoViews), for callers that need the
// problem too (ML refinement) and should not build it twice. It does not
// check the solution against the camera centres: callers with the views run CheckAgainstCameraCenters.
LineTriangulation TriangulateLineOpta(const AlgebraicLineProblem& problem);

}  // namespace plucker
