#include "plucker/triangulation/point_dlt.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

TEST(PointDltTest, NoiseFreeDataGivesTheExactPoint) {
  std::mt19937 rng(50);
  for (int m = 2; m <= 31; ++m) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
    const PointTriangulation result = TriangulatePointDlt(track.views);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LT((result.point - track.point).norm(), 1e-9 * (track.point - CameraCenter(track.views[0].P)).norm());
    EXPECT_EQ(result.iterations, 0);
  }
}

// The normalisation makes the solution independent of each camera's sign and scale.
TEST(PointDltTest, InvariantToCameraScaleAndSign) {
  std::mt19937 rng(51);
  for (int trial = 0; trial < 50; ++trial) {
    testing::SyntheticTrack track = testing::RandomPointTrack(rng, 2 + trial % 8, 2.0);
    const PointTriangulation a = TriangulatePointDlt(track.views);
    for (size_t k = 0; k < track.views.size(); ++k) track.views[k].P *= (k % 2 == 0 ? -1.0 : 1.0) * (0.01 + k);
    const PointTriangulation b = TriangulatePointDlt(track.views);
    ASSERT_TRUE(a.has_point() && b.has_point());
    EXPECT_LT((a.point - b.point).norm(), 1e-9 * (1.0 + a.point.norm()));
  }
}

// Noisy data: the reprojection error reported is that of the returned point, recomputed here.
TEST(PointDltTest, ReportsTheReprojectionErrorOfItsPoint) {
  std::mt19937 rng(52);
  const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 6, 1.0);
  const PointTriangulation result = TriangulatePointDlt(track.views);
  ASSERT_TRUE(result.ok());
  double sum = 0.0;
  for (size_t k = 0; k < track.views.size(); ++k) {
    const double e = (ProjectPoint(track.views[k].P, result.point) - track.views[k].point).norm();
    EXPECT_NEAR(result.reprojection_errors[k], e, 1e-9);
    sum += e * e;
  }
  EXPECT_NEAR(result.squared_error, sum, 1e-9);
}

}  // namespace
}  // namespace plucker
