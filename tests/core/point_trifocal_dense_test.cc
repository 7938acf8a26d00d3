#include "plucker/triangulation/point_trifocal_dense.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/point_ml.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

TEST(PointTrifocalDenseTest, NoiseFreeDataGivesTheExactPoint) {
  std::mt19937 rng(80);
  for (int m = 2; m <= 12; ++m) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
    const PointTriangulation result = TriangulatePointTrifocalDense(track.views);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LT((result.point - track.point).norm(), 1e-9 * (track.point - CameraCenter(track.views[0].P)).norm());
  }
}

// The paper's algorithm as written reaches the ML optimum (the reference the banded solver is tested
// against must itself be right).
TEST(PointTrifocalDenseTest, AgreesWithMl) {
  std::mt19937 rng(81);
  int agree = 0;
  const int kTracks = 500;
  for (int trial = 0; trial < kTracks; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3 + trial % 8, 1.0);
    const PointTriangulation dense = TriangulatePointTrifocalDense(track.views);
    const PointTriangulation ml = TriangulatePointMl(track.views);
    ASSERT_TRUE(dense.has_point() && ml.has_point()) << dense.message;
    if (std::abs(dense.squared_error - ml.squared_error) < 1e-8 * ml.squared_error) ++agree;
  }
  EXPECT_GE(agree, 0.998 * kTracks);
}

}  // namespace
}  // namespace plucker
