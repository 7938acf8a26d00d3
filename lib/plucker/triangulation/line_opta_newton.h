#pragma once

#include "plucker/triangulation/line_opta.h"

namespace plucker {

// OPTa's fast path: Newton on the Lagrange system of min LᵀAL s.t. LᵀKL = 0, |L| = 1 (Wu et al. 2015,
// Eq. 49–50), F(L, α, β) = [(A − αK − βI)L; ½LᵀKL; ½(LᵀL − 1)] = 0, from the smallest eigenvector of A
// (α = 0), then certified through the dual by one Cholesky factorisation.
//
// Why: the dual iteration of SolveOptaDual needs a full 6×6 symmetric eigendecomposition per value of α
// (three on a typical track, ~2 µs each). Here the start costs one Cholesky factorisation and a few
// triangular solves (inverse iteration on A + δI, δ = 1e-12·trace A), each Newton step one 8×8 LU.
//
// Why the result is certified, not merely a stationary point: at the returned (L, α) with cost c = LᵀAL,
// a successful Cholesky factorisation of A − αK − (c − μ)I (μ = 16ε·s, s = trace A + |α| ≥ ‖A − αK‖₂
// for positive semi-definite A) proves λ_min(A − αK) ≥ c − μ − e, where e = 84ε·s bounds that
// factorisation's backward error (Higham, Thm. 10.3: (n+1)·n·ε·‖A − αK − (c − μ)I‖₂ with n = 6 and that
// norm ≤ 2s). So dual_bound = c − 100ε·s ≤ g(α) ≤ the optimum ≤ c: the line is optimal to within the
// reported gap (~2e-14 relative to trace A), whatever the start. A stationary point that is not the
// minimum (λ_min(A − αK) < c) fails the factorisation.
//
// Declines (returns false; `solution` then holds no certified result) and leaves the problem to
// SolveOptaDual when: trace A is not positive or A is not finite; A + δI has no Cholesky factor (A is not
// positive semi-definite); inverse iteration converges slowly (rate (λ₀+δ)/(λ₁+δ) ≥ 0.1: a near-double
// λ_min, e.g. rank-deficient A, where the minimum eigenvector is ill-determined and the optimum may sit
// at a kink of the dual); Newton does not converge in 10 steps; or the certificate fails.
enum class OptaNewtonOutcome {
  kCertified,
  kNotApplicable,  // trace, finiteness or factorisation of A + δI
  kSlowStart,      // near-double λ_min of A
  kNotConverged,   // Newton on the Lagrange system
  kNotCertified,   // a stationary point that the Cholesky test does not prove optimal
};

const char* ToString(OptaNewtonOutcome outcome);

// On kNotConverged `solution` is untouched; on kNotCertified it holds the uncertified stationary point
// (line, cost, alpha, iterations; dual_bound unset), for tests.
OptaNewtonOutcome SolveOptaNewton(const Matrix6d& A, OptaSolution* solution);

}  // namespace plucker
