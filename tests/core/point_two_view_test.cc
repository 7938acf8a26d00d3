#include "plucker/triangulation/point_two_view.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/point_ml.h"
#include "plucker/triangulation/trifocal_tensor.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

TEST(PointTwoViewTest, NoiseFreeDataGivesTheExactPoint) {
  std::mt19937 rng(60);
  for (int trial = 0; trial < 100; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 2, 0.0);
    const PointTriangulation result = TriangulatePointTwoView(track.views);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_LT((result.point - track.point).norm(), 1e-9 * (track.point - CameraCenter(track.views[0].P)).norm());
  }
}

TEST(PointTwoViewTest, RejectsOtherViewCounts) {
  std::mt19937 rng(61);
  const PointTriangulation result = TriangulatePointTwoView(testing::RandomPointTrack(rng, 3, 0.0).views);
  EXPECT_EQ(result.status, PointTriangulationStatus::kFailed);
  EXPECT_NE(result.message.find("exactly 2"), std::string::npos);
}

TEST(PointTwoViewTest, BestConditionedViewPairHasTheLargestAngleAtThePoint) {
  // Independent: on noise-free tracks the angle between two viewing rays is the angle at the point
  // between the directions to the two camera centres.
  std::mt19937 rng(63);
  for (int trial = 0; trial < 200; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3 + trial % 8, 0.0);
    double best = -1.0;
    std::pair<int, int> expected;
    for (size_t i = 0; i < track.views.size(); ++i) {
      for (size_t j = i + 1; j < track.views.size(); ++j) {
        const Eigen::Vector3d a = (CameraCenter(track.views[i].P) - track.point).normalized();
        const Eigen::Vector3d b = (CameraCenter(track.views[j].P) - track.point).normalized();
        if (a.cross(b).norm() > best) best = a.cross(b).norm(), expected = {static_cast<int>(i), static_cast<int>(j)};
      }
    }
    EXPECT_EQ(BestConditionedViewPair(track.views), expected) << trial;
  }
}

// The optimum by an independent route (ML over X), and the epipolar constraint at the corrected points,
// checked with F from the original cameras.
TEST(PointTwoViewTest, MatchesMlAndSatisfiesTheEpipolarConstraint) {
  std::mt19937 rng(62);
  int agree = 0;
  const int kTracks = 2000;
  for (int trial = 0; trial < kTracks; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 2, trial % 2 == 0 ? 1.0 : 5.0);
    const PointTriangulation two = TriangulatePointTwoView(track.views);
    const PointTriangulation ml = TriangulatePointMl(track.views);
    // Points next to the baseline (observations at the epipoles) may fail to converge: counted, reported.
    if (!two.has_point() || !ml.has_point()) continue;
    if (std::abs(two.squared_error - ml.squared_error) < 1e-8 * ml.squared_error) {
      ++agree;
    } else {
      std::printf("trial %d: two-view E = %.10g (%d iterations), ml E = %.10g, angle %.3f\n", trial, two.squared_error,
                  two.iterations, ml.squared_error, two.triangulation_angle);
    }
    // The point's projections are the corrected points: they satisfy x1ᵀF x0 = 0.
    const Eigen::Matrix3d f = FundamentalFromCameras(track.views[0].P, track.views[1].P);
    const Eigen::Vector3d x0 = ProjectPoint(track.views[0].P, two.point).homogeneous();
    const Eigen::Vector3d x1 = ProjectPoint(track.views[1].P, two.point).homogeneous();
    EXPECT_LT(std::abs(x1.dot(f * x0)), 1e-10 * f.norm() * x0.norm() * x1.norm());
    // Kanatani's E is the pixel error over f0².
    EXPECT_NEAR(two.scaled_error * two.f0 * two.f0, two.squared_error, 1e-8 * (1.0 + two.squared_error));
  }
  EXPECT_GE(agree, 0.999 * kTracks);
}

}  // namespace
}  // namespace plucker
