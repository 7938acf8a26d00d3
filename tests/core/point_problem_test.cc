#include "plucker/triangulation/point_problem.h"

#include <gtest/gtest.h>

#include "support/point_test_helpers.h"

namespace plucker {
namespace {

// The normalised cameras map the normalised point to the scaled image points (x_k ∝ P_k·X_norm).
TEST(PointProblemTest, NormalisedFrameIsConsistent) {
  std::mt19937 rng(90);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 2 + trial % 6, 0.0);
    PointProblem problem;
    std::string message;
    ASSERT_EQ(BuildPointProblem(track.views, &problem, &message), PointTriangulationStatus::kOk) << message;
    EXPECT_EQ(problem.f0, 1000.0);
    const Eigen::Vector3d x_norm = (track.point - problem.center) / problem.scale;
    for (int k = 0; k < problem.num_views; ++k) {
      EXPECT_NEAR(problem.cameras[k].norm(), 1.0, 1e-12);
      const Eigen::Vector3d projected = (problem.cameras[k] * x_norm.homogeneous()).hnormalized().homogeneous();
      EXPECT_LT((projected - problem.points[k]).norm(), 1e-12);
    }
    // Both null-vector routes agree on consistent points.
    const Eigen::Vector4d a = LinearPointInNorm(problem, problem.points);
    const Eigen::Vector4d b = ConsistentPointInNorm(problem, problem.points);
    EXPECT_LT(std::min((a - b).norm(), (a + b).norm()), 1e-9);
    EXPECT_LT((a.hnormalized() - x_norm).norm(), 1e-9 * (1.0 + x_norm.norm()));
  }
}

// The repeated-image check names the same pair as a scan of all pairs, also on long tracks (where it
// sorts instead of comparing every pair).
TEST(PointProblemTest, RepeatedImageIsNamedOnShortAndLongTracks) {
  std::mt19937 rng(92);
  for (const int m : {8, 40}) {
    testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
    for (int k = 0; k < m; ++k) track.views[k].image_id = 100 + k;
    PointProblem problem;
    std::string message;
    ASSERT_EQ(BuildPointProblem(track.views, &problem, &message), PointTriangulationStatus::kOk) << message;
    // Three views of image 102 and a later pair: the first repeat is view 4 (of view 2).
    track.views[4].image_id = 102;
    track.views[m - 1].image_id = 102;
    track.views[m - 2].image_id = 101;
    ASSERT_EQ(BuildPointProblem(track.views, &problem, &message), PointTriangulationStatus::kFailed);
    EXPECT_NE(message.find("views 2 and 4 are the same image (id 102)"), std::string::npos) << m << ": " << message;
    // Brute force agrees on random repeats.
    std::uniform_int_distribution<int> id(0, m);
    for (int trial = 0; trial < 50; ++trial) {
      for (int k = 0; k < m; ++k) track.views[k].image_id = id(rng) - 1;  // -1: unknown, never repeats
      int j_expected = -1, k_expected = -1;
      for (int k = 1; k < m && k_expected < 0; ++k) {
        for (int j = 0; j < k && track.views[k].image_id >= 0; ++j) {
          if (track.views[j].image_id == track.views[k].image_id) {
            j_expected = j;
            k_expected = k;
            break;
          }
        }
      }
      const PointTriangulationStatus status = BuildPointProblem(track.views, &problem, &message);
      if (k_expected < 0) {
        EXPECT_EQ(status, PointTriangulationStatus::kOk) << message;
      } else {
        EXPECT_NE(message.find("views " + std::to_string(j_expected) + " and " + std::to_string(k_expected) + " "),
                  std::string::npos)
            << message;
      }
    }
  }
}

TEST(PointProblemTest, FallsBackWithoutImageSize) {
  std::mt19937 rng(91);
  testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3, 0.0);
  for (PointObservation& view : track.views) view.width = view.height = 0.0;
  PointProblem problem;
  std::string message;
  ASSERT_EQ(BuildPointProblem(track.views, &problem, &message), PointTriangulationStatus::kOk);
  EXPECT_GE(problem.f0, 1.0);
}

}  // namespace
}  // namespace plucker
