#include "plucker/geometry/segment_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace plucker {
namespace {

using Eigen::Vector3d;

Vector3d RandomPoint(std::mt19937_64* rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vector3d(u(*rng), u(*rng), u(*rng));
}

// Independent of the closed form: the distance to a segment by dense search over its parameter.
double DistanceBySearch(const Vector3d& x, const Vector3d& p1, const Vector3d& p2) {
  double best = std::min((x - p1).norm(), (x - p2).norm());
  for (int i = 0; i <= 4000; ++i) best = std::min(best, (x - (p1 + (p2 - p1) * (i / 4000.0))).norm());
  return best;
}

TEST(SegmentGeometryTest, PointSegmentDistanceMatchesSearch) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d p1 = RandomPoint(&rng, 1.0), p2 = RandomPoint(&rng, 1.0), x = RandomPoint(&rng, 2.0);
    // The search is at most half a step (|p2 − p1| / 8000) above the true distance.
    EXPECT_NEAR(PointSegmentDistance(x, p1, p2), DistanceBySearch(x, p1, p2), (p2 - p1).norm() / 8000.0 + 1e-15);
  }
  EXPECT_DOUBLE_EQ(PointSegmentDistance(Vector3d(3, 4, 0), Vector3d::Zero(), Vector3d::Zero()), 5.0);
}

TEST(SegmentGeometryTest, ParallelShiftedSegmentIsWhollyWithinOrNot) {
  const Vector3d b1(0, 0, 0), b2(2, 0, 0);
  double t0, t1;
  ASSERT_TRUE(ParametersWithin(b1 + Vector3d(0, 0.3, 0), b2 + Vector3d(0, 0.3, 0), b1, b2, 0.31, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 0.0);
  EXPECT_DOUBLE_EQ(t1, 1.0);
  EXPECT_FALSE(ParametersWithin(b1 + Vector3d(0, 0.3, 0), b2 + Vector3d(0, 0.3, 0), b1, b2, 0.29, &t0, &t1));
}

TEST(SegmentGeometryTest, EndCapsAreBalls) {
  // a runs along b's line at offset d, shifted by 1 past b's end: the part beyond b2 within τ of b2 is
  // |x| ≤ √(τ² − d²).
  const double d = 0.1, tau = 0.25;
  const Vector3d b1(0, 0, 0), b2(2, 0, 0);
  const Vector3d a1(1, d, 0), a2(4, d, 0);  // length 3
  double t0, t1;
  ASSERT_TRUE(ParametersWithin(a1, a2, b1, b2, tau, &t0, &t1));
  EXPECT_NEAR(t0, 0.0, 1e-15);
  EXPECT_NEAR(t1 * 3.0, 1.0 + std::sqrt(tau * tau - d * d), 1e-12);
}

TEST(SegmentGeometryTest, CrossingAtAnAngleCoversTwoTauOverSine) {
  const double tau = 0.01;
  const Vector3d b1(-1, 0, 0), b2(1, 0, 0);
  for (double angle_deg : {90.0, 45.0, 10.0}) {
    const double a = angle_deg * M_PI / 180.0;
    const Vector3d dir(std::cos(a), std::sin(a), 0.0);
    double t0, t1;
    ASSERT_TRUE(ParametersWithin(-0.5 * dir, 0.5 * dir, b1, b2, tau, &t0, &t1));
    EXPECT_NEAR((t1 - t0) * 1.0, 2.0 * tau / std::sin(a), 1e-12) << angle_deg;
  }
  // Skew: a passes over b at height h < τ; the chord of the cylinder is 2√(τ² − h²)/sin.
  const double h = 0.006;
  double t0, t1;
  ASSERT_TRUE(ParametersWithin(Vector3d(0, -0.5, h), Vector3d(0, 0.5, h), b1, b2, tau, &t0, &t1));
  EXPECT_NEAR(t1 - t0, 2.0 * std::sqrt(tau * tau - h * h), 1e-12);
}

TEST(SegmentGeometryTest, IntervalMatchesDenseSamplingOnRandomPairs) {
  std::mt19937_64 rng(2);
  int nonempty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a1 = RandomPoint(&rng, 0.6), a2 = RandomPoint(&rng, 0.6);
    const Vector3d b1 = RandomPoint(&rng, 0.6), b2 = RandomPoint(&rng, 0.6);
    const double tau = std::uniform_real_distribution<double>(0.05, 0.6)(rng);
    const int n = 20000;
    int first = -1, last = -1, inside = 0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      if (PointSegmentDistance(a1 + t * (a2 - a1), b1, b2) <= tau) {
        if (first < 0) first = i;
        last = i;
        ++inside;
      }
    }
    double t0 = 0, t1 = 0;
    const bool any = ParametersWithin(a1, a2, b1, b2, tau, &t0, &t1);
    if (inside == 0) {
      // Dense sampling can miss an interval shorter than a step.
      if (any) {
        EXPECT_LT(t1 - t0, 2.0 / n);
      }
      continue;
    }
    ASSERT_TRUE(any);
    ++nonempty;
    EXPECT_EQ(inside, last - first + 1) << "the covered set is one interval";
    EXPECT_NEAR(t0, first / static_cast<double>(n), 1.0 / n);
    EXPECT_NEAR(t1, (last + 1) / static_cast<double>(n), 1.0 / n);
  }
  EXPECT_GT(nonempty, 100);
}

TEST(SegmentGeometryTest, DegenerateSegments) {
  double t0, t1;
  // b is a point: a ball.
  ASSERT_TRUE(
      ParametersWithin(Vector3d(-1, 0.3, 0), Vector3d(1, 0.3, 0), Vector3d::Zero(), Vector3d::Zero(), 0.5, &t0, &t1));
  EXPECT_NEAR(t1 - t0, 2.0 * 0.4 / 2.0, 1e-15);
  // a is a point: within (zero extent) or not.
  ASSERT_TRUE(
      ParametersWithin(Vector3d(0, 0.1, 0), Vector3d(0, 0.1, 0), Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 0.2, &t0, &t1));
  EXPECT_EQ(t0, t1);
  EXPECT_FALSE(
      ParametersWithin(Vector3d(0, 0.3, 0), Vector3d(0, 0.3, 0), Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 0.2, &t0, &t1));
  EXPECT_FALSE(
      ParametersWithin(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 0, 0), Vector3d(1, 0, 0), -1.0, &t0, &t1));
}

TEST(SegmentGeometryTest, BallIntervalIsTheZeroLengthCapsule) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    const Vector3d a1 = RandomPoint(&rng, 1.0), a2 = trial % 50 == 0 ? a1 : RandomPoint(&rng, 1.0);
    const Vector3d c = RandomPoint(&rng, 1.0);
    const double tau = std::uniform_real_distribution<double>(0.0, 0.8)(rng);
    double b0 = 0, b1 = 0, p0 = 0, p1 = 0;
    const bool ball = BallParametersWithin(a1, a2, c, tau, &b0, &b1);
    ASSERT_EQ(ball, ParametersWithin(a1, a2, c, c, tau, &p0, &p1));
    if (!ball) continue;
    EXPECT_EQ(b0, p0);
    EXPECT_EQ(b1, p1);
  }
  double t0, t1;
  ASSERT_TRUE(BallParametersWithin(Vector3d(-1, 0.3, 0), Vector3d(1, 0.3, 0), Vector3d::Zero(), 0.5, &t0, &t1));
  EXPECT_NEAR(t0, 0.3, 1e-15);
  EXPECT_NEAR(t1, 0.7, 1e-15);
  EXPECT_FALSE(BallParametersWithin(Vector3d(-1, 0.3, 0), Vector3d(1, 0.3, 0), Vector3d::Zero(), 0.29, &t0, &t1));
  EXPECT_FALSE(BallParametersWithin(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d::Zero(), -1.0, &t0, &t1));
}

}  // namespace
}  // namespace plucker
