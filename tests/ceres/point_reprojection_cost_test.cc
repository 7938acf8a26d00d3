#include "plucker/ceres/point_reprojection_cost.h"

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <ceres/product_manifold.h>
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "plucker/ceres/cost_functions.h"
#include "support/colmap_test_util.h"
#include "support/cost_evaluation.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

// Residuals and Jacobians, one row-major 2 × size block each.

TEST(PointReprojectionCostTest, AnalyticEqualsAutoDiffAndPassesTheCheckerForEveryModel) {
  std::mt19937_64 rng(31);
  const ceres::ProductManifold<ceres::QuaternionManifold, ceres::EuclideanManifold<3>> pose_manifold;
  for (const int model_id : colmap::CameraModelIds()) {
    const std::string name = colmap::CameraModelIdToName(model_id);
    std::vector<double> params = colmap::testing::ExampleParams(model_id);
    const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.4, testing::RandomUnit(&rng)));
    double pose[7] = {rotation.w(), rotation.x(), rotation.y(), rotation.z(), 0.1, -0.2, 5.0};
    const Eigen::Vector3d point =
        rotation.conjugate() * (Eigen::Vector3d(0.6, -0.4, 5.0) - Eigen::Vector3d(0.1, -0.2, 5.0));
    const Eigen::Vector2d observed(330.0, 200.0);

    std::unique_ptr<ceres::CostFunction> reference(CreatePosePointReprojectionCost(model_id, observed));
    Eigen::Vector2d r_ref, r;
    const auto J_ref = testing::EvaluateWithJacobians(*reference, {pose, point.data(), params.data()}, &r_ref);
    std::unique_ptr<ceres::CostFunction> analytic(CreateAnalyticPointReprojectionCost(model_id, observed));
    const auto J = testing::EvaluateWithJacobians(*analytic, {pose, point.data(), params.data()}, &r);
    EXPECT_LT((r - r_ref).norm(), 1e-10 * (1.0 + r_ref.norm())) << name;
    for (size_t b = 0; b < J.size(); ++b) {
      double scale = 1.0;
      for (double v : J_ref[b]) scale = std::max(scale, std::abs(v));
      for (size_t i = 0; i < J[b].size(); ++i)
        EXPECT_NEAR(J[b][i], J_ref[b][i], 1e-10 * scale) << name << " " << b << " " << i;
    }
    std::unique_ptr<ceres::CostFunction> fixed(CreateAnalyticPointReprojectionCost(model_id, observed, params.data()));
    ASSERT_EQ(fixed->parameter_block_sizes().size(), 2u);
    const auto J_fixed = testing::EvaluateWithJacobians(*fixed, {pose, point.data()}, &r);
    EXPECT_LT((r - r_ref).norm(), 1e-10 * (1.0 + r_ref.norm())) << name;
    for (int b = 0; b < 2; ++b) {
      for (size_t i = 0; i < J_fixed[b].size(); ++i)
        EXPECT_NEAR(J_fixed[b][i], J[b][i], 1e-12 * (1.0 + std::abs(J[b][i])));
    }

    ceres::NumericDiffOptions options;
    options.ridders_relative_initial_step_size = 1e-4;  // as in cost_functions_test.cc
    const std::vector<const ceres::Manifold*> manifolds = {&pose_manifold, nullptr, nullptr};
    ceres::GradientChecker checker(analytic.get(), &manifolds, options);
    ceres::GradientChecker::ProbeResults results;
    const std::vector<const double*> blocks = {pose, point.data(), params.data()};
    EXPECT_TRUE(checker.Probe(blocks.data(), 1e-5, &results)) << name << "\n" << results.error_log;
    // Without manifolds: the ambient Jacobians, off the unit quaternion too.
    double scaled[7];
    for (int i = 0; i < 7; ++i) scaled[i] = pose[i] * (i < 4 ? 1.2 : 1.0);
    const std::vector<const ceres::Manifold*> none = {nullptr, nullptr, nullptr};
    ceres::GradientChecker ambient(analytic.get(), &none, options);
    const std::vector<const double*> scaled_blocks = {scaled, point.data(), params.data()};
    EXPECT_TRUE(ambient.Probe(scaled_blocks.data(), 1e-5, &results)) << name << "\n" << results.error_log;
  }
  EXPECT_EQ(CreateAnalyticPointReprojectionCost(99, Eigen::Vector2d::Zero()), nullptr);
}

}  // namespace
}  // namespace plucker
