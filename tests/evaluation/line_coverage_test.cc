#include "plucker/evaluation/line_coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/coverage_sampling.h"
#include "support/evaluation_helpers.h"

namespace plucker::evaluation {
namespace {

using Eigen::Vector3d;

using testing::MapSegment;

LineCoverage Coverage(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                      const std::vector<double>& tau) {
  LineCoverage coverage;
  std::string error;
  EXPECT_TRUE(ComputeLineCoverage(reference, estimate, tau, &coverage, &error)) << error;
  return coverage;
}

constexpr double kClosedForm = 1e-9;

TEST(LineCoverageTest, SegmentShiftedSidewaysIsCoveredWhollyOnceTauExceedsTheOffset) {
  const double L = 2.0, d = 0.003;
  const auto c = Coverage({MapSegment(Vector3d(0, 0, 0), Vector3d(L, 0, 0))},
                          {MapSegment(Vector3d(0, d, 0), Vector3d(L, d, 0))}, {0.001, 0.005, 0.01});
  EXPECT_NEAR(c.recall[0], 0.0, kClosedForm);
  EXPECT_NEAR(c.precision[0], 0.0, kClosedForm);
  EXPECT_EQ(c.inliers[0], 0);
  for (int k : {1, 2}) {
    EXPECT_NEAR(c.recall[k], L, kClosedForm);
    EXPECT_NEAR(c.recall_fraction[k], 1.0, kClosedForm);
    EXPECT_NEAR(c.precision[k], 1.0, kClosedForm);
    EXPECT_EQ(c.inliers[k], 1);
  }
}

TEST(LineCoverageTest, SegmentShiftedAlongTheLineGainsTheEndCap) {
  // Shifted by s along and d across: the covered part is the overlap L − s plus √(τ² − d²) beyond the
  // other segment's end (the end ball), on both maps alike.
  const double L = 2.0, s = 0.5, d = 0.003;
  const std::vector<double> tau = {0.004, 0.01, 0.1};
  const auto c = Coverage({MapSegment(Vector3d(0, 0, 0), Vector3d(L, 0, 0))},
                          {MapSegment(Vector3d(s, d, 0), Vector3d(L + s, d, 0))}, tau);
  for (size_t k = 0; k < tau.size(); ++k) {
    const double covered = L - s + std::sqrt(tau[k] * tau[k] - d * d);
    EXPECT_NEAR(c.recall[k], covered, kClosedForm) << tau[k];
    EXPECT_NEAR(c.precision[k], covered / L, kClosedForm) << tau[k];
  }
}

TEST(LineCoverageTest, SplitSegmentLeavesTheGapBeyondTau) {
  // One reference segment; the estimate is its two halves with a gap g between them. The gap is covered
  // τ deep from each side: recall L − max(0, g − 2τ), precision 1.
  const double L = 3.0, g = 0.02;
  const std::vector<double> tau = {0.001, 0.005, 0.01, 0.02};
  const auto c = Coverage({MapSegment(Vector3d(0, 0, 1), Vector3d(0, L, 1))},
                          {MapSegment(Vector3d(0, 0, 1), Vector3d(0, L / 2 - g / 2, 1)),
                           MapSegment(Vector3d(0, L / 2 + g / 2, 1), Vector3d(0, L, 1))},
                          tau);
  for (size_t k = 0; k < tau.size(); ++k) {
    EXPECT_NEAR(c.recall[k], L - std::max(0.0, g - 2.0 * tau[k]), kClosedForm) << tau[k];
    EXPECT_NEAR(c.precision[k], 1.0, kClosedForm) << tau[k];
    EXPECT_EQ(c.inliers[k], 2);
  }
  EXPECT_NEAR(c.estimate_length, L - g, 1e-15);
}

TEST(LineCoverageTest, KnownOutliersLowerPrecisionByTheirLength) {
  std::vector<MapLine> reference, estimate;
  double true_length = 0.0;
  for (int i = 0; i < 5; ++i) {
    const Vector3d a(i, 0.1 * i, 0), b(i + 0.3, 1.0 + 0.2 * i, 0.5);
    reference.push_back(MapSegment(a, b));
    estimate.push_back(MapSegment(a, b));
    true_length += (b - a).norm();
  }
  const double outlier_lengths[] = {0.7, 1.3, 0.25};
  double outlier_length = 0.0;
  for (int k = 0; k < 3; ++k) {
    estimate.push_back(MapSegment(Vector3d(100 + 10 * k, 50, 0), Vector3d(100 + 10 * k + outlier_lengths[k], 50, 0)));
    outlier_length += outlier_lengths[k];
  }
  const auto c = Coverage(reference, estimate, {0.01});
  EXPECT_NEAR(c.precision[0], true_length / (true_length + outlier_length), kClosedForm);
  EXPECT_NEAR(c.recall[0], true_length, kClosedForm);
  EXPECT_EQ(c.inliers[0], 5);
}

TEST(LineCoverageTest, CrossingSegmentsCoverTwoTauOverSine) {
  const double tau = 0.01, angle = 0.6;
  const Vector3d dir(std::cos(angle), std::sin(angle), 0.0);
  const auto c = Coverage({MapSegment(Vector3d(-1, 0, 0), Vector3d(1, 0, 0))}, {MapSegment(-dir, dir)}, {tau});
  EXPECT_NEAR(c.recall[0], 2.0 * tau / std::sin(angle), kClosedForm);
  EXPECT_NEAR(c.precision[0], 2.0 * tau / std::sin(angle) / 2.0, kClosedForm);
}

TEST(LineCoverageTest, AgreesWithDenseSamplingOnRandomMapsWithinItsBound) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<MapLine> reference, estimate;
  for (int i = 0; i < 60; ++i) {
    const Vector3d a(u(rng), u(rng), u(rng)), b = a + 0.5 * Vector3d(u(rng), u(rng), u(rng));
    reference.push_back(MapSegment(a, b));
    if (i % 4 != 0) {
      // A noisy, partly overlapping copy, sometimes split in two.
      const Vector3d a2 = a + (b - a) * 0.1 + Vector3d(noise(rng), noise(rng), noise(rng));
      const Vector3d b2 = b + (b - a) * 0.2 + Vector3d(noise(rng), noise(rng), noise(rng));
      if (i % 3 == 0) {
        estimate.push_back(MapSegment(a2, a2 + (b2 - a2) * 0.4));
        estimate.push_back(MapSegment(a2 + (b2 - a2) * 0.45, b2));
      } else {
        estimate.push_back(MapSegment(a2, b2));
      }
    }
  }
  for (int i = 0; i < 15; ++i) {
    const Vector3d a(u(rng), u(rng), u(rng));
    estimate.push_back(MapSegment(a, a + 0.3 * Vector3d(u(rng), u(rng), u(rng))));
  }
  const std::vector<double> tau = {0.005, 0.02, 0.05};
  const auto c = Coverage(reference, estimate, tau);
  for (size_t k = 0; k < tau.size(); ++k) {
    const double spacing = tau[k] / 8.0;
    const auto recall = testing::SampleCoverage(reference, estimate, tau[k], spacing);
    const auto precise = testing::SampleCoverage(estimate, reference, tau[k], spacing);
    EXPECT_NEAR(c.recall[k], recall.covered, recall.bound + 1e-12) << tau[k];
    EXPECT_NEAR(c.precision[k] * c.estimate_length, precise.covered, precise.bound + 1e-12) << tau[k];
    EXPECT_EQ(c.inliers[k], precise.touched) << tau[k];
    EXPECT_GT(c.precision[k], 0.0);
    EXPECT_LT(c.precision[k], 1.0);
    // The comparison is tight enough to mean something.
    EXPECT_LT(recall.bound, 0.05 * recall.covered) << tau[k];
    EXPECT_LT(precise.bound, 0.05 * precise.covered) << tau[k];
  }
}

TEST(LineCoverageTest, RefusesBadDistancesAndNonFiniteSegments) {
  LineCoverage c;
  std::string error;
  const std::vector<MapLine> one = {MapSegment(Vector3d::Zero(), Vector3d::UnitX())};
  EXPECT_FALSE(ComputeLineCoverage(one, one, {}, &c, &error));
  EXPECT_FALSE(ComputeLineCoverage(one, one, {0.0}, &c, &error));
  EXPECT_FALSE(ComputeLineCoverage(one, one, {NAN}, &c, &error));
  std::vector<MapLine> bad = one;
  bad[0].p2.x() = NAN;
  EXPECT_FALSE(ComputeLineCoverage(one, bad, {0.1}, &c, &error));
  EXPECT_NE(error.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace plucker::evaluation
