#include "plucker/triangulation/line_opta_newton.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/plucker_correction.h"

namespace plucker {

namespace {

using LagrangeVector = Eigen::Matrix<double, 8, 1>;  // (L, α, β)
using LagrangeMatrix = Eigen::Matrix<double, 8, 8>;

constexpr double kMachineEps = std::numeric_limits<double>::epsilon();
// Inverse iteration stops at this step size: Newton squares the error from there on.
constexpr double kStartTolerance = 1e-6;
constexpr int kMaxStartSteps = 8;
// Slower than this, λ_min of A is nearly double: the dual solver handles that case (see the header).
constexpr double kMaxStartRate = 0.1;
constexpr int kMaxLagrangeSteps = 10;
// A step this small (trace-normalised units) leaves an error of its square: the last bits.
constexpr double kLagrangeTolerance = 1e-8;

// The smallest eigenvector of A at trace 1 (unit, to ~kStartTolerance) by inverse iteration on A + δI,
// δ = 1e-12. Fails, saying why in `failure`, with kNotApplicable if A + δI has no Cholesky factor and
// kSlowStart if the iteration converges at a rate ≥ kMaxStartRate.
bool StartingEigenvector(const Matrix6d& A, Vector6d* v, OptaNewtonOutcome* failure) {
  *failure = OptaNewtonOutcome::kSlowStart;
  Matrix6d shifted = A;
  shifted.diagonal().array() += 1e-12;
  const Eigen::LLT<Matrix6d> llt(shifted);
  if (llt.info() != Eigen::Success) {
    *failure = OptaNewtonOutcome::kNotApplicable;
    return false;
  }
  // Solving with the unit vector of the smallest Cholesky pivot already leans towards the eigenvector.
  Eigen::Index pivot;
  llt.matrixLLT().diagonal().minCoeff(&pivot);
  Vector6d x = llt.solve(Vector6d::Unit(pivot)).normalized();
  double previous_step = 2.0;
  for (int iteration = 0; iteration < kMaxStartSteps; ++iteration) {
    Vector6d next = llt.solve(x).normalized();
    if (next.dot(x) < 0.0) next = -next;
    const double step = (next - x).norm();
    x = next;
    // The step shrinks by the rate each time: two steps measure it. (An exact eigenvector, step 0, is
    // accepted: the certificate decides whether its eigenvalue is the smallest.)
    const double rate = previous_step > 0.0 ? step / previous_step : 0.0;
    if (iteration >= 1 && !(rate < kMaxStartRate)) return false;
    if (iteration >= 1 && step < kStartTolerance) {
      *v = x;
      return true;
    }
    previous_step = step;
  }
  return false;
}

// One Newton step on F(L, α, β) for the trace-normalised A; returns the step's norm (infinite if the
// Jacobian is singular).
double LagrangeNewtonStep(const Matrix6d& A, LagrangeVector* z) {
  const Vector6d L = z->head<6>();
  const Vector6d KL = KleinTimes(L);
  Matrix6d M = MinusAlphaKlein(A, (*z)(6));
  M.diagonal().array() -= (*z)(7);
  LagrangeVector F;
  F << M * L, 0.5 * L.dot(KL), 0.5 * (L.squaredNorm() - 1.0);
  LagrangeMatrix J = LagrangeMatrix::Zero();
  J.topLeftCorner<6, 6>() = M;
  J.block<6, 1>(0, 6) = -KL;
  J.block<6, 1>(0, 7) = -L;
  J.block<1, 6>(6, 0) = KL.transpose();
  J.block<1, 6>(7, 0) = L.transpose();
  const LagrangeVector step = J.partialPivLu().solve(F);
  *z -= step;
  return z->allFinite() ? step.norm() : std::numeric_limits<double>::infinity();
}

// The certificate of the header: a Cholesky factor of A − αK − (cost − μ)I proves the returned bound.
bool CertifiedDualBound(const Matrix6d& A, double trace, double alpha, double cost, double* bound) {
  const double s = trace + std::abs(alpha);
  Matrix6d M = MinusAlphaKlein(A, alpha);
  M.diagonal().array() -= cost - 16.0 * kMachineEps * s;
  if (Eigen::LLT<Matrix6d>(M).info() != Eigen::Success) return false;
  *bound = cost - 100.0 * kMachineEps * s;
  return true;
}

}  // namespace

const char* ToString(OptaNewtonOutcome outcome) {
  switch (outcome) {
    case OptaNewtonOutcome::kCertified: return "certified";
    case OptaNewtonOutcome::kNotApplicable: return "not applicable";
    case OptaNewtonOutcome::kSlowStart: return "slow start";
    case OptaNewtonOutcome::kNotConverged: return "not converged";
    case OptaNewtonOutcome::kNotCertified: return "not certified";
  }
  return "unknown";
}

OptaNewtonOutcome SolveOptaNewton(const Matrix6d& A, OptaSolution* solution) {
  const double trace = A.trace();
  if (!(trace > 0.0) || !A.allFinite()) return OptaNewtonOutcome::kNotApplicable;
  // Trace 1 keeps L, α and β on one scale, so one step tolerance serves all three.
  const Matrix6d A_unit = A / trace;
  Vector6d start;
  OptaNewtonOutcome failure;
  if (!StartingEigenvector(A_unit, &start, &failure)) return failure;
  LagrangeVector z;
  z << start, 0.0, start.dot(A_unit * start);
  int steps = 0;
  bool converged = false;
  while (!converged && steps < kMaxLagrangeSteps) {
    const double step = LagrangeNewtonStep(A_unit, &z);
    ++steps;
    if (!std::isfinite(step)) return OptaNewtonOutcome::kNotConverged;
    converged = step < kLagrangeTolerance;
  }
  if (!converged) return OptaNewtonOutcome::kNotConverged;
  // Rounding leaves |mᵀd| at a few ulps; the closed-form correction removes it without moving the line.
  solution->line = LinaCorrection(z.head<6>());
  solution->cost = solution->line.dot(A * solution->line);
  solution->alpha = z(6) * trace;
  solution->iterations = steps;
  return CertifiedDualBound(A, trace, solution->alpha, solution->cost, &solution->dual_bound)
             ? OptaNewtonOutcome::kCertified
             : OptaNewtonOutcome::kNotCertified;
}

}  // namespace plucker
