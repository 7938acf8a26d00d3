// The joint point + line adjustment against known truth (issue 18): on simulated scenes with perturbed
// poses, the cameras after refinement are compared with the true ones (camera_comparison.h, after the
// similarity alignment by camera centres) with and without the lines, and with outlier line tracks
// under the plain and the robust line loss.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <string>

#include "plucker/evaluation/camera_comparison.h"
#include "plucker/evaluation/model_alignment.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/steps/refine.h"
#include "plucker/steps/triangulate.h"
#include "support/posed_box.h"

namespace plucker::steps {
namespace {

using colmap::Reconstruction;

struct Scene {
  Reconstruction input;
  Reconstruction reference;
};

Scene Simulate(int points, int lines, uint64_t seed) {
  const simulation::SimulationOptions options = testing::PosedBoxOptions(points, lines, seed);
  Scene scene;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &scene.input, &scene.reference, &error)) << error;
  return scene;
}

// The model without its line tracks: what a points-only adjustment refines.
Reconstruction WithoutLines(Reconstruction model) {
  for (auto& [key, segment] : model.segments2D) segment.line3D_id = colmap::kInvalidLine3DId;
  model.lines3D.clear();
  return model;
}

// Every `every`-th line track gets wrong members: in every second view its segment is moved by `px`
// pixels across itself (a parallel edge, as a window frame's two sides).
Reconstruction WithOutlierTracks(Reconstruction model, int every, double px) {
  for (auto& [key, segment] : model.segments2D) {
    if (!segment.HasLine3D() || segment.line3D_id % every != 0 || segment.image_id % 2 != 0) continue;
    const Eigen::Vector2d d = (segment.p2 - segment.p1).normalized();
    const Eigen::Vector2d n(-d.y(), d.x());
    segment.p1 += px * n;
    segment.p2 += px * n;
  }
  return model;
}

// Triangulates (trifocal points, ml lines), refines poses, points and lines, and returns the centre RMS
// of the cameras against the truth after the alignment (in the truth's units).
double CameraError(Reconstruction model, const Reconstruction& reference, const BundleAdjustmentOptions& options) {
  TriangulateReport triangulation;
  EXPECT_TRUE(Triangulate(TriangulateOptions(), &model, &triangulation).ok());
  RefineReport report;
  const Status status = Refine(options, &model, &report);
  EXPECT_TRUE(status.ok()) << status.message();
  const evaluation::Alignment alignment =
      evaluation::AlignEstimate(reference, model, evaluation::AlignmentMethod::kCameras);
  EXPECT_TRUE(alignment.applied);
  return evaluation::CompareCameras(reference, model, alignment.reference_from_estimate).center.rms;
}

BundleAdjustmentOptions PosesFree() {
  BundleAdjustmentOptions options;
  options.constant_poses = false;
  options.constant_intrinsics = true;
  options.num_threads = 1;
  return options;
}

TEST(HybridAdjustmentTest, FewPointsAndManyLinesLinesMakeTheCamerasClearlyBetter) {
  for (uint64_t seed : {1, 2, 3}) {
    const Scene scene = Simulate(/*points=*/12, /*lines=*/120, seed);
    const double points_only = CameraError(WithoutLines(scene.input), scene.reference, PosesFree());
    const double with_lines = CameraError(scene.input, scene.reference, PosesFree());
    std::printf("seed %d: centre RMS points only %.3e, with lines %.3e\n", static_cast<int>(seed), points_only,
                with_lines);
    EXPECT_LT(with_lines, 0.7 * points_only) << "seed " << seed;
  }
}

TEST(HybridAdjustmentTest, ManyPointsAndFewLinesLinesDoNoHarm) {
  for (uint64_t seed : {1, 2, 3}) {
    const Scene scene = Simulate(/*points=*/300, /*lines=*/8, seed);
    const double points_only = CameraError(WithoutLines(scene.input), scene.reference, PosesFree());
    const double with_lines = CameraError(scene.input, scene.reference, PosesFree());
    std::printf("seed %d: centre RMS points only %.3e, with lines %.3e\n", static_cast<int>(seed), points_only,
                with_lines);
    EXPECT_LT(with_lines, 1.05 * points_only) << "seed " << seed;
  }
}

TEST(HybridAdjustmentTest, TheRobustLineLossHoldsAgainstOutlierTracks) {
  for (uint64_t seed : {1, 2, 3}) {
    const Scene scene = Simulate(/*points=*/40, /*lines=*/120, seed);
    const Reconstruction corrupted = WithOutlierTracks(scene.input, /*every=*/10, /*px=*/8.0);
    const double clean = CameraError(scene.input, scene.reference, PosesFree());
    const double plain = CameraError(corrupted, scene.reference, PosesFree());
    BundleAdjustmentOptions robust = PosesFree();
    robust.line_loss = ResidualLoss{RobustLoss::kCauchy, 1.0};
    const double cauchy = CameraError(corrupted, scene.reference, robust);
    std::printf("seed %d: centre RMS clean %.3e, 10%% outlier tracks: plain %.3e, Cauchy on lines %.3e\n",
                static_cast<int>(seed), clean, plain, cauchy);
    EXPECT_GT(plain, 1.5 * clean) << "seed " << seed << ": the outliers should do visible harm";
    EXPECT_LT(cauchy - clean, 0.5 * (plain - clean)) << "seed " << seed << ": the robust loss undoes most of it";
  }
}

// Every `every`-th point's first observation moved `px` pixels (a wrong feature match).
Reconstruction WithOutlierPointObservations(Reconstruction model, int every, double px) {
  for (auto& [id, point] : model.points3D) {
    if (id % every != 0) continue;
    const colmap::TrackElement& e = point.track.front();
    const double angle = 0.7 * static_cast<double>(id);  // a direction that varies from point to point
    model.images.at(e.image_id).points2D[e.point2D_idx].xy += px * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return model;
}

// Triangulated, then refined with filtering between two passes (RefineWithFiltering); centre RMS.
double CameraErrorFiltered(Reconstruction model, const Reconstruction& reference,
                           const BundleAdjustmentOptions& options, model::ObservationFilterReport* filter) {
  TriangulateReport triangulation;
  EXPECT_TRUE(Triangulate(TriangulateOptions(), &model, &triangulation).ok());
  RefineReport report;
  const Status status = RefineWithFiltering(options, model::ObservationFilterOptions(), &model, &report);
  EXPECT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(report.filtered);
  *filter = report.filter;
  const evaluation::Alignment alignment =
      evaluation::AlignEstimate(reference, model, evaluation::AlignmentMethod::kCameras);
  EXPECT_TRUE(alignment.applied);
  return evaluation::CompareCameras(reference, model, alignment.reference_from_estimate).center.rms;
}

// Filtering between passes under the plain loss: gross point outliers (10 % of the points, one wrong
// observation each, 30 px) are taken out and the cameras come back near the clean result, and on clean
// data the second pass changes next to nothing (no observation of a clean model is above ~5 σ).
TEST(HybridAdjustmentTest, FilteringBetweenPassesHoldsAgainstOutlierObservations) {
  for (uint64_t seed : {1, 2, 3}) {
    const Scene scene = Simulate(/*points=*/200, /*lines=*/40, seed);
    const Reconstruction corrupted = WithOutlierPointObservations(scene.input, /*every=*/10, /*px=*/30.0);
    const double clean = CameraError(scene.input, scene.reference, PosesFree());
    const double plain = CameraError(corrupted, scene.reference, PosesFree());
    model::ObservationFilterReport clean_filter, corrupted_filter;
    const double clean_filtered = CameraErrorFiltered(scene.input, scene.reference, PosesFree(), &clean_filter);
    const double filtered = CameraErrorFiltered(corrupted, scene.reference, PosesFree(), &corrupted_filter);
    std::printf(
        "seed %d: centre RMS clean %.3e (filtered %.3e, %d observations out), 10%% outlier points: plain %.3e, "
        "filtered %.3e (%d point observations out, threshold %.2f px)\n",
        static_cast<int>(seed), clean, clean_filtered,
        clean_filter.points.observations_removed + clean_filter.lines.observations_removed, plain, filtered,
        corrupted_filter.points.observations_removed, corrupted_filter.points.threshold_px);
    EXPECT_GT(plain, 1.3 * clean) << "seed " << seed << ": the outliers should do visible harm";
    EXPECT_LT(filtered - clean, 0.3 * (plain - clean)) << "seed " << seed;
    EXPECT_NEAR(clean_filtered, clean, 0.05 * clean) << "seed " << seed;
    // The 20 moved ones, and good ones the first pass, pulled by them, left above the threshold.
    EXPECT_GE(corrupted_filter.points.observations_removed, 20) << "seed " << seed;
  }
}

// Issue 18, item 6: the principal point started 20 px off the truth is recovered with the lines in the
// problem (and the poses, focal length and distortion free), under pose noise; points alone beside it. The truth is the
// simulator's camera, read from the reference model (an independent source: the adjuster never sees it).
TEST(HybridAdjustmentTest, ThePrincipalPointStartedTwentyPixelsOffIsRecoveredWithLines) {
  simulation::SimulationOptions options = testing::PosedBoxOptions(60, 120, 1);
  options.views = 12;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  Scene scene;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &scene.input, &scene.reference, &error)) << error;
  ASSERT_EQ(scene.input.cameras.size(), 1u);
  colmap::Camera& camera = scene.input.cameras.begin()->second;
  const std::vector<double> truth = scene.reference.cameras.begin()->second.params;  // f, cx, cy, k
  camera.params[1] += 20.0;
  BundleAdjustmentOptions refine = PosesFree();
  refine.constant_intrinsics = false;
  refine.refine_principal_point = true;
  // The principal point's error after triangulating and refining `model`.
  const auto principal_point_error = [&](Reconstruction model, const char* what) {
    TriangulateReport triangulation;
    EXPECT_TRUE(Triangulate(TriangulateOptions(), &model, &triangulation).ok());
    RefineReport report;
    EXPECT_TRUE(Refine(refine, &model, &report).ok());
    const std::vector<double>& after = model.cameras.begin()->second.params;
    std::printf("%s: principal point truth (%.2f, %.2f), start (%.2f, %.2f), refined (%.2f, %.2f); f %.2f -> %.2f\n",
                what, truth[1], truth[2], truth[1] + 20.0, truth[2], after[1], after[2], truth[0], after[0]);
    return std::hypot(after[1] - truth[1], after[2] - truth[2]);
  };
  const double with_lines = principal_point_error(scene.input, "points and lines");
  const double points_only = principal_point_error(WithoutLines(scene.input), "points only");
  // With the lines in the problem the principal point moves most of the way (less than a fifth of the
  // 20 px left): the lines do not hold it where it started, the stall seen on Herz-Jesus-P25 with
  // overlong lines. That lines recover it *better* than points is not claimed: here they do not
  // (2.8 px against 1.8 px from the 60 points alone; docs/ceres.md).
  EXPECT_LT(with_lines, 0.2 * 20.0);
  EXPECT_LT(points_only, 0.2 * 20.0);
}

// The points-first pass (PointsFirstApplies): on the principal-point scene above it runs, solves
// without the lines, and ends where the direct joint solve ends or lower (the same cost function: the
// same problem, only the start differs), with the principal point as close to the truth. No simulation
// here reproduces the stall it is for (Herz-Jesus-P25, docs/ceres.md); this checks that the detour
// costs nothing where there is none to avoid.
TEST(HybridAdjustmentTest, ThePointsFirstPassEndsNoWorseThanTheDirectJointSolve) {
  simulation::SimulationOptions options = testing::PosedBoxOptions(60, 120, 1);
  options.views = 12;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  for (uint64_t seed : {1, 2}) {
    options.seed = seed;
    Scene scene;
    std::string error;
    ASSERT_TRUE(simulation::SimulateModels(options, &scene.input, &scene.reference, &error)) << error;
    scene.input.cameras.begin()->second.params[1] += 20.0;
    const std::vector<double> truth = scene.reference.cameras.begin()->second.params;
    TriangulateReport triangulation;
    ASSERT_TRUE(Triangulate(TriangulateOptions(), &scene.input, &triangulation).ok());
    BundleAdjustmentOptions refine = PosesFree();
    refine.constant_intrinsics = false;
    refine.refine_principal_point = true;
    refine.loss = RobustLoss::kNone;
    // The same problem from both starts: lines held out as poorly determined are chosen at the cameras
    // the joint pass starts from, so they would differ between the two.
    refine.max_line_sigma = 0.0;
    ASSERT_TRUE(PointsFirstApplies(refine, scene.input));
    Reconstruction staged = scene.input, direct = scene.input;
    RefineReport staged_report, direct_report;
    ASSERT_TRUE(Refine(refine, &staged, &staged_report).ok());
    refine.points_first = false;
    ASSERT_FALSE(PointsFirstApplies(refine, scene.input));
    ASSERT_TRUE(Refine(refine, &direct, &direct_report).ok());
    ASSERT_TRUE(staged_report.points_first);
    EXPECT_FALSE(direct_report.points_first);
    EXPECT_EQ(staged_report.points_first_pass.num_line_observations, 0);
    EXPECT_GT(staged_report.points_first_pass.num_point_observations, 0);
    EXPECT_EQ(staged_report.summary.num_line_observations, direct_report.summary.num_line_observations);
    const auto pp_error = [&](const Reconstruction& model) {
      const std::vector<double>& p = model.cameras.begin()->second.params;
      return std::hypot(p[1] - truth[1], p[2] - truth[2]);
    };
    std::printf("seed %d: final cost staged %.6e, direct %.6e; principal point error staged %.2f px, direct %.2f px\n",
                static_cast<int>(seed), staged_report.summary.final_cost, direct_report.summary.final_cost,
                pp_error(staged), pp_error(direct));
    EXPECT_LE(staged_report.summary.final_cost, direct_report.summary.final_cost * (1.0 + 1e-4)) << "seed " << seed;
    EXPECT_LT(pp_error(staged), pp_error(direct) + 0.5) << "seed " << seed;
  }
}

// The pass is skipped where it would not be determined or not needed: an image that observes lines
// with fewer than kPointsFirstMinPointsPerImage points, every intrinsic held, poses held, no lines.
TEST(HybridAdjustmentTest, ThePointsFirstPassIsSkippedWhenThePointsCannotCarryIt) {
  // Triangulated (the simulator's input has line tracks but no 3D lines yet).
  const auto triangulated = [](int points, int lines) {
    Reconstruction model = Simulate(points, lines, 1).input;
    TriangulateReport triangulation;
    EXPECT_TRUE(Triangulate(TriangulateOptions(), &model, &triangulation).ok());
    EXPECT_FALSE(model.lines3D.empty());
    return model;
  };
  BundleAdjustmentOptions refine = PosesFree();
  refine.constant_intrinsics = false;
  const Reconstruction few = triangulated(/*points=*/12, /*lines=*/40);
  EXPECT_FALSE(PointsFirstApplies(refine, few)) << "12 points: fewer than 20 in every image";
  const Reconstruction many = triangulated(/*points=*/300, /*lines=*/40);
  EXPECT_TRUE(PointsFirstApplies(refine, many));
  EXPECT_FALSE(PointsFirstApplies(PosesFree(), many)) << "intrinsics held";
  BundleAdjustmentOptions held = refine;
  held.constant_poses = true;
  EXPECT_FALSE(PointsFirstApplies(held, many));
  EXPECT_FALSE(PointsFirstApplies(refine, WithoutLines(many)));
}

TEST(HybridAdjustmentTest, LineWeightScalesTheLinesCostOnly) {
  const Scene scene = Simulate(/*points=*/40, /*lines=*/40, 1);
  Reconstruction model = scene.input;
  TriangulateReport triangulation;
  ASSERT_TRUE(Triangulate(TriangulateOptions(), &model, &triangulation).ok());
  BundleAdjustmentOptions options = PosesFree();
  options.max_iterations = 0;  // the initial costs only
  RefineReport one, three;
  Reconstruction a = model, b = model;
  ASSERT_TRUE(Refine(options, &a, &one).ok());
  options.line_weight = 3.0;
  ASSERT_TRUE(Refine(options, &b, &three).ok());
  // Ceres' cost is ½Σρ(|r|²), and the RMS values are of the raw residuals (no loss, no weight): the
  // points' part is ½·N·rms², the lines' ½·2M·rms² (two endpoint distances per segment).
  const BundleAdjustmentSummary& s = one.summary;
  const double points_part = 0.5 * s.num_point_observations * s.initial_rms_point_px * s.initial_rms_point_px;
  const double lines_part = s.num_line_observations * s.initial_rms_line_px * s.initial_rms_line_px;
  EXPECT_NEAR(s.initial_cost, points_part + lines_part, 1e-9 * s.initial_cost);
  EXPECT_NEAR(three.summary.initial_cost, points_part + 3.0 * lines_part, 1e-9 * three.summary.initial_cost);
  EXPECT_EQ(three.summary.initial_rms_line_px, s.initial_rms_line_px);
  options.line_weight = 0.0;
  EXPECT_FALSE(Refine(options, &b, &three).ok());
}

}  // namespace
}  // namespace plucker::steps
