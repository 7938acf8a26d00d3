#include "plucker/triangulation/plucker_correction.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/line_lin.h"
#include "plucker/triangulation/line_lina.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

double SignAlignedDifference(const Vector6d& a, const Vector6d& b) { return std::min((a - b).norm(), (a + b).norm()); }

// An independent nearest-point search on the unit Klein quadric K(1): every unit Klein point is
// L = (cos w·U e₁ ; sin w·U e₂) for U ∈ SO(3), w ∈ R (the orthonormal representation). Maximise LᵀL̄
// over (U, w) by numerical-gradient ascent from several starts.
Vector6d BruteForceNearestKleinPoint(const Vector6d& target, std::mt19937_64* rng) {
  auto point = [](const Eigen::Matrix3d& U, double w) {
    Vector6d L;
    L << std::cos(w) * U.col(0), std::sin(w) * U.col(1);
    return L;
  };
  auto rotate = [](const Eigen::Matrix3d& U, const Eigen::Vector3d& r) {
    if (r.norm() == 0.0) return U;
    return Eigen::Matrix3d(U * Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix());
  };
  Vector6d best = Vector6d::Zero();
  double best_value = -2.0;
  for (int start = 0; start < 6; ++start) {
    Eigen::Matrix3d U = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    (void)rng;
    double w = 0.3 + start;
    double step = 0.5;
    double value = point(U, w).dot(target);
    for (int iter = 0; iter < 4000 && step > 1e-13; ++iter) {
      const double h = 1e-7;
      Eigen::Vector4d grad;
      for (int k = 0; k < 3; ++k) {
        grad(k) = (point(rotate(U, h * Eigen::Vector3d::Unit(k)), w).dot(target) -
                   point(rotate(U, -h * Eigen::Vector3d::Unit(k)), w).dot(target)) /
                  (2 * h);
      }
      grad(3) = (point(U, w + h).dot(target) - point(U, w - h).dot(target)) / (2 * h);
      if (grad.norm() == 0.0) break;
      const Eigen::Vector4d dir = grad.normalized();
      const Eigen::Matrix3d U_next = rotate(U, step * dir.head<3>());
      const double w_next = w + step * dir(3);
      const double next = point(U_next, w_next).dot(target);
      if (next > value) {
        U = U_next, w = w_next, value = next;
        step *= 1.5;
      } else {
        step *= 0.5;
      }
    }
    if (value > best_value) best_value = value, best = point(U, w);
  }
  return best;
}

TEST(PluckerCorrectionTest, LinaIsOnTheUnitKleinQuadricAndFixesKleinPoints) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 10000; ++trial) {
    const Vector6d l = testing::RandomVector6(&rng);
    const Vector6d c = LinaCorrection(l);
    ASSERT_TRUE(c.allFinite());
    EXPECT_NEAR(c.norm(), 1.0, 1e-15);
    EXPECT_LT(std::abs(KleinProduct(c, c)), 1e-15);
    // A point already on the quadric is returned unchanged (after Eq. 19).
    EXPECT_LT(SignAlignedDifference(LinaCorrection(c), c), 1e-14);
  }
}

TEST(PluckerCorrectionTest, Lemma1LinAndLinaAgreeOnRandomVectors) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 10000; ++trial) {
    const Vector6d l = testing::RandomVector6(&rng).normalized();
    EXPECT_LT(SignAlignedDifference(SvdCorrection(l), LinaCorrection(l)), 1e-10) << l.transpose();
  }
}

TEST(PluckerCorrectionTest, Lemma1LinAndLinaAgreeOnTriangulationProblems) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 10000; ++trial) {
    const int views = 2 + trial % 11;
    const testing::RandomTrack track = testing::MakeRandomTrack(&rng, views, 2.0, 4);
    AlgebraicLineProblem problem;
    std::string message;
    // Lemma 1 is about the correction, whatever the geometry: keep the near-degenerate tracks (planes
    // closer than the default 1°, which triangulation refuses) in the sample.
    LineTriangulationOptions all_tracks;
    all_tracks.min_plane_angle_deg = 0.0;
    ASSERT_EQ(BuildAlgebraicLineProblem(track.views, all_tracks, &problem, &message), TriangulationStatus::kOk)
        << message;
    // Lemma 1 is about the correction: apply both to the same smallest eigenvector.
    const Vector6d l_bar = Eigen::SelfAdjointEigenSolver<Matrix6d>(problem.A).eigenvectors().col(0);
    EXPECT_LT(SignAlignedDifference(SvdCorrection(l_bar), LinaCorrection(l_bar)), 1e-10);
    if (views >= 3) {
      // With three views or more the eigenvector is well determined, and the end-to-end methods
      // (LIN: full eigensolver, LINa: inverse iteration) agree too.
      EXPECT_LT(SignAlignedDifference(SolveLin(problem.A), SolveLina(problem.A)), 1e-10) << views;
    }
  }
}

TEST(PluckerCorrectionTest, LinaIsTheNearestKleinPointByIndependentSearch) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector6d l = testing::RandomVector6(&rng).normalized();
    const Vector6d lina = LinaCorrection(l);
    const Vector6d brute = BruteForceNearestKleinPoint(l, &rng);
    // Nearest on K(1) = largest LᵀL̄; and the Lemma 1 rescaling gives the nearest point on the cone.
    EXPECT_NEAR(lina.dot(l), brute.dot(l), 1e-10);
    EXPECT_LT(SignAlignedDifference(lina, brute), 1e-5);
  }
}

TEST(PluckerCorrectionTest, DegenerateCaseEq18bHasNoNaNAndIsNearest) {
  std::mt19937_64 rng(5);
  for (double sign : {1.0, -1.0}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Eigen::Vector3d u = testing::RandomUnit(&rng);
      Vector6d l;
      l << u, sign * u;  // ū = ±v̄
      l.normalize();
      const Vector6d c = LinaCorrection(l);
      ASSERT_TRUE(c.allFinite());
      EXPECT_LT(std::abs(KleinProduct(c, c)), 1e-15);
      // Every member of the Eq. (18b) family is at the distance of Eq. (42): LᵀL̄ = √2/2.
      EXPECT_NEAR(c.dot(l), std::sqrt(0.5), 1e-12);
      EXPECT_NEAR(BruteForceNearestKleinPoint(l, &rng).dot(l), std::sqrt(0.5), 1e-9);
    }
  }
}

}  // namespace
}  // namespace plucker
