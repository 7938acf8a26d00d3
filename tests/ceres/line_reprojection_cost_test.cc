#include "plucker/ceres/line_reprojection_cost.h"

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

using colmap::testing::ExampleParams;

struct LineSetup {
  int model_id = 0;
  std::vector<double> params;
  double q[4];
  double t[3];
  double pose[7];
  double x[5];
  LineAnchor anchor;
  Eigen::Vector2d p1, p2;
};

// A camera ~5 units from a line (in front of it), a line block in an anchor frame, two observed
// endpoints a few pixels off the projection.
LineSetup MakeLineSetup(int model_id, std::mt19937_64* rng) {
  LineSetup s;
  s.model_id = model_id;
  s.params = ExampleParams(model_id);
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.4, testing::RandomUnit(rng)));
  const Eigen::Vector3d translation(0.1, -0.2, 5.0);
  s.q[0] = rotation.w();
  s.q[1] = rotation.x();
  s.q[2] = rotation.y();
  s.q[3] = rotation.z();
  for (int i = 0; i < 3; ++i) s.t[i] = translation(i);
  for (int i = 0; i < 4; ++i) s.pose[i] = s.q[i];
  for (int i = 0; i < 3; ++i) s.pose[4 + i] = s.t[i];
  const Eigen::Vector3d a = rotation.conjugate() * (Eigen::Vector3d(-0.9, -0.5, 4.5) - translation);
  const Eigen::Vector3d b = rotation.conjugate() * (Eigen::Vector3d(0.8, 0.6, 5.5) - translation);
  const PluckerLine line = PluckerLine::FromPoints(a, b).Normalized();
  s.anchor = MakeLineAnchor(line, 2.5);
  EXPECT_TRUE(PluckerToOrthonormal(LineInAnchorFrame(line, s.anchor).coords(), s.x));
  s.p1 = Eigen::Vector2d(250.0, 180.0);
  s.p2 = Eigen::Vector2d(420.0, 310.0);
  return s;
}

void ExpectGradientsCorrect(const ceres::CostFunction& cost, const std::vector<const ceres::Manifold*>& manifolds,
                            const std::vector<const double*>& blocks, double precision, const std::string& what) {
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-4;  // as in cost_functions_test.cc
  ceres::GradientChecker checker(&cost, &manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(blocks.data(), precision, &results)) << what << "\n" << results.error_log;
}

// Residuals and Jacobians of `cost` at `blocks`, one vector per block (row-major 2 × size).

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(LineReprojectionCostTest, AnalyticEqualsAutoDiffForEveryModelAndLayout) {
  std::mt19937_64 rng(21);
  for (const int model_id : colmap::CameraModelIds()) {
    const LineSetup s = MakeLineSetup(model_id, &rng);
    const std::string name = colmap::CameraModelIdToName(model_id);
    std::unique_ptr<ceres::CostFunction> reference(
        CreateAutoDiffLineReprojectionCost(model_id, s.p1, s.p2, 1.3, s.anchor));
    Eigen::Vector2d r_ref;
    const auto J_ref = testing::EvaluateWithJacobians(*reference, {s.q, s.t, s.x, s.params.data()}, &r_ref);

    // Rotation-translation layout: every block equal.
    std::unique_ptr<ceres::CostFunction> split(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kRotationTranslation, s.p1, s.p2, 1.3, s.anchor));
    Eigen::Vector2d r;
    const auto J = testing::EvaluateWithJacobians(*split, {s.q, s.t, s.x, s.params.data()}, &r);
    EXPECT_LT((r - r_ref).norm(), 1e-10 * (1.0 + r_ref.norm())) << name;
    for (int b = 0; b < 4; ++b) {
      for (size_t i = 0; i < J[b].size(); ++i) {
        EXPECT_NEAR(J[b][i], J_ref[b][i], 1e-10 * (1.0 + MaxAbs(J_ref[b]))) << name << " block " << b << " entry " << i;
      }
    }

    // Pose layout: the pose Jacobian is [rotation | translation].
    std::unique_ptr<ceres::CostFunction> pose(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kPose, s.p1, s.p2, 1.3, s.anchor));
    const auto J_pose = testing::EvaluateWithJacobians(*pose, {s.pose, s.x, s.params.data()}, &r);
    EXPECT_LT((r - r_ref).norm(), 1e-10 * (1.0 + r_ref.norm())) << name;
    for (int row = 0; row < 2; ++row) {
      for (int c = 0; c < 7; ++c) {
        const double expected = c < 4 ? J_ref[0][row * 4 + c] : J_ref[1][row * 3 + c - 4];
        EXPECT_NEAR(J_pose[0][row * 7 + c], expected, 1e-10 * (1.0 + MaxAbs(J_ref[0]))) << name;
      }
    }

    // Constant intrinsics: endpoints undistorted once, the distance in the ideal pinhole image. The
    // reference is the autodiff functor of a PINHOLE camera with the same focal lengths and principal
    // point, on the endpoints undistorted by the model's own CamFromImg (for a pinhole model: the same
    // camera): the same residuals and line Jacobian.
    std::unique_ptr<ceres::CostFunction> fixed(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kPose, s.p1, s.p2, 1.3, s.anchor, s.params.data()));
    ASSERT_EQ(fixed->parameter_block_sizes().size(), 2u);
    const bool one_focal = colmap::CameraModelParamsInfo(model_id).find("fy") == std::string::npos;
    const int nf = one_focal ? 1 : 2;
    std::vector<double> pinhole = {s.params[0], s.params[nf - 1], s.params[nf], s.params[nf + 1]};
    Eigen::Vector2d ideal[2];
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d n = colmap::CameraModelCamFromImg(model_id, s.params, k == 0 ? s.p1 : s.p2);
      ideal[k] = Eigen::Vector2d(pinhole[0] * n.x() / n.z() + pinhole[2], pinhole[1] * n.y() / n.z() + pinhole[3]);
    }
    std::unique_ptr<ceres::CostFunction> ideal_reference(
        CreateAutoDiffLineReprojectionCost(colmap::PinholeCameraModel::kModelId, ideal[0], ideal[1], 1.3, s.anchor));
    Eigen::Vector2d r_ideal;
    const auto J_ideal = testing::EvaluateWithJacobians(*ideal_reference, {s.q, s.t, s.x, pinhole.data()}, &r_ideal);
    Eigen::Vector2d r_fixed;
    const auto J_fixed = testing::EvaluateWithJacobians(*fixed, {s.pose, s.x}, &r_fixed);
    EXPECT_LT((r_fixed - r_ideal).norm(), 1e-8 * (1.0 + r_ideal.norm())) << name;
    for (size_t i = 0; i < J_fixed[1].size(); ++i) {
      EXPECT_NEAR(J_fixed[1][i], J_ideal[2][i], 1e-8 * (1.0 + MaxAbs(J_ideal[2]))) << name;
    }
    // With free intrinsics a distorting model measures in the image, not in the ideal image.
    if (model_id != colmap::SimplePinholeCameraModel::kModelId && model_id != colmap::PinholeCameraModel::kModelId) {
      EXPECT_GT((r_ref - r_ideal).norm(), 1e-6) << name;
    }
  }
  EXPECT_EQ(CreateAnalyticLineReprojectionCost(99, PoseLayout::kPose, Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()),
            nullptr);
}

TEST(LineReprojectionCostTest, GradientCheckerPassesForEveryModelAndLayout) {
  std::mt19937_64 rng(22);
  const ceres::QuaternionManifold quaternion;
  const ceres::ProductManifold<ceres::QuaternionManifold, ceres::EuclideanManifold<3>> pose_manifold;
  const OrthonormalLineManifold line_manifold;
  for (const int model_id : colmap::CameraModelIds()) {
    const LineSetup s = MakeLineSetup(model_id, &rng);
    const std::string name = colmap::CameraModelIdToName(model_id);
    std::unique_ptr<ceres::CostFunction> split(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kRotationTranslation, s.p1, s.p2, 0.8, s.anchor));
    ExpectGradientsCorrect(*split, {&quaternion, nullptr, &line_manifold, nullptr}, {s.q, s.t, s.x, s.params.data()},
                           1e-5, name);
    std::unique_ptr<ceres::CostFunction> pose(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kPose, s.p1, s.p2, 0.8, s.anchor));
    ExpectGradientsCorrect(*pose, {&pose_manifold, &line_manifold, nullptr}, {s.pose, s.x, s.params.data()}, 1e-5,
                           name);
    std::unique_ptr<ceres::CostFunction> fixed(
        CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kPose, s.p1, s.p2, 0.8, s.anchor, s.params.data()));
    ExpectGradientsCorrect(*fixed, {&pose_manifold, &line_manifold}, {s.pose, s.x}, 1e-6, name);
  }
}

TEST(LineReprojectionCostTest, AmbientJacobiansAreExactOffTheUnitSphere) {
  // Ceres differentiates in the ambient space before projecting onto the tangent space; the analytic
  // Jacobians must be those of the formulas (UnitQuaternionRotatePoint, the 1/|p|² of the line block)
  // also where the quaternions are not unit, or the checker without manifolds would catch them.
  std::mt19937_64 rng(23);
  LineSetup s = MakeLineSetup(1, &rng);
  for (int i = 0; i < 4; ++i) s.q[i] *= 1.1;
  for (int i = 0; i < 4; ++i) s.x[i] *= 0.9;
  std::unique_ptr<ceres::CostFunction> split(
      CreateAnalyticLineReprojectionCost(1, PoseLayout::kRotationTranslation, s.p1, s.p2, 1.0, s.anchor));
  ExpectGradientsCorrect(*split, {nullptr, nullptr, nullptr, nullptr}, {s.q, s.t, s.x, s.params.data()}, 1e-6,
                         "PINHOLE, non-unit quaternions");
}

}  // namespace
}  // namespace plucker
