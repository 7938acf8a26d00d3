#include "plucker/triangulation/line_opta_newton.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <limits>
#include <map>
#include <random>

#include "plucker/triangulation/klein.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

constexpr double kNewtonTestEps = std::numeric_limits<double>::epsilon();

// A of a random track: `views` views, σ px of noise on 5 points per view (Identity if it fails to build).
Matrix6d TrackProblem(std::mt19937_64* rng, int views, double sigma) {
  const testing::RandomTrack track = testing::MakeRandomTrack(rng, views, sigma, 5);
  AlgebraicLineProblem problem;
  std::string message;
  if (BuildAlgebraicLineProblem(track.views, &problem, &message) != TriangulationStatus::kOk) {
    return Matrix6d::Identity();
  }
  return problem.A;
}

Matrix6d RandomPsd(std::mt19937_64* rng, int rank) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> M(rank, 6);
  for (int r = 0; r < rank; ++r) M.row(r) = testing::RandomVector6(rng).transpose();
  return M.transpose() * M;
}

// Q·diag(λ)·Qᵀ with a random rotation Q and the given two smallest eigenvalues.
Matrix6d WithSmallestEigenvalues(std::mt19937_64* rng, double lambda0, double lambda1) {
  Matrix6d G;
  for (int c = 0; c < 6; ++c) G.col(c) = testing::RandomVector6(rng);
  const Matrix6d Q = Eigen::HouseholderQR<Matrix6d>(G).householderQ() * Matrix6d::Identity();
  Vector6d lambda;
  lambda << lambda0, lambda1, 0.7, 1.3, 2.2, 3.1;
  return Q * lambda.asDiagonal() * Q.transpose();
}

double LineDistance(const Vector6d& a, const Vector6d& b) { return std::min((a - b).norm(), (a + b).norm()); }

// Whenever Newton certifies, its solution is SolveOptaDual's (an independent method: one full
// eigendecomposition per dual step), and its bound is below λ_min(A − αK) by Eigen's eigensolver.
TEST(LineOptaNewtonTest, CertifiedSolutionIsTheDualSolversAndItsBoundHolds) {
  std::mt19937_64 rng(25);
  std::map<OptaNewtonOutcome, int> outcomes;
  int tracks_certified = 0;
  double worst_cost = 0.0;
  double worst_line = 0.0;
  double worst_gap = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool track = trial % 3 != 2;
    const Matrix6d A = track ? TrackProblem(&rng, 3 + trial % 10, trial % 3 == 0 ? 1.0 : 1e-6) : RandomPsd(&rng, 6);
    const double trace = A.trace();
    OptaSolution newton;
    const OptaNewtonOutcome outcome = SolveOptaNewton(A, &newton);
    ++outcomes[outcome];
    if (outcome != OptaNewtonOutcome::kCertified) continue;
    if (track) ++tracks_certified;
    EXPECT_NEAR(newton.line.norm(), 1.0, 1e-14);
    EXPECT_LT(std::abs(newton.line.head<3>().dot(newton.line.tail<3>())), 1e-12);

    const OptaSolution dual = SolveOptaDual(A);
    const double cost_difference = std::abs(newton.cost - dual.cost) / trace;
    worst_cost = std::max(worst_cost, cost_difference);
    EXPECT_LT(cost_difference, 1e-15) << "trial " << trial;
    // The line is fixed to the square root of the cost's precision where the cost is flat.
    worst_line = std::max(worst_line, LineDistance(newton.line, dual.line));
    EXPECT_LT(LineDistance(newton.line, dual.line), 1e-6) << "trial " << trial;

    // The certificate, checked independently: below the smallest eigenvalue at α (to that solver's
    // rounding) and below the cost of the dual solver's feasible line (weak duality).
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(A - newton.alpha * KleinMatrix(), Eigen::EigenvaluesOnly);
    EXPECT_LE(newton.dual_bound, eigen.eigenvalues()(0) + 8.0 * kNewtonTestEps * trace) << "trial " << trial;
    EXPECT_LE(newton.dual_bound, dual.cost);
    const double gap = (newton.cost - newton.dual_bound) / trace;
    worst_gap = std::max(worst_gap, gap);
    EXPECT_LT(gap, 1e-12);
  }
  // The fast path is the usual one on tracks (2000 of the trials).
  EXPECT_GT(tracks_certified, 1900);
  std::cout << "certified tracks " << tracks_certified << " of 2000; outcomes:";
  for (const auto& [outcome, count] : outcomes) std::cout << " " << ToString(outcome) << " " << count;
  std::cout << "\nworst cost difference " << worst_cost << ", line distance " << worst_line << ", gap " << worst_gap
            << "\n";
}

// A nearly double λ_min (λ₁ − λ₀ = 1e-3·λ₀): inverse iteration converges at a rate near 1, so Newton
// declines and SolveOpta is exactly SolveOptaDual.
TEST(LineOptaNewtonTest, DeclinesNearlyDoubleSmallestEigenvaluesAndSolveOptaFallsBack) {
  std::mt19937_64 rng(26);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix6d A = WithSmallestEigenvalues(&rng, 0.1, 0.1 * (1.0 + 1e-3));
    OptaSolution newton;
    EXPECT_EQ(SolveOptaNewton(A, &newton), OptaNewtonOutcome::kSlowStart) << "trial " << trial;
    const OptaSolution opta = SolveOpta(A);
    const OptaSolution dual = SolveOptaDual(A);
    EXPECT_EQ(opta.line, dual.line);
    EXPECT_EQ(opta.cost, dual.cost);
    EXPECT_EQ(opta.dual_bound, dual.dual_bound);
  }
}

// An exactly double λ_min (rank-deficient A, or built so): inverse iteration converges fast into the
// two-dimensional eigenspace, so the start is accepted; the optimum may then be a kink of the dual, or
// not unique. Whatever Newton does, SolveOpta's cost is the dual solver's minimum and its bound holds,
// and where Newton declines SolveOpta is exactly SolveOptaDual.
TEST(LineOptaNewtonTest, ExactlyDoubleSmallestEigenvaluesGiveTheMinimumEitherWay) {
  std::mt19937_64 rng(28);
  std::map<OptaNewtonOutcome, int> outcomes;
  for (int trial = 0; trial < 400; ++trial) {
    const Matrix6d A = trial % 2 == 0 ? RandomPsd(&rng, 4) : WithSmallestEigenvalues(&rng, 0.1, 0.1);
    const double trace = A.trace();
    OptaSolution newton;
    const OptaNewtonOutcome outcome = SolveOptaNewton(A, &newton);
    ++outcomes[outcome];
    const OptaSolution opta = SolveOpta(A);
    const OptaSolution dual = SolveOptaDual(A);
    EXPECT_NEAR(opta.cost, dual.cost, 1e-15 * trace) << "trial " << trial << " " << ToString(outcome);
    EXPECT_LE(opta.dual_bound, dual.cost + 1e-15 * trace);  // weak duality, to rounding
    EXPECT_LT(std::abs(opta.line.head<3>().dot(opta.line.tail<3>())), 1e-12);
    if (outcome != OptaNewtonOutcome::kCertified) {
      EXPECT_EQ(opta.line, dual.line);
    }
  }
  std::cout << "outcomes:";
  for (const auto& [outcome, count] : outcomes) std::cout << " " << ToString(outcome) << " " << count;
  std::cout << "\n";
}

TEST(LineOptaNewtonTest, DeclinesMatricesOutsideItsDomain) {
  Matrix6d indefinite = Matrix6d::Identity();
  indefinite(0, 0) = -0.5;
  Matrix6d not_finite = Matrix6d::Identity();
  not_finite(2, 3) = not_finite(3, 2) = std::numeric_limits<double>::quiet_NaN();
  for (const Matrix6d& A : {Matrix6d(Matrix6d::Zero()), indefinite, not_finite}) {
    OptaSolution newton;
    EXPECT_EQ(SolveOptaNewton(A, &newton), OptaNewtonOutcome::kNotApplicable);
  }
  // An indefinite A still gets the dual solver's answer.
  EXPECT_EQ(SolveOpta(indefinite).line, SolveOptaDual(indefinite).line);
}

// From a far start (random PSD A) Newton can converge to a stationary point that is not the minimum.
// The certificate must refuse every one of those, and SolveOpta then returns the dual solver's minimum.
TEST(LineOptaNewtonTest, CertificateRefusesStationaryPointsThatAreNotTheMinimum) {
  std::mt19937_64 rng(27);
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Matrix6d A = RandomPsd(&rng, 6);
    const double trace = A.trace();
    OptaSolution newton;
    if (SolveOptaNewton(A, &newton) != OptaNewtonOutcome::kNotCertified) continue;
    ++refused;
    // A stationary point: on the quadric, and an eigenvector of A − αK.
    const Matrix6d M = A - newton.alpha * KleinMatrix();
    EXPECT_LT(std::abs(newton.line.head<3>().dot(newton.line.tail<3>())), 1e-12);
    EXPECT_LT((M * newton.line - newton.cost * newton.line).norm(), 1e-9 * trace);
    // Not the minimum: costlier than the dual solver's line, and its eigenvalue is not the smallest.
    const OptaSolution dual = SolveOptaDual(A);
    EXPECT_GT(newton.cost, dual.cost + 1e-12 * trace) << "trial " << trial;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(M, Eigen::EigenvaluesOnly);
    EXPECT_LT(eigen.eigenvalues()(0), newton.cost - 1e-12 * trace);
    const OptaSolution opta = SolveOpta(A);
    EXPECT_EQ(opta.line, dual.line);
    EXPECT_EQ(opta.dual_bound, dual.dual_bound);
  }
  EXPECT_GT(refused, 20);
  std::cout << "refused stationary points: " << refused << " of 2000\n";
}

}  // namespace
}  // namespace plucker
