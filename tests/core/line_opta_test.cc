#include "plucker/triangulation/line_opta.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/line_lina.h"
#include "plucker/triangulation/line_opta_candidates.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

// The kinds of A the certificate must survive: realistic tracks, low-noise tracks (λ_min ≈ 0),
// random PSD matrices, rank-deficient ones, and matrices built to have a double λ_min at the optimum.
Matrix6d MakeProblem(int kind, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (kind) {
    case 0:
    case 1: {
      const double sigma = kind == 0 ? 0.2 + 3.0 * u(*rng) : 1e-6;
      const testing::RandomTrack track = testing::MakeRandomTrack(rng, 3 + static_cast<int>(10 * u(*rng)), sigma, 5);
      AlgebraicLineProblem problem;
      std::string message;
      if (BuildAlgebraicLineProblem(track.views, &problem, &message) != TriangulationStatus::kOk)
        return Matrix6d::Identity();
      return problem.A;
    }
    case 2: {
      Matrix6d M;
      for (int c = 0; c < 6; ++c) M.col(c) = testing::RandomVector6(rng);
      return M.transpose() * M;
    }
    case 3: {
      Eigen::Matrix<double, 4, 6> M;
      for (int r = 0; r < 4; ++r) M.row(r) = testing::RandomVector6(rng).transpose();
      return M.transpose() * M;
    }
    default: {
      // A = Σ λᵢ eᵢeᵢᵀ with two equal smallest eigenvalues whose eigenvectors straddle the quadric:
      // e₀ with mᵀd > 0 and e₁ with mᵀd < 0, so the optimum is their combination (kink of g at α = 0).
      Eigen::Matrix<double, 6, 6> Q =
          Eigen::HouseholderQR<Matrix6d>(Matrix6d::Random()).householderQ() * Matrix6d::Identity();
      for (int attempt = 0; attempt < 100; ++attempt) {
        if (KleinProduct(Q.col(0), Q.col(0)) > 0.05 && KleinProduct(Q.col(1), Q.col(1)) < -0.05) break;
        Q = Eigen::HouseholderQR<Matrix6d>(Matrix6d::Random()).householderQ() * Matrix6d::Identity();
      }
      Vector6d lambda;
      lambda << 0.1, 0.1, 0.5 + u(*rng), 1.0 + u(*rng), 2.0 + u(*rng), 3.0 + u(*rng);
      return Q * lambda.asDiagonal() * Q.transpose();
    }
  }
}

TEST(LineOptaTest, CertifiedOptimumOnRandomAndNearDegenerateProblems) {
  std::mt19937_64 rng(2015);
  int enumeration_failures = 0;
  double worst_gap = 0.0;
  double worst_disagreement = 0.0;
  for (int trial = 0; trial < 10000; ++trial) {
    const int kind = trial % 5;
    const Matrix6d A = MakeProblem(kind, &rng);
    const double trace = A.trace();
    const OptaSolution opta = SolveOpta(A);
    ASSERT_TRUE(opta.line.allFinite());
    EXPECT_LT(std::abs(opta.line.head<3>().dot(opta.line.tail<3>())), 1e-12) << "kind " << kind;
    EXPECT_NEAR(opta.line.norm(), 1.0, 1e-14);
    const Vector6d lina = SolveLina(A);
    EXPECT_LE(opta.cost, lina.dot(A * lina) + 1e-15 * trace) << "kind " << kind;
    const double gap = (opta.cost - opta.dual_bound) / trace;
    worst_gap = std::max(worst_gap, gap);
    EXPECT_LT(gap, 1e-12) << "kind " << kind;
    EXPECT_GE(gap, -1e-15) << "weak duality violated, kind " << kind;

    // Part 1 of the characterisation: the enumerated stationary points, best selected.
    const OptaCandidates candidates = EnumerateOptaCandidates(A);
    if (!candidates.ok) {
      ++enumeration_failures;
      continue;
    }
    const OptaCandidate& best = SelectBestCandidate(candidates);
    const double disagreement = std::abs(best.beta - opta.cost) / trace;
    worst_disagreement = std::max(worst_disagreement, disagreement);
    EXPECT_LT(disagreement, 1e-11) << "kind " << kind << " candidates " << candidates.candidates.size();
    // No stationary point lies below the dual bound (it bounds every feasible point).
    EXPECT_GE(best.beta, opta.dual_bound - 1e-12 * trace);
  }
  EXPECT_EQ(enumeration_failures, 0);
  std::cout << "worst relative duality gap " << worst_gap << ", worst enumeration disagreement " << worst_disagreement
            << "\n";
}

TEST(LineOptaTest, EnumerationFindsAtMostEighteenStationaryPoints) {
  std::mt19937_64 rng(7);
  size_t most = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const OptaCandidates candidates = EnumerateOptaCandidates(MakeProblem(2, &rng));
    ASSERT_TRUE(candidates.ok);
    EXPECT_LE(candidates.candidates.size(), 18u);
    most = std::max(most, candidates.candidates.size());
    for (const OptaCandidate& c : candidates.candidates) {
      EXPECT_LT(std::abs(c.line.head<3>().dot(c.line.tail<3>())), 1e-9);
    }
  }
  std::cout << "most real stationary points seen: " << most << "\n";
}

}  // namespace
}  // namespace plucker
