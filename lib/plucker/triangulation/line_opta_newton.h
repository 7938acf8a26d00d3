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
// a successful Cholesky factorisation of M' = A − αK − (c − μ)I, μ = 16ε·s with s = trace A + |α|
// (≥ ‖A − αK‖₂ for positive semi-definite A, so ‖M'‖₂ ≤ 2s), proves λ_min(A − αK) ≥ c − μ − e. Here
// e = 84ε·s is twice the bound n(n+1)·u·‖M'‖₂ on that factorisation's backward error (Higham 2002,
// Thm. 10.3, with n = 6 and the unit roundoff u = ε/2), the rest covering the rounding in forming M'.
// So dual_bound = c − 100ε·s ≤ g(α) ≤ the optimum ≤ c: the line is optimal to within the reported gap
// (~2e-14 relative to trace A), whatever the start. A stationary point that is not the minimum
// (λ_min(A − αK) < c − μ − e) has no Cholesky factor there.
//
// It declines (an outcome other than kCertified; SolveOpta then runs SolveOptaDual) when: trace A is
// not positive or A is not finite; A + δI has no Cholesky factor (A is not positive semi-definite);
// inverse iteration does not reach a step of 1e-6 in 8 steps or converges at a measured rate ≥ 0.1 (a
// near-double λ_min, where the minimum eigenvector is ill-determined and the optimum may sit at a kink of
// the dual; with an exactly double one the iteration usually stalls at rounding noise, a rate near 1);
// Newton does not converge in 10 steps; or the certificate fails. Whichever start is accepted, only the
// certificate decides that the result is the minimum.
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
