#include "plucker/geometry/projective_camera.h"

#include <gtest/gtest.h>

#include <random>

#include "support/test_scenes.h"

namespace plucker {
namespace {

// A general camera with skew, negative scale and an arbitrary centre, as in the VGG data.
Matrix34d RandomGeneralCamera(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix34d P;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) P(r, c) = u(*rng) * 100.0;
  }
  return P;
}

TEST(ProjectiveCameraTest, LineProjectionEqualsCrossOfProjectedPoints) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 1000; ++trial) {
    const Matrix34d P = RandomGeneralCamera(&rng);
    const Eigen::Vector3d x = 3.0 * testing::RandomUnit(&rng);
    const Eigen::Vector3d y = x + testing::RandomUnit(&rng);
    const Eigen::Vector3d expected = (P * x.homogeneous()).cross(P * y.homogeneous());
    const Eigen::Vector3d projected = LineProjectionMatrix(P) * PluckerLine::FromPoints(x, y).coords();
    EXPECT_LT((projected - expected).norm(), 1e-9 * expected.norm());
  }
}

TEST(ProjectiveCameraTest, ProjectedLineIsAUnitNormalLineThroughTheImagePoints) {
  std::mt19937_64 rng(6);
  const Matrix34d P = LookAtCamera(Eigen::Vector3d(5, 1, 2), Eigen::Vector3d::Zero(), 800, 640, 480);
  const PluckerLine line = testing::RandomLine(&rng);
  const Eigen::Vector3d l = ProjectLine(P, line);
  EXPECT_NEAR(l.head<2>().norm(), 1.0, 1e-15);
  const Eigen::Vector3d p = line.PointClosestToOrigin();
  for (double t : {-1.0, 0.0, 2.0}) {
    EXPECT_NEAR(l.dot(ProjectPoint(P, p + t * line.UnitDirection()).homogeneous()), 0.0, 1e-9);
  }
}

TEST(ProjectiveCameraTest, CenterIsTheNullVector) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix34d P = RandomGeneralCamera(&rng);
    const Eigen::Vector4d c = CameraCenterHomogeneous(P);
    EXPECT_LT((P * c).norm(), 1e-9 * P.norm() * c.norm());
    EXPECT_LT((CameraCenter(P) - c.hnormalized()).norm(), 1e-9 * (1.0 + CameraCenter(P).norm()));
  }
}

}  // namespace
}  // namespace plucker
