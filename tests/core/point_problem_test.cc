#include "plucker/triangulation/point_problem.h"

#include <gtest/gtest.h>

#include "support/point_test_helpers.h"

namespace plucker {
namespace {

// The normalised cameras map the normalised point to the scaled image points (x_k ∝ P_k·X_norm).
TEST(PointProblemTest, NormalisedFrameIsConsistent) {
  std::mt19937 rng(90);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::SyntheticTrack track = testing::RandomTrack(rng, 2 + trial % 6, 0.0);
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

TEST(PointProblemTest, FallsBackWithoutImageSize) {
  std::mt19937 rng(91);
  testing::SyntheticTrack track = testing::RandomTrack(rng, 3, 0.0);
  for (PointObservation& view : track.views) view.width = view.height = 0.0;
  PointProblem problem;
  std::string message;
  ASSERT_EQ(BuildPointProblem(track.views, &problem, &message), PointTriangulationStatus::kOk);
  EXPECT_GE(problem.f0, 1.0);
}

}  // namespace
}  // namespace plucker
