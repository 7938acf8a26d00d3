#include "plucker/geometry/plucker_line.h"

#include <gtest/gtest.h>

#include <random>

#include "support/test_scenes.h"

namespace plucker {
namespace {

using testing::RandomUnit;

TEST(PluckerLineTest, FromPointsFollowsTheSeedConvention) {
  // Through (0,0,1) and (1,0,1): direction (1,0,0), moment x × y = (0,1,0).
  const PluckerLine line = PluckerLine::FromPoints(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1));
  EXPECT_TRUE(line.moment().isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(line.direction().isApprox(Eigen::Vector3d(1, 0, 0)));
  // The homogeneous form with x4 = y4 = 1 agrees, and scaling a point only scales L.
  const PluckerLine h = PluckerLine::FromHomogeneousPoints(Eigen::Vector4d(0, 0, 2, 2), Eigen::Vector4d(1, 0, 1, 1));
  EXPECT_TRUE(h.coords().isApprox(2.0 * line.coords()));
}

TEST(PluckerLineTest, PlanesAndPointsGiveTheSameLine) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d x = RandomUnit(&rng) * 3.0;
    const Eigen::Vector3d y = x + RandomUnit(&rng);
    // Two planes through both points: normals orthogonal to y − x.
    const Eigen::Vector3d d = y - x;
    const Eigen::Vector3d n1 = d.cross(RandomUnit(&rng)).normalized();
    const Eigen::Vector3d n2 = d.cross(n1).normalized();
    const Eigen::Vector4d p1(n1.x(), n1.y(), n1.z(), -n1.dot(x));
    const Eigen::Vector4d p2(n2.x(), n2.y(), n2.z(), -n2.dot(x));
    const PluckerLine from_points = PluckerLine::FromPoints(x, y).Normalized();
    const PluckerLine from_planes = PluckerLine::FromPlanes(p1, p2).Normalized();
    EXPECT_LT((from_points.coords() - from_planes.SignAlignedTo(from_points).coords()).norm(), 1e-12);
    EXPECT_LT(std::abs(from_points.KleinResidual()), 1e-15);
  }
}

TEST(PluckerLineTest, ClosestPointsMatchBruteForce) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const PluckerLine a = testing::RandomLine(&rng, 2.0);
    const PluckerLine b = testing::RandomLine(&rng, 2.0);
    const auto [pa, pb] = ClosestPoints(a, b);
    // Independent: sample both lines densely around the reported points and confirm nothing is closer,
    // and that the connecting segment is orthogonal to both directions.
    const double reported = (pa - pb).norm();
    EXPECT_NEAR((pa - pb).dot(a.UnitDirection()), 0.0, 1e-9);
    EXPECT_NEAR((pa - pb).dot(b.UnitDirection()), 0.0, 1e-9);
    for (double s = -1.0; s <= 1.0; s += 0.05) {
      for (double t = -1.0; t <= 1.0; t += 0.05) {
        EXPECT_GE((pa + s * a.UnitDirection() - pb - t * b.UnitDirection()).norm(), reported - 1e-12);
      }
    }
    // Distance from the moment formula: |(d₁·m₂ + d₂·m₁)| / |d₁ × d₂|.
    const double formula = std::abs(KleinForm(a.coords(), b.coords())) / a.direction().cross(b.direction()).norm();
    EXPECT_NEAR(LineDistance(a, b), formula, 1e-9);
  }
}

TEST(PluckerLineTest, ParallelLinesAndAngles) {
  const PluckerLine a = PluckerLine::FromPointDirection(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0));
  const PluckerLine b = PluckerLine::FromPointDirection(Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(-3, 0, 0));
  EXPECT_NEAR(LineDistance(a, b), 2.0, 1e-15);
  EXPECT_NEAR(LineAngle(a, b), 0.0, 1e-15);
  const PluckerLine c = PluckerLine::FromPointDirection(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0));
  EXPECT_NEAR(LineAngle(a, c), M_PI / 4, 1e-15);
  EXPECT_NEAR(LineDistance(a, c), 1.0, 1e-15);
}

TEST(PluckerLineTest, TransformMatchesTransformedPoints) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d x = 2.0 * RandomUnit(&rng);
    const Eigen::Vector3d y = x + RandomUnit(&rng);
    const double s = 0.1 + 5.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Eigen::Vector3d c = 10.0 * RandomUnit(&rng);
    const PluckerLine moved = TransformLine(PluckerLine::FromPoints(x, y), s, c);
    const PluckerLine expected =
        PluckerLine::FromPoints(Eigen::Vector3d(s * x + c), Eigen::Vector3d(s * y + c)).Normalized();
    EXPECT_LT((moved.SignAlignedTo(expected).coords() - expected.coords()).norm(), 1e-12);
  }
}

TEST(PluckerLineTest, RotatingTransformMatchesTransformedPoints) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d x = 2.0 * RandomUnit(&rng);
    const Eigen::Vector3d y = x + RandomUnit(&rng);
    const double s = 0.1 + 5.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Eigen::Vector3d t = 10.0 * RandomUnit(&rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * RandomUnit(&rng).x(), RandomUnit(&rng)).toRotationMatrix();
    const PluckerLine moved = TransformLine(PluckerLine::FromPoints(x, y), R, s, t);
    const PluckerLine expected =
        PluckerLine::FromPoints(Eigen::Vector3d(s * R * x + t), Eigen::Vector3d(s * R * y + t)).Normalized();
    EXPECT_LT((moved.SignAlignedTo(expected).coords() - expected.coords()).norm(), 1e-12);
    // With R = I it is the translation-and-scale form.
    const PluckerLine plain = TransformLine(PluckerLine::FromPoints(x, y), s, t);
    const PluckerLine identity = TransformLine(PluckerLine::FromPoints(x, y), Eigen::Matrix3d::Identity(), s, t);
    EXPECT_LT((plain.coords() - identity.coords()).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace plucker
