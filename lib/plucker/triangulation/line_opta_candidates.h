#pragma once

#include <string>
#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// The paper's characterisation of OPTa (Wu et al. 2015, Eq. 50, Table 2 step (b), Table 3 step (c)):
// enumerate every real stationary point (L, α, β) of the Lagrangian
//   (A − αK − βI)L = 0,  LᵀKL = 0,  LᵀL = 1
// and select the one of least cost LᵀAL = β.
//
// Method (not the paper's homotopy continuation). In the eigenbasis of K, p = (u+v)/√2, q = (u−v)/√2,
// A becomes B and the shift αK + βI becomes diag(s·I₃, t·I₃) with s = β + α, t = β − α. So
//   G(s, t) = det(B − diag(sI₃, tI₃))
// has bidegree (3, 3); its coefficients are sums of principal minors of B. By Jacobi's formula, on
// G = 0 the null vector (p; q) has |p|² ∝ −∂G/∂s and |q|² ∝ −∂G/∂t, so the Klein constraint |p| = |q|
// becomes H = ∂G/∂s − ∂G/∂t = 0. Two curves of bidegree (3, 3) meet in at most 18 points (the paper's
// bounds are 64 and 60). The resultant of G and H in t is a 6×6 Sylvester matrix cubic in s, solved as
// an 18×18 generalised eigenproblem; each real root s, with the real roots t of G(s, ·), seeds a Newton
// polish of the full Lagrange system (so do eigenpairs on a grid of α, as a safety net), and converged,
// distinct points form the candidate set.
// An offline cross-check for the dual solver of line_opta.h: ~100× slower, not for production.
struct OptaCandidate {
  Vector6d line = Vector6d::Zero();  // unit; the sign is arbitrary (±L is one stationary point)
  double alpha = 0.0;
  double beta = 0.0;  // = LᵀAL
};

struct OptaCandidates {
  bool ok = false;
  std::string message;
  std::vector<OptaCandidate> candidates;
};

OptaCandidates EnumerateOptaCandidates(const Matrix6d& A);

// Table 2 (b): the candidate of least cost. Requires a non-empty set.
const OptaCandidate& SelectBestCandidate(const OptaCandidates& candidates);

// OPTa by enumeration (method name "opta-enum").
LineTriangulation TriangulateLineOptaEnumerate(const std::vector<LineObservation>& views);
LineTriangulation TriangulateLineOptaEnumerate(const std::vector<LineObservation>& views,
                                               const LineTriangulationOptions& options);

}  // namespace plucker
