#include "plucker/ceres/cost_functions.h"

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/algebraic_line_problem.h"
#include "plucker/triangulation/line_lina.h"
#include "plucker/triangulation/line_opta.h"
#include "support/colmap_test_util.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

using colmap::testing::ExampleParams;

// A camera looking at the origin from ~5 units, and the pieces a functor needs.
struct CameraSetup {
  Eigen::Quaterniond rotation;  // cam_from_world
  Eigen::Vector3d translation;
  std::vector<double> params;
  int model_id = 0;

  double q[4];
  Eigen::Vector2d Project(const Eigen::Vector3d& world) const {
    return colmap::CameraModelImgFromCam(model_id, params, rotation * world + translation);
  }
  // K of the ideal pinhole camera with the same focal lengths and principal point.
  Eigen::Matrix3d PinholeK() const {
    const int num_focal = colmap::CameraModelParamsInfo(model_id).find("fy") == std::string::npos ? 1 : 2;
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    K(0, 0) = params[0];
    K(1, 1) = num_focal == 1 ? params[0] : params[1];
    K(0, 2) = params[num_focal];
    K(1, 2) = params[num_focal + 1];
    return K;
  }
};

CameraSetup MakeSetup(int model_id, std::mt19937_64* rng) {
  CameraSetup s;
  s.model_id = model_id;
  s.params = ExampleParams(model_id);
  s.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, testing::RandomUnit(rng)));
  s.translation = Eigen::Vector3d(0.1, -0.2, 5.0);
  s.q[0] = s.rotation.w();
  s.q[1] = s.rotation.x();
  s.q[2] = s.rotation.y();
  s.q[3] = s.rotation.z();
  return s;
}

// World point whose camera-frame position is (x, y, z).
Eigen::Vector3d WorldFromCam(const CameraSetup& s, const Eigen::Vector3d& in_cam) {
  return s.rotation.conjugate() * (in_cam - s.translation);
}

void ExpectGradientsCorrect(const ceres::CostFunction& cost, const std::vector<const ceres::Manifold*>& manifolds,
                            const std::vector<const double*>& blocks, double precision) {
  ceres::NumericDiffOptions options;
  // The checker differentiates with Ridders' method; its default first step (1% of each coordinate) is
  // too coarse for pixel residuals, which are strongly curved at that scale.
  options.ridders_relative_initial_step_size = 1e-4;
  ceres::GradientChecker checker(&cost, &manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(blocks.data(), precision, &results)) << results.error_log;
}

TEST(CostFunctionsTest, PointReprojectionMatchesProjectionAndGradientsForEveryModel) {
  std::mt19937_64 rng(11);
  const ceres::QuaternionManifold quaternion;
  for (const int model_id : colmap::CameraModelIds()) {
    const CameraSetup s = MakeSetup(model_id, &rng);
    const Eigen::Vector3d point = WorldFromCam(s, Eigen::Vector3d(0.6, -0.4, 5.0));
    const Eigen::Vector2d observed = s.Project(point) + Eigen::Vector2d(0.7, -1.3);
    std::unique_ptr<ceres::CostFunction> cost(CreatePointReprojectionCost(model_id, observed));
    ASSERT_NE(cost, nullptr) << model_id;
    const std::vector<const double*> blocks = {s.q, s.translation.data(), point.data(), s.params.data()};
    Eigen::Vector2d residual;
    ASSERT_TRUE(cost->Evaluate(blocks.data(), residual.data(), nullptr));
    EXPECT_LT((residual - Eigen::Vector2d(-0.7, 1.3)).norm(), 1e-9) << colmap::CameraModelIdToName(model_id);
    // 1e-5: the high-order distortion coefficients have Jacobian entries ~1e-6, known to ~1e-11 absolute.
    ExpectGradientsCorrect(*cost, {&quaternion, nullptr, nullptr, nullptr}, blocks, 1e-5);
  }
  EXPECT_EQ(CreatePointReprojectionCost(99, Eigen::Vector2d::Zero()), nullptr);
}

// The distance from `pixel` to the image of the 3D line through a and b (its points a + λ(b − a)
// projected with the camera's distortion), by a dense search over λ and a golden-section refinement.
double DistanceToImageOfLine(const CameraSetup& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector2d& pixel) {
  const auto distance_at = [&](double lambda) { return (s.Project(a + lambda * (b - a)) - pixel).norm(); };
  double best = 0.0;
  for (double lambda = -0.5; lambda <= 1.5; lambda += 1e-4) {
    if (distance_at(lambda) < distance_at(best)) best = lambda;
  }
  double lo = best - 1e-4, hi = best + 1e-4;
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double m1 = hi - golden * (hi - lo), m2 = lo + golden * (hi - lo);
    (distance_at(m1) < distance_at(m2) ? hi : lo) = distance_at(m1) < distance_at(m2) ? m2 : m1;
  }
  return distance_at(0.5 * (lo + hi));
}

TEST(CostFunctionsTest, LineReprojectionIsTheDistanceToTheImageOfTheLineForEveryModel) {
  std::mt19937_64 rng(12);
  const ceres::QuaternionManifold quaternion;
  const OrthonormalLineManifold line_manifold;
  for (const int model_id : colmap::CameraModelIds()) {
    const CameraSetup s = MakeSetup(model_id, &rng);
    const Eigen::Vector3d a = WorldFromCam(s, Eigen::Vector3d(-0.9, -0.5, 4.5));
    const Eigen::Vector3d b = WorldFromCam(s, Eigen::Vector3d(0.8, 0.6, 5.5));
    const PluckerLine line = PluckerLine::FromPoints(a, b).Normalized();
    const Eigen::Vector2d p1 = s.Project(a + 0.1 * (b - a)) + Eigen::Vector2d(0.5, 1.5);
    const Eigen::Vector2d p2 = s.Project(a + 0.8 * (b - a)) + Eigen::Vector2d(-1.0, 0.25);
    double x[5];
    ASSERT_TRUE(PluckerToOrthonormal(line.coords(), x));
    const double weight = 1.7;
    std::unique_ptr<ceres::CostFunction> cost(CreateLineReprojectionCost(model_id, p1, p2, weight));
    ASSERT_NE(cost, nullptr);
    const std::vector<const double*> blocks = {s.q, s.translation.data(), x, s.params.data()};
    Eigen::Vector2d residual;
    ASSERT_TRUE(cost->Evaluate(blocks.data(), residual.data(), nullptr));
    // Independent: the distance, in the image, to the projected points of the 3D line (a curve under
    // distortion), found by search.
    for (int k = 0; k < 2; ++k) {
      const double distance = DistanceToImageOfLine(s, a, b, k == 0 ? p1 : p2);
      EXPECT_NEAR(std::abs(residual(k)), weight * distance, 1e-8) << colmap::CameraModelIdToName(model_id);
      EXPECT_GT(distance, 0.1);
    }
    // The functor's own derivatives (autodiff; under distortion the nearest curve point and the curve's
    // normal are held constant, exact at the nearest point) against the checker; the analytic cost that
    // CreateLineReprojectionCost returns must equal them (and passes the checker itself in
    // line_reprojection_cost_test.cc, at other configurations). Not for the two fisheye models here:
    // their highest coefficients (−2e-4, −1e-4) move the residual by ~1e-7 px per unit, and the checker's
    // numeric derivative of those entries is good only to ~1e-4 relative at this configuration (1.5e-5
    // before the residual measured in the image).
    std::unique_ptr<ceres::CostFunction> autodiff(CreateAutoDiffLineReprojectionCost(model_id, p1, p2, weight));
    if (model_id != colmap::OpenCVFisheyeCameraModel::kModelId &&
        model_id != colmap::ThinPrismFisheyeCameraModel::kModelId) {
      ExpectGradientsCorrect(*autodiff, {&quaternion, nullptr, &line_manifold, nullptr}, blocks, 1e-5);
    }
    {
      std::vector<std::vector<double>> ja, jb;
      std::vector<double*> pa, pb;
      for (const int32_t size : cost->parameter_block_sizes()) {
        ja.emplace_back(2 * size);
        jb.emplace_back(2 * size);
      }
      for (size_t k = 0; k < ja.size(); ++k) {
        pa.push_back(ja[k].data());
        pb.push_back(jb[k].data());
      }
      Eigen::Vector2d ra, rb;
      ASSERT_TRUE(autodiff->Evaluate(blocks.data(), ra.data(), pa.data()));
      ASSERT_TRUE(cost->Evaluate(blocks.data(), rb.data(), pb.data()));
      EXPECT_LT((ra - rb).norm(), 1e-12 * (1.0 + ra.norm()));
      for (size_t k = 0; k < ja.size(); ++k) {
        for (size_t i = 0; i < ja[k].size(); ++i) EXPECT_NEAR(jb[k][i], ja[k][i], 1e-10 * (1.0 + std::abs(ja[k][i])));
      }
    }

    // Noise-free endpoints give zero residuals.
    std::unique_ptr<ceres::CostFunction> exact(CreateLineReprojectionCost(model_id, s.Project(a), s.Project(b)));
    ASSERT_TRUE(exact->Evaluate(blocks.data(), residual.data(), nullptr));
    EXPECT_LT(residual.norm(), 1e-8) << colmap::CameraModelIdToName(model_id);
  }
}

TEST(CostFunctionsTest, AnchoredLineGivesTheSameResidual) {
  std::mt19937_64 rng(13);
  const ceres::QuaternionManifold quaternion;
  const OrthonormalLineManifold line_manifold;
  const CameraSetup s = MakeSetup(4, &rng);
  const Eigen::Vector3d a = WorldFromCam(s, Eigen::Vector3d(-0.9, -0.5, 4.5));
  const Eigen::Vector3d b = WorldFromCam(s, Eigen::Vector3d(0.8, 0.6, 5.5));
  const PluckerLine line = PluckerLine::FromPoints(a, b).Normalized();
  const Eigen::Vector2d p1(100.0, 120.0), p2(400.0, 300.0);
  const LineAnchor anchor = MakeLineAnchor(line, 3.0);
  const PluckerLine anchored = LineInAnchorFrame(line, anchor);
  // Distance 1 from the anchored frame's origin: |m| = |d|.
  EXPECT_NEAR(anchored.moment().norm(), anchored.direction().norm(), 1e-12);
  EXPECT_LT((LineInWorldFrame(anchored, anchor).SignAlignedTo(line).coords() - line.coords()).norm(), 1e-12);
  double x_world[5], x_anchor[5];
  ASSERT_TRUE(PluckerToOrthonormal(line.coords(), x_world));
  ASSERT_TRUE(PluckerToOrthonormal(anchored.coords(), x_anchor));
  EXPECT_NEAR(x_anchor[4], M_PI / 4, 1e-12);
  std::unique_ptr<ceres::CostFunction> plain(CreateLineReprojectionCost(4, p1, p2));
  std::unique_ptr<ceres::CostFunction> with_anchor(CreateLineReprojectionCost(4, p1, p2, 1.0, anchor));
  Eigen::Vector2d r_plain, r_anchor;
  std::vector<const double*> blocks = {s.q, s.translation.data(), x_world, s.params.data()};
  ASSERT_TRUE(plain->Evaluate(blocks.data(), r_plain.data(), nullptr));
  blocks[2] = x_anchor;
  ASSERT_TRUE(with_anchor->Evaluate(blocks.data(), r_anchor.data(), nullptr));
  EXPECT_LT((r_plain.cwiseAbs() - r_anchor.cwiseAbs()).norm(), 1e-9);
  ExpectGradientsCorrect(*with_anchor, {&quaternion, nullptr, &line_manifold, nullptr}, blocks, 1e-6);
}

TEST(CostFunctionsTest, GeneralCameraLineCostIsThePixelDistance) {
  std::mt19937_64 rng(14);
  const OrthonormalLineManifold line_manifold;
  const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 3, 1.0);
  double x[5];
  ASSERT_TRUE(PluckerToOrthonormal(track.truth.coords(), x));
  for (const LineObservation& view : track.views) {
    const Eigen::Vector3d l = ProjectLine(view.P, track.truth);
    for (const Eigen::Vector2d& point : view.points) {
      std::unique_ptr<ceres::CostFunction> cost(
          GeneralCameraLineCost::Create(LineProjectionMatrix(view.P), point, 2.0));
      const double* blocks[] = {x};
      double residual = 0.0;
      ASSERT_TRUE(cost->Evaluate(blocks, &residual, nullptr));
      EXPECT_NEAR(std::abs(residual), 2.0 * std::abs(l.dot(point.homogeneous())), 1e-9);
      ExpectGradientsCorrect(*cost, {&line_manifold}, {x}, 1e-7);
    }
  }
}

TEST(CostFunctionsTest, AlgebraicLineCostIsLtAL) {
  std::mt19937_64 rng(15);
  const OrthonormalLineManifold line_manifold;
  for (int trial = 0; trial < 5; ++trial) {
    const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 4, 1.0, 5);
    AlgebraicLineProblem problem;
    std::string message;
    ASSERT_EQ(BuildAlgebraicLineProblem(track.views, &problem, &message), TriangulationStatus::kOk) << message;
    const PluckerLine line_in_norm = problem.ToNormalized(testing::RandomLine(&rng));
    double x[5];
    ASSERT_TRUE(PluckerToOrthonormal(line_in_norm.coords(), x));
    std::unique_ptr<ceres::CostFunction> cost(AlgebraicLineCost::Create(problem.A));
    const double* blocks[] = {x};
    Vector6d residuals;
    ASSERT_TRUE(cost->Evaluate(blocks, residuals.data(), nullptr));
    const Vector6d L = line_in_norm.coords();
    EXPECT_NEAR(residuals.squaredNorm(), L.dot(problem.A * L), 1e-12 * problem.A.trace());
    ExpectGradientsCorrect(*cost, {&line_manifold}, {x}, 1e-7);
  }
}

TEST(CostFunctionsTest, MinimisingTheAlgebraicCostOnTheManifoldReachesOpta) {
  // min LᵀAL on the Klein quadric by Ceres (functor + manifold), from LINa, against OPTa's certified
  // optimum.
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 5, 2.0, 4);
    AlgebraicLineProblem problem;
    std::string message;
    ASSERT_EQ(BuildAlgebraicLineProblem(track.views, &problem, &message), TriangulationStatus::kOk) << message;
    const LineTriangulation lina = TriangulateLineLina(track.views);
    ASSERT_TRUE(lina.ok());
    double x[5];
    ASSERT_TRUE(PluckerToOrthonormal(problem.ToNormalized(lina.line).coords(), x));
    ceres::Problem ceres_problem;
    ceres_problem.AddParameterBlock(x, 5, new OrthonormalLineManifold);
    ceres_problem.AddResidualBlock(AlgebraicLineCost::Create(problem.A), nullptr, x);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-20;
    options.parameter_tolerance = 1e-14;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &ceres_problem, &summary);
    const OptaSolution opta = SolveOpta(problem.A);
    EXPECT_NEAR(2.0 * summary.final_cost, opta.cost, 1e-10 * problem.A.trace());
    EXPECT_LE(2.0 * summary.final_cost, lina.algebraic_cost * (1.0 + 1e-12));
  }
}

}  // namespace
}  // namespace plucker
