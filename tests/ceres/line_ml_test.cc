#include "plucker/ceres/line_ml.h"

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/sim/line_scene.h"
#include "plucker/triangulation/line_opta.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

// ½ Σ squared pixel distances of the measured points to the line's images, computed with the
// projective camera's own line projection (independent of the Ceres functor).
double ReprojectionCost(const std::vector<LineObservation>& views, const PluckerLine& line) {
  double cost = 0.0;
  for (const LineObservation& view : views) {
    const Eigen::Vector3d l = ProjectLine(view.P, line);
    for (const Eigen::Vector2d& x : view.points) cost += 0.5 * std::pow(l.dot(x.homogeneous()), 2);
  }
  return cost;
}

// The same ML problem solved by Ceres (GeneralCameraLineCost on OrthonormalLineManifold, DENSE_QR, the
// tolerances of LineMlOptions), from the same start in the same frame: what `ml` was before it had its
// own Levenberg–Marquardt. Returns the final cost, ½ Σ r² in pixels².
double CeresMlCost(const std::vector<LineObservation>& views, const PluckerLine& start) {
  AlgebraicLineProblem problem;
  std::string message;
  EXPECT_EQ(BuildAlgebraicLineProblem(views, &problem, &message), TriangulationStatus::kOk);
  const PluckerLine start_in_norm = problem.ToNormalized(start);
  const LineAnchor anchor = MakeLineAnchor(start_in_norm, 1.0);
  Eigen::Matrix4d world_from_anchor = Eigen::Matrix4d::Identity();
  world_from_anchor.topLeftCorner<3, 3>() *= problem.scale;
  world_from_anchor.topRightCorner<3, 1>() = problem.scale * anchor.origin + problem.center;
  double x[kOrthonormalLineAmbientSize];
  EXPECT_TRUE(PluckerToOrthonormal(LineInAnchorFrame(start_in_norm, anchor).coords(), x));
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ceres_problem.AddParameterBlock(x, kOrthonormalLineAmbientSize, new OrthonormalLineManifold);
  for (const LineObservation& view : views) {
    const Matrix36d line_projection = LineProjectionMatrix(view.P * world_from_anchor);
    for (const Eigen::Vector2d& point : view.points) {
      ceres_problem.AddResidualBlock(GeneralCameraLineCost::Create(line_projection, point), nullptr, x);
    }
  }
  const LineMlOptions defaults;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = defaults.max_iterations;
  options.function_tolerance = defaults.function_tolerance;
  options.gradient_tolerance = defaults.gradient_tolerance;
  options.parameter_tolerance = defaults.parameter_tolerance;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &ceres_problem, &summary);
  EXPECT_TRUE(summary.IsSolutionUsable());
  return summary.final_cost;
}

TEST(LineMlTest, SameMinimumAsCeres) {
  std::mt19937_64 rng(25);
  double worst = 0.0;
  for (const int num_views : {3, 6, 12}) {
    const LineScene scene = MakeTwoPlaneScene(num_views);
    for (int trial = 0; trial < 5; ++trial) {
      for (const Segment3D& segment : scene.segments) {
        const std::vector<LineObservation> views = ObserveSegment(scene, segment, 20, 1.5, &rng);
        const LineMlResult ml = RefineLineMl(views);
        ASSERT_TRUE(ml.triangulation.ok()) << ml.triangulation.message;
        const double ceres_cost = CeresMlCost(views, ml.start.line);
        const double relative = std::abs(ml.final_cost - ceres_cost) / ceres_cost;
        worst = std::max(worst, relative);
        EXPECT_LT(relative, 1e-9) << num_views << " views: plucker " << ml.final_cost << ", Ceres " << ceres_cost;
        // And the reported cost is the cost of the returned line (independent evaluation).
        EXPECT_NEAR(ml.final_cost, ReprojectionCost(views, ml.triangulation.line), 1e-9 * ml.final_cost);
      }
    }
  }
  std::printf("worst relative difference of the final cost from Ceres': %.2e\n", worst);
}

TEST(LineMlTest, LowerRms3dErrorThanOptaAndNeverAHigherCost) {
  // The paper's simulated scene (6 views, 20 points per segment, σ = 1.5 px).
  const LineScene scene = MakeTwoPlaneScene(6);
  std::mt19937_64 rng(21);
  double sum_opta = 0.0, sum_ml = 0.0;
  int count = 0;
  for (int trial = 0; trial < 25; ++trial) {
    for (const Segment3D& segment : scene.segments) {
      const std::vector<LineObservation> views = ObserveSegment(scene, segment, 20, 1.5, &rng);
      const LineMlResult ml = RefineLineMl(views);
      ASSERT_TRUE(ml.triangulation.ok()) << ml.triangulation.message;
      const LineTriangulation opta = TriangulateLineOpta(views);
      ASSERT_TRUE(opta.ok());
      EXPECT_LT((ml.start.line.coords() - opta.line.coords()).norm(), 1e-12);
      // Never worse than the start, by Ceres' cost and by an independent evaluation.
      EXPECT_LE(ml.final_cost, ml.initial_cost);
      EXPECT_NEAR(ml.initial_cost, ReprojectionCost(views, opta.line), 1e-9 * (1.0 + ml.initial_cost));
      EXPECT_LE(ReprojectionCost(views, ml.triangulation.line), ReprojectionCost(views, opta.line) * (1.0 + 1e-12));
      EXPECT_EQ(ml.num_residuals, 6 * 20);
      sum_opta += std::pow(QuasiRiemannianLineDistance(opta.line, segment.Line()), 2);
      sum_ml += std::pow(QuasiRiemannianLineDistance(ml.triangulation.line, segment.Line()), 2);
      ++count;
    }
  }
  const double rms_opta = std::sqrt(sum_opta / count);
  const double rms_ml = std::sqrt(sum_ml / count);
  std::printf("RMS d_QR over %d lines: OPTa %.4e, ML %.4e\n", count, rms_opta, rms_ml);
  EXPECT_LT(rms_ml, rms_opta);
}

TEST(LineMlTest, NoiseFreeTracksGiveTheTrueLineAlsoFarFromTheOrigin) {
  std::mt19937_64 rng(22);
  for (const double offset : {0.0, 1e3, 1e6}) {
    for (int trial = 0; trial < 10; ++trial) {
      testing::RandomTrack track =
          testing::MakeRandomTrack(&rng, 4, 0.0, 2, Eigen::Vector3d(offset, -offset, 0.5 * offset));
      const LineTriangulation ml = TriangulateLineMl(track.views);
      ASSERT_TRUE(ml.ok()) << ml.message;
      // Compared in the track's own frame (the metric is not frame invariant; far away lines would
      // compare as equal in raw world coordinates).
      AlgebraicLineProblem problem;
      std::string message;
      ASSERT_EQ(BuildAlgebraicLineProblem(track.views, &problem, &message), TriangulationStatus::kOk);
      const double ml_error =
          QuasiRiemannianLineDistance(problem.ToNormalized(ml.line), problem.ToNormalized(track.truth));
      const double opta_error = QuasiRiemannianLineDistance(problem.ToNormalized(TriangulateLineOpta(track.views).line),
                                                            problem.ToNormalized(track.truth));
      if (offset < 1e6) {
        EXPECT_LT(ml_error, 1e-7) << offset;
      } else {
        // 1e6 scene sizes away, a unit world Plücker vector has |d| ~ 1e-6 and carries the line only to
        // ~1e-5 (in the track frame) for every method; ML must not lose anything beyond that.
        EXPECT_LE(ml_error, 1.01 * opta_error + 1e-9);
      }
    }
  }
}

TEST(LineMlTest, NoisyTracksFarFromTheOriginImproveOnOpta) {
  std::mt19937_64 rng(23);
  int lower = 0;
  for (int trial = 0; trial < 40; ++trial) {
    testing::RandomTrack track = testing::MakeRandomTrack(&rng, 5, 1.0, 10, Eigen::Vector3d(2e4, 1e4, -3e4));
    const LineMlResult ml = RefineLineMl(track.views);
    ASSERT_TRUE(ml.triangulation.ok()) << ml.triangulation.message;
    EXPECT_LE(ml.final_cost, ml.initial_cost);
    if (ml.final_cost < ml.initial_cost) ++lower;
  }
  EXPECT_GT(lower, 30);
}

TEST(LineMlTest, RegistryAndBadInput) {
  EXPECT_EQ(FindLineTriangulatorWithCeres("ml"), static_cast<LineTriangulator>(&TriangulateLineMl));
  EXPECT_EQ(FindLineTriangulatorWithCeres("opta"), FindLineTriangulator("opta"));
  EXPECT_EQ(FindLineTriangulatorWithCeres("nonsense"), nullptr);
  EXPECT_EQ(FindConfigurableLineTriangulatorWithCeres("ml"),
            static_cast<ConfigurableLineTriangulator>(&TriangulateLineMl));
  EXPECT_EQ(FindConfigurableLineTriangulatorWithCeres("opta"), FindConfigurableLineTriangulator("opta"));
  EXPECT_EQ(FindConfigurableLineTriangulatorWithCeres("nonsense"), nullptr);
  const std::vector<std::string> names = LineTriangulatorNamesWithCeres();
  EXPECT_NE(std::find(names.begin(), names.end(), "ml"), names.end());
  std::mt19937_64 rng(24);
  testing::RandomTrack track = testing::MakeRandomTrack(&rng, 3, 1.0);
  track.views[1].points[0].x() = std::numeric_limits<double>::quiet_NaN();
  const LineTriangulation bad = TriangulateLineMl(track.views);
  EXPECT_FALSE(bad.ok());
  EXPECT_FALSE(bad.message.empty());
  track.views.resize(1);
  EXPECT_FALSE(TriangulateLineMl(track.views).ok());
}

}  // namespace
}  // namespace plucker
