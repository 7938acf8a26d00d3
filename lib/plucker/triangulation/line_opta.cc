#include "plucker/triangulation/line_opta.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/line_opta_newton.h"
#include "plucker/triangulation/plucker_correction.h"

namespace plucker {

namespace {

constexpr int kMaxNewtonIterations = 200;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using EigenSolver = Eigen::SelfAdjointEigenSolver<Matrix6d>;

// dh/dα for h = v₀ᵀKv₀: 2 Σ_{j>0} (vⱼᵀKv₀)² / (λⱼ − λ₀), from first-order eigenvector perturbation.
double KleinSlope(const EigenSolver& eigen) {
  const Vector6d v0 = eigen.eigenvectors().col(0);
  double slope = 0.0;
  for (int j = 1; j < 6; ++j) {
    const double gap = eigen.eigenvalues()(j) - eigen.eigenvalues()(0);
    const double coupling = KleinProduct(eigen.eigenvectors().col(j), v0);
    slope += 2.0 * coupling * coupling / std::max(gap, std::numeric_limits<double>::min());
  }
  return slope;
}

// The unit Klein point c₀v₀ + c₁v₁ of least cost c₀²λ₀ + c₁²λ₁ (the cost equals LᵀAL on the quadric).
// Returns false if the span holds no Klein point (h(α) far from zero).
bool KleinPointInLowestPair(const EigenSolver& eigen, Vector6d* line) {
  const Vector6d v0 = eigen.eigenvectors().col(0);
  const Vector6d v1 = eigen.eigenvectors().col(1);
  const double q00 = KleinProduct(v0, v0);
  const double q01 = KleinProduct(v0, v1);
  const double q11 = KleinProduct(v1, v1);
  // L ∝ v₀ + τv₁ with q00 + 2·q01·τ + q11·τ² = 0; the root of least |τ| has the least cost.
  if (q00 == 0.0) {
    *line = v0;
    return true;
  }
  const double disc = q01 * q01 - q00 * q11;
  if (disc < 0.0) return false;
  const double q = -(q01 + std::copysign(std::sqrt(disc), q01));
  if (q == 0.0) return false;
  double tau = q00 / q;
  if (q11 != 0.0 && std::abs(q / q11) < std::abs(tau)) tau = q / q11;
  *line = (v0 + tau * v1).normalized();
  return true;
}

}  // namespace

OptaSolution SolveOptaDual(const Matrix6d& A) {
  EigenSolver eigen(A);
  const double spread = eigen.eigenvalues()(5) - eigen.eigenvalues()(0);
  const double radius = spread * (1.0 + 1e-9) + std::numeric_limits<double>::min();

  OptaSolution solution;
  double alpha = 0.0;
  double h = KleinProduct(eigen.eigenvectors().col(0), eigen.eigenvectors().col(0));
  double best_bound = eigen.eigenvalues()(0);
  double lo = -radius;
  double hi = radius;
  if (h > 0.0) hi = 0.0;
  if (h < 0.0) lo = 0.0;
  bool bisect_next = false;
  int iterations = 0;
  while (h != 0.0 && std::abs(h) > 4.0 * kEps && iterations < kMaxNewtonIterations &&
         hi - lo > 4.0 * kEps * std::max({std::abs(lo), std::abs(hi), radius * kEps})) {
    double next = 0.5 * (lo + hi);
    if (!bisect_next) {
      const double newton = alpha - h / KleinSlope(eigen);
      if (newton > lo && newton < hi) next = newton;
    }
    const double previous_h = h;
    alpha = next;
    eigen.compute(MinusAlphaKlein(A, alpha));  // A − αK, the same bits
    ++iterations;
    h = KleinProduct(eigen.eigenvectors().col(0), eigen.eigenvectors().col(0));
    best_bound = std::max(best_bound, eigen.eigenvalues()(0));
    (h > 0.0 ? hi : lo) = alpha;
    // Newton must at least halve |h|; otherwise (a kink, or far from α*) the next step bisects.
    bisect_next = !(std::abs(h) < 0.5 * std::abs(previous_h));
  }

  Vector6d line;
  if (!KleinPointInLowestPair(eigen, &line)) line = LinaCorrection(eigen.eigenvectors().col(0));
  // Rounding leaves |mᵀd| at a few ulps; one closed-form correction removes it without moving the line.
  line = LinaCorrection(line);
  solution.line = line;
  solution.cost = line.dot(A * line);
  solution.dual_bound = best_bound;
  solution.alpha = alpha;
  solution.iterations = iterations;
  return solution;
}

OptaSolution SolveOpta(const Matrix6d& A) {
  OptaSolution solution;
  if (SolveOptaNewton(A, &solution) == OptaNewtonOutcome::kCertified) return solution;
  return SolveOptaDual(A);
}

LineTriangulation TriangulateLineOpta(const AlgebraicLineProblem& problem) {
  if (problem.num_views == 2) return TriangulateTwoViews(problem);
  const OptaSolution solution = SolveOpta(problem.A);
  LineTriangulation result = MakeLineTriangulation(problem, solution.line);
  const double trace = problem.A.trace();
  result.duality_gap = trace > 0.0 ? (solution.cost - solution.dual_bound) / trace : 0.0;
  result.iterations = solution.iterations;
  return result;
}

LineTriangulation TriangulateLineOpta(const std::vector<LineObservation>& views) {
  return TriangulateLineOpta(views, LineTriangulationOptions());
}

LineTriangulation TriangulateLineOpta(const std::vector<LineObservation>& views,
                                      const LineTriangulationOptions& options) {
  return TriangulateWith(views, options,
                         [](const AlgebraicLineProblem& problem) { return TriangulateLineOpta(problem); });
}

}  // namespace plucker
