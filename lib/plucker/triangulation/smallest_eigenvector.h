#pragma once

#include "plucker/types.h"

namespace plucker {

// The unit eigenvector of the smallest eigenvalue of a symmetric positive semi-definite 6×6 matrix
// (the first step of LIN and LINa, Eq. 8).
//
// Why not just Eigen's SelfAdjointEigenSolver: it tridiagonalises and computes the whole spectrum,
// ~1.5 µs, the largest single cost of LINa. Inverse iteration on A + δI (δ = 1e-12·trace A keeps the
// Cholesky factor defined when A is singular, and does not move eigenvectors) costs one 6×6 Cholesky
// and a few triangular solves. It converges at the rate r = (λ₀+δ)/(λ₁+δ); the iteration estimates r
// from successive steps and stops when the predicted remaining error is below 1e-15. When r is not
// small (a near-double λ₀, where the eigenvector is ill-determined anyway) or the factorisation fails,
// it falls back to the full eigensolver, so the result is always the smallest eigenvector to rounding.
Vector6d SmallestEigenvector(const Matrix6d& A);

}  // namespace plucker
