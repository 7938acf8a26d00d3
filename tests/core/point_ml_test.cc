#include "plucker/triangulation/point_ml.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/point_dlt.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

double SquaredError(const std::vector<PointObservation>& views, const Eigen::Vector3d& x) {
  double sum = 0.0;
  for (const PointObservation& view : views) sum += (ProjectPoint(view.P, x) - view.point).squaredNorm();
  return sum;
}

TEST(PointMlTest, NoiseFreeDataGivesTheExactPoint) {
  std::mt19937 rng(70);
  for (int m = 2; m <= 31; ++m) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
    const PointTriangulation result = TriangulatePointMl(track.views);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LT((result.point - track.point).norm(), 1e-9 * (track.point - CameraCenter(track.views[0].P)).norm());
  }
}

// A local minimum of the pixel reprojection error: no better than DLT is impossible, and small
// perturbations in every direction do not decrease it.
TEST(PointMlTest, IsAStationaryMinimumNoWorseThanDlt) {
  std::mt19937 rng(71);
  for (int trial = 0; trial < 200; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 2 + trial % 10, 2.0);
    const PointTriangulation ml = TriangulatePointMl(track.views);
    const PointTriangulation dlt = TriangulatePointDlt(track.views);
    ASSERT_TRUE(ml.ok() && dlt.ok());
    EXPECT_LE(ml.squared_error, dlt.squared_error * (1.0 + 1e-12));
    const double e = SquaredError(track.views, ml.point);
    EXPECT_NEAR(e, ml.squared_error, 1e-9 * e);
    const double h = 1e-4;
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        Eigen::Vector3d x = ml.point;
        x(axis) += sign * h;
        EXPECT_GE(SquaredError(track.views, x), e * (1.0 - 1e-12));
      }
    }
  }
}

}  // namespace
}  // namespace plucker
