#include "plucker/ceres/bundle_adjuster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include <ceres/autodiff_cost_function.h>
#include <unistd.h>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker {
namespace {

using colmap::Reconstruction;

// The image farthest from image 1: with image 1 it fixes the gauge (see bundle_adjuster.h), so leaving
// both unperturbed keeps the adjusted model in the ground truth's frame.
colmap::image_t FarthestFromFirst(const Reconstruction& model) {
  const Eigen::Vector3d first = model.images.at(1).ProjectionCenter();
  colmap::image_t best = 1;
  double farthest = -1.0;
  for (const auto& [id, image] : model.images) {
    const double d = (image.ProjectionCenter() - first).norm();
    if (id != 1 && d > farthest) {
      farthest = d;
      best = id;
    }
  }
  return best;
}

// The "volume" scene (model_simulation.h): 12 images on a ring, 300 points, 60 lines, true structure
// with noisy observations.
Reconstruction SimulatedScene(double sigma, int model_id = 2) {
  simulation::SimulationOptions options;
  options.scene = "volume";
  options.views = 12;
  options.points = 300;
  options.lines = 60;
  options.camera_model =
      colmap::CameraModelIdToName(model_id);  // SIMPLE_RADIAL: lines go through the undistortion path
  options.noise_px = sigma;
  options.seed = 5;
  Reconstruction model;
  std::string error;
  EXPECT_TRUE(simulation::SimulateNoisyScene(options, &model, &error)) << error;
  return model;
}

Reconstruction Perturbed(const Reconstruction& truth) {
  Reconstruction model = truth;
  simulation::PerturbationOptions perturbation;  // 1°, 5% of the ring diameter (0.05 · 16 ≈ 0.8)
  perturbation.center_shift = 0.05 * 2.0 * 8.0;
  perturbation.keep = {1, FarthestFromFirst(truth)};
  simulation::PerturbReconstruction(perturbation, &model);
  return model;
}

double RmsLineError(const Reconstruction& a, const Reconstruction& b) {
  double sum = 0.0;
  for (const auto& [id, line] : a.lines3D)
    sum += std::pow(QuasiRiemannianLineDistance(line.line, b.lines3D.at(id).line), 2);
  return std::sqrt(sum / a.lines3D.size());
}

double RmsPointError(const Reconstruction& a, const Reconstruction& b) {
  double sum = 0.0;
  for (const auto& [id, point] : a.points3D) sum += (point.xyz - b.points3D.at(id).xyz).squaredNorm();
  return std::sqrt(sum / a.points3D.size());
}

BundleAdjustmentOptions TightOptions() {
  BundleAdjustmentOptions options;
  options.constant_intrinsics = true;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-15;
  options.max_iterations = 200;
  return options;
}

TEST(BundleAdjusterTest, NoiseFreeDataConvergesToZeroCost) {
  const Reconstruction truth = SimulatedScene(0.0);
  Reconstruction model = Perturbed(truth);
  const BundleAdjustmentSummary summary = AdjustBundle(TightOptions(), &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  std::printf("%s", summary.Report().c_str());
  EXPECT_GT(summary.initial_cost, 1e3);
  EXPECT_LT(summary.final_cost, 1e-18);
  EXPECT_LT(RmsPointError(model, truth), 1e-8);
  EXPECT_LT(RmsLineError(model, truth), 1e-8);
}

// The reprojection errors of a model, computed here from its cameras, points, lines and observations
// (not by the adjuster's cost functions): RMS over observations of |x̂ − x| for points and of the
// endpoints' perpendicular distances to the projected line for lines (pinhole cameras: the projected
// line is straight in the image), and per point / line the means the adjuster writes into `error`.
struct ReprojectionErrors {
  double rms_point = 0.0;
  double rms_line = 0.0;
  std::map<colmap::point3D_t, double> point_error;
  std::map<colmap::line3D_t, double> line_error;
};
ReprojectionErrors MeasureReprojectionErrors(const Reconstruction& model) {
  ReprojectionErrors errors;
  double point_sum = 0.0, line_sum = 0.0;
  int point_count = 0, line_count = 0;
  for (const auto& [id, point] : model.points3D) {
    double sum = 0.0;
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const Eigen::Vector2d r = model.cameras.at(image.camera_id).ImgFromCam(image.cam_from_world * point.xyz) -
                                image.points2D[element.point2D_idx].xy;
      point_sum += r.squaredNorm();
      sum += r.norm();
      ++point_count;
    }
    errors.point_error[id] = sum / point.track.size();
  }
  for (const auto& [id, line] : model.lines3D) {
    const Eigen::Vector3d x1 = line.line.PointClosestToOrigin();
    const Eigen::Vector3d x2 = x1 + line.line.UnitDirection();
    double sum = 0.0;
    for (const colmap::LineTrackElement& element : line.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      const Eigen::Vector2d a = camera.ImgFromCam(image.cam_from_world * x1);
      const Eigen::Vector2d b = camera.ImgFromCam(image.cam_from_world * x2);
      const Eigen::Vector2d u = (b - a).normalized();
      const colmap::LineSegment2D& segment = model.segments2D.at({element.image_id, element.segment_id});
      for (const Eigen::Vector2d& p : {segment.p1, segment.p2}) {
        const double d = u.x() * (p - a).y() - u.y() * (p - a).x();
        line_sum += d * d;
        sum += std::abs(d);
        ++line_count;
      }
    }
    errors.line_error[id] = sum / (2.0 * line.track.size());
  }
  errors.rms_point = std::sqrt(point_sum / point_count);
  errors.rms_line = std::sqrt(line_sum / line_count);
  return errors;
}

// The summary's RMS errors before and after, and the per-point and per-line errors written into the
// model, are the model's reprojection errors computed independently (above).
TEST(BundleAdjusterTest, ReportedErrorsAreTheModelsReprojectionErrors) {
  const Reconstruction truth = SimulatedScene(0.5, colmap::PinholeCameraModel::kModelId);
  Reconstruction model = Perturbed(truth);
  const ReprojectionErrors before = MeasureReprojectionErrors(model);
  BundleAdjustmentOptions options = TightOptions();
  options.function_tolerance = 1e-10;
  options.num_threads = 2;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  const ReprojectionErrors after = MeasureReprojectionErrors(model);
  EXPECT_GT(before.rms_point, 10.0 * after.rms_point);
  EXPECT_NEAR(summary.initial_rms_point_px, before.rms_point, 1e-9 * before.rms_point);
  EXPECT_NEAR(summary.initial_rms_line_px, before.rms_line, 1e-9 * before.rms_line);
  EXPECT_NEAR(summary.final_rms_point_px, after.rms_point, 1e-9 * after.rms_point);
  EXPECT_NEAR(summary.final_rms_line_px, after.rms_line, 1e-9 * after.rms_line);
  for (const auto& [id, point] : model.points3D) EXPECT_NEAR(point.error, after.point_error.at(id), 1e-9) << id;
  for (const auto& [id, line] : model.lines3D) EXPECT_NEAR(line.error, after.line_error.at(id), 1e-9) << id;
}

// With two threads the points and lines sit in other slots of the parameter buffer (EliminationSlots):
// the same minimum as one thread's solve, every block written back to its own point and line.
TEST(BundleAdjusterTest, TwoThreadsReachTheOneThreadSolution) {
  const Reconstruction truth = SimulatedScene(0.5);
  Reconstruction one = Perturbed(truth), two = one;
  BundleAdjustmentOptions options = TightOptions();
  options.function_tolerance = 1e-12;
  options.num_threads = 1;
  const BundleAdjustmentSummary summary_one = AdjustBundle(options, &one);
  options.num_threads = 2;
  const BundleAdjustmentSummary summary_two = AdjustBundle(options, &two);
  ASSERT_TRUE(summary_one.ok && summary_two.ok) << summary_one.message << summary_two.message;
  EXPECT_NEAR(summary_two.final_cost, summary_one.final_cost, 1e-9 * summary_one.final_cost);
  for (const auto& [id, point] : one.points3D) {
    EXPECT_LT((two.points3D.at(id).xyz - point.xyz).norm(), 1e-6) << "point " << id;
    EXPECT_NEAR(two.points3D.at(id).error, point.error, 1e-6) << "point " << id;
  }
  for (const auto& [id, line] : one.lines3D) {
    EXPECT_LT((two.lines3D.at(id).p1 - line.p1).norm(), 1e-6) << "line " << id;
    EXPECT_LT((two.lines3D.at(id).p2 - line.p2).norm(), 1e-6) << "line " << id;
  }
  for (const auto& [id, image] : one.images) {
    EXPECT_LT((two.images.at(id).ProjectionCenter() - image.ProjectionCenter()).norm(), 1e-6) << "image " << id;
  }
}

TEST(BundleAdjusterTest, NoisyDataIsRecoveredWithinTheNoise) {
  const double sigma = 0.5;
  const Reconstruction truth = SimulatedScene(sigma);
  Reconstruction model = Perturbed(truth);
  BundleAdjustmentOptions options = TightOptions();
  options.function_tolerance = 1e-10;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  std::printf("%s", summary.Report().c_str());
  // Free parameters: 6 per pose minus the 7 of the gauge, 3 per point, 4 per line (intrinsics constant).
  const int p = 6 * static_cast<int>(truth.images.size()) - 7 + 3 * static_cast<int>(truth.points3D.size()) +
                4 * static_cast<int>(truth.lines3D.size());
  EXPECT_EQ(summary.num_free_parameters, p);
  const int n = summary.num_residuals;
  EXPECT_EQ(n, 2 * summary.num_point_observations + 2 * summary.num_line_observations);
  const double expected_rms = sigma * std::sqrt(static_cast<double>(n - p) / n);
  const double rms = std::sqrt(2.0 * summary.final_cost / n);
  EXPECT_NEAR(rms, expected_rms, 0.1 * expected_rms);
  // Per kind: a 2D point error has RMS length σ√2, a perpendicular distance σ (before the p correction).
  EXPECT_NEAR(summary.final_rms_point_px, sigma * std::sqrt(2.0), 0.15 * sigma * std::sqrt(2.0));
  EXPECT_NEAR(summary.final_rms_line_px, sigma, 0.2 * sigma);
  // The structure is back at the truth within the noise (the perturbation was 0.05 and 1°).
  EXPECT_LT(RmsPointError(model, truth), 0.01);
  EXPECT_LT(RmsLineError(model, truth), 0.01);
}

TEST(BundleAdjusterTest, RobustLossKeepsOutlierSegmentsFromSpoilingTheLines) {
  const double sigma = 0.5;
  const Reconstruction truth = SimulatedScene(sigma);
  Reconstruction clean = Perturbed(truth);
  BundleAdjustmentOptions options = TightOptions();
  options.function_tolerance = 1e-10;
  ASSERT_TRUE(AdjustBundle(options, &clean).ok);
  const double clean_error = RmsLineError(clean, truth);

  // 10% of the segments replaced by random segments inside the image.
  Reconstruction outliers = Perturbed(truth);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
  // A random 10% (not a fixed pattern: every line is seen in every image, so every 10th segment of each
  // image would be all segments of every 10th line).
  std::vector<std::pair<colmap::image_t, colmap::segment_t>> keys;
  for (const auto& [key, segment] : outliers.segments2D) keys.push_back(key);
  std::shuffle(keys.begin(), keys.end(), rng);
  keys.resize(keys.size() / 10);
  for (const auto& key : keys) {
    colmap::LineSegment2D& segment = outliers.segments2D.at(key);
    segment.p1 = Eigen::Vector2d(x(rng), y(rng));
    segment.p2 = Eigen::Vector2d(x(rng), y(rng));
  }
  ASSERT_GE(keys.size(), 70u);
  Reconstruction plain = outliers;
  ASSERT_TRUE(AdjustBundle(options, &plain).ok);
  options.loss = RobustLoss::kCauchy;
  options.loss_scale_px = 1.0;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &outliers);
  ASSERT_TRUE(summary.ok) << summary.message;
  const double robust_error = RmsLineError(outliers, truth);
  std::printf("RMS d_QR: clean %.3e, outliers + least squares %.3e, outliers + Cauchy %.3e\n", clean_error,
              RmsLineError(plain, truth), robust_error);
  EXPECT_LT(robust_error, 2.0 * clean_error);
}

TEST(BundleAdjusterTest, RefusesNonFiniteInputBeforeRunning) {
  const Reconstruction truth = SimulatedScene(0.0);
  {
    Reconstruction model = truth;
    model.images.at(3).points2D.at(0).xy.x() = std::numeric_limits<double>::quiet_NaN();
    BundleAdjuster adjuster(TightOptions());
    const Status status = adjuster.Build(&model);
    EXPECT_FALSE(status.ok());
    EXPECT_NE(status.message().find("image 3 keypoint 0"), std::string::npos) << status.message();
    EXPECT_EQ(adjuster.problem(), nullptr);
    EXPECT_FALSE(adjuster.Solve().ok);
  }
  {
    Reconstruction model = truth;
    model.cameras.begin()->second.params[0] = std::numeric_limits<double>::infinity();
    const BundleAdjustmentSummary summary = AdjustBundle(TightOptions(), &model);
    EXPECT_FALSE(summary.ok);
    EXPECT_NE(summary.message.find("camera 1"), std::string::npos) << summary.message;
  }
  {
    Reconstruction model = truth;
    model.segments2D.begin()->second.p2.y() = std::numeric_limits<double>::quiet_NaN();
    const BundleAdjustmentSummary summary = AdjustBundle(TightOptions(), &model);
    EXPECT_FALSE(summary.ok);
    EXPECT_NE(summary.message.find("segment"), std::string::npos) << summary.message;
  }
  {
    Reconstruction model = truth;
    model.lines3D.begin()->second.line = PluckerLine(Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
    const BundleAdjustmentSummary summary = AdjustBundle(TightOptions(), &model);
    EXPECT_FALSE(summary.ok);
    EXPECT_NE(summary.message.find("line3D"), std::string::npos) << summary.message;
  }
}

TEST(BundleAdjusterTest, ReportsUnobservablePointsAndLines) {
  Reconstruction model = SimulatedScene(0.0);
  // A second image at the same centre as image 1 (rotated), and a point and a line seen only from there.
  colmap::Image twin = model.images.at(1);
  twin.image_id = 100;
  twin.name = "twin.png";
  twin.points2D.clear();
  const Eigen::Vector3d center = twin.ProjectionCenter();
  twin.cam_from_world.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())) * twin.cam_from_world.rotation;
  twin.cam_from_world.translation = -(twin.cam_from_world.RotationMatrix() * center);
  model.images[100] = twin;
  colmap::Point3D lonely;
  lonely.point3D_id = 5000;
  lonely.xyz = Eigen::Vector3d(0.1, 0.2, 0.3);
  for (const colmap::image_t id : {1u, 100u}) {
    colmap::Image& image = model.images.at(id);
    lonely.track.push_back({id, static_cast<colmap::point2D_t>(image.points2D.size())});
    colmap::Point2D keypoint;
    keypoint.xy = Eigen::Vector2d(300, 200);
    keypoint.point3D_id = 5000;
    image.points2D.push_back(keypoint);
  }
  model.points3D[5000] = lonely;
  colmap::Line3D lonely_line = model.lines3D.begin()->second;
  lonely_line.line3D_id = 7000;
  lonely_line.track.clear();
  colmap::LineSegment2D segment;
  segment.image_id = 1;
  segment.segment_id = 9000;
  segment.p1 = Eigen::Vector2d(10, 10);
  segment.p2 = Eigen::Vector2d(200, 100);
  segment.line3D_id = 7000;
  model.segments2D[{1, 9000}] = segment;
  lonely_line.track.push_back({1, 9000});
  model.lines3D[7000] = lonely_line;

  const Reconstruction before = model;
  const BundleAdjustmentSummary summary = AdjustBundle(TightOptions(), &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_EQ(summary.unobservable_points, std::vector<colmap::point3D_t>{5000});
  EXPECT_EQ(summary.unobservable_lines, std::vector<colmap::line3D_t>{7000});
  EXPECT_EQ(model.points3D.at(5000).xyz, before.points3D.at(5000).xyz);
  EXPECT_EQ(model.lines3D.at(7000).line.coords(), before.lines3D.at(7000).line.coords());
  EXPECT_NE(summary.Report().find("fewer than two distinct centres"), std::string::npos);
  // One camera and one iteration read as such ("1 cameras" before).
  BundleAdjustmentSummary one = summary;
  one.num_cameras = 1;
  one.iterations = 1;
  EXPECT_NE(one.Report().find(", 1 camera, "), std::string::npos) << one.Report();
  EXPECT_NE(one.Report().find("  1 iteration, "), std::string::npos) << one.Report();
}

TEST(BundleAdjusterTest, ConstantBlocksIterativeSchurAndProgress) {
  const Reconstruction truth = SimulatedScene(0.3, 4);  // OPENCV
  Reconstruction model = Perturbed(truth);
  BundleAdjustmentOptions options;
  options.constant_poses = true;
  options.constant_intrinsics = true;
  options.linear_solver = ceres::ITERATIVE_SCHUR;
  options.loss = RobustLoss::kHuber;
  options.num_threads = 2;
  std::ostringstream out;
  OneLineProgress progress(&out);
  options.callbacks.push_back(&progress);
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  progress.Finish();
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  for (const auto& [id, image] : model.images) {
    const Reconstruction perturbed = Perturbed(truth);
    EXPECT_LT((image.cam_from_world.translation - perturbed.images.at(id).cam_from_world.translation).norm(), 1e-12);
  }
  EXPECT_EQ(summary.num_free_parameters, 3 * summary.num_points + 4 * summary.num_lines);
  EXPECT_NE(out.str().find("iter"), std::string::npos);
  EXPECT_EQ(out.str().back(), '\n');
  RobustLoss loss;
  EXPECT_TRUE(ParseRobustLoss("cauchy", &loss));
  EXPECT_EQ(loss, RobustLoss::kCauchy);
  EXPECT_FALSE(ParseRobustLoss("tukey", &loss));
}

TEST(BundleAdjusterTest, FreeIntrinsicsWithDistortionNoiseFree) {
  const Reconstruction truth = SimulatedScene(0.0, 4);  // OPENCV
  Reconstruction model = Perturbed(truth);
  for (auto& [id, camera] : model.cameras) camera.params[0] *= 1.01;
  BundleAdjustmentOptions options = TightOptions();
  options.constant_intrinsics = false;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_LT(summary.final_cost, 1e-18);
  EXPECT_NEAR(model.cameras.at(1).params[0], truth.cameras.at(1).params[0], 1e-6);
}

// COLMAP's granularity: which parameter indices move, camera by camera, for each combination.
TEST(BundleAdjusterTest, IntrinsicsRefineFocalPrincipalPointAndExtraSeparately) {
  const Reconstruction truth = SimulatedScene(0.3, 4);  // OPENCV
  struct Case {
    bool focal, principal, extra;
  };
  for (const Case c : {Case{true, false, true}, Case{true, false, false}, Case{false, true, false},
                       Case{false, false, true}, Case{true, true, true}, Case{false, false, false}}) {
    Reconstruction model = Perturbed(truth);
    for (auto& [id, camera] : model.cameras) {
      for (double& p : camera.params) p *= 1.002;  // every parameter off, so every free one moves
    }
    const Reconstruction start = model;
    BundleAdjustmentOptions options = TightOptions();
    options.constant_poses = true;
    options.constant_intrinsics = false;
    options.refine_focal_length = c.focal;
    options.refine_principal_point = c.principal;
    options.refine_extra_params = c.extra;
    BundleAdjuster adjuster(options);
    ASSERT_TRUE(adjuster.Build(&model).ok());
    const int free_intrinsics = (c.focal ? 2 : 0) + (c.principal ? 2 : 0) + (c.extra ? 4 : 0);
    const BundleAdjustmentSummary summary = adjuster.Solve();
    ASSERT_TRUE(summary.ok) << summary.message;
    EXPECT_EQ(summary.num_free_parameters,
              3 * summary.num_points + 4 * summary.num_lines + free_intrinsics * summary.num_cameras);
    for (const auto& [id, camera] : model.cameras) {
      const std::vector<double>& before = start.cameras.at(id).params;
      for (size_t i = 0; i < camera.params.size(); ++i) {
        const bool free = i < 2 ? c.focal : i < 4 ? c.principal : c.extra;
        if (free) {
          EXPECT_NE(camera.params[i], before[i]) << "camera " << id << " parameter " << i;
        } else {
          EXPECT_EQ(camera.params[i], before[i]) << "camera " << id << " parameter " << i;
        }
      }
    }
  }
  // The default (refine intrinsics = COLMAP's default): focal and extra parameters, principal point held.
  const BundleAdjustmentOptions defaults;
  EXPECT_TRUE(defaults.refine_focal_length && defaults.refine_extra_params && !defaults.refine_principal_point);
}

// The same model gives the same bits wherever its parts are in memory: Ceres orders the blocks of an
// elimination group by address, so the adjuster keeps its own blocks in id order (bundle_adjuster.cc).
// The copy here is built in reverse id order with other allocations in between, so its points, cameras
// and images sit at addresses in the opposite order.
TEST(BundleAdjusterTest, SameResultWhereverTheModelIsInMemory) {
  const Reconstruction truth = SimulatedScene(0.3, 4);  // OPENCV
  Reconstruction model = Perturbed(truth);
  for (auto& [id, camera] : model.cameras) camera.params[0] *= 1.002;
  Reconstruction moved;
  std::vector<std::unique_ptr<char[]>> in_between;
  auto copy_reversed = [&in_between](const auto& from, auto* to) {
    for (auto it = from.rbegin(); it != from.rend(); ++it) {
      in_between.emplace_back(new char[40 + in_between.size() % 97]);
      to->emplace(it->first, it->second);
    }
  };
  copy_reversed(model.cameras, &moved.cameras);
  copy_reversed(model.images, &moved.images);
  copy_reversed(model.points3D, &moved.points3D);
  copy_reversed(model.lines3D, &moved.lines3D);
  moved.segments2D = model.segments2D;
  ASSERT_TRUE(moved == model);
  BundleAdjustmentOptions options = TightOptions();
  options.constant_intrinsics = false;
  options.max_iterations = 20;
  options.num_threads = 1;
  for (const auto solver : {ceres::DENSE_SCHUR, ceres::SPARSE_SCHUR}) {
    options.linear_solver = solver;
    Reconstruction a = model, b = moved;
    ASSERT_TRUE(AdjustBundle(options, &a).ok);
    ASSERT_TRUE(AdjustBundle(options, &b).ok);
    EXPECT_TRUE(a == b) << ceres::LinearSolverTypeToString(solver);
  }
}

TEST(BundleAdjusterTest, UnusableIntrinsicsAreRefusedNamingTheCamera) {
  const Reconstruction truth = SimulatedScene(0.3, 4);  // OPENCV
  for (double focal : {0.0, -1.0, 1e300}) {
    Reconstruction model = truth;
    model.cameras.begin()->second.params[0] = focal;
    const BundleAdjustmentSummary summary = AdjustBundle(BundleAdjustmentOptions(), &model);
    EXPECT_FALSE(summary.ok);
    EXPECT_NE(summary.message.find("camera " + std::to_string(model.cameras.begin()->first) + " (OPENCV"),
              std::string::npos)
        << summary.message;
    EXPECT_NE(summary.message.find("focal length"), std::string::npos) << summary.message;
  }
  Reconstruction model = truth;
  model.cameras.begin()->second.params[4] = -3.0;  // k1 that folds the image over
  const BundleAdjustmentSummary summary = AdjustBundle(BundleAdjustmentOptions(), &model);
  EXPECT_NE(summary.message.find("outside the model's valid range"), std::string::npos) << summary.message;
}

// A residual that evaluates to NaN (as every one did with a focal length of 0) makes Ceres dump the
// block through glog — thousands of lines on a real model: silent by default, there with `verbose`.
struct NanCost {
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = x[0] * std::numeric_limits<double>::quiet_NaN();
    return true;
  }
};

std::string StderrOfSolve(bool verbose) {
  const Reconstruction truth = SimulatedScene(0.3, 4);
  Reconstruction model = Perturbed(truth);
  BundleAdjustmentOptions options = TightOptions();
  options.constant_poses = true;
  options.verbose = verbose;
  BundleAdjuster adjuster(options);
  EXPECT_TRUE(adjuster.Build(&model).ok());
  // On a block already in the problem (a point), so that the solver's ordering covers it.
  double* point = adjuster.point_block(model.points3D.begin()->first);
  EXPECT_NE(point, nullptr);
  adjuster.problem()->AddResidualBlock(
      adjuster.AdoptCostFunction(new ceres::AutoDiffCostFunction<NanCost, 1, 3>(new NanCost)), nullptr, point);
  std::fflush(stderr);
  char path[] = "/tmp/plucker_ba_stderr_XXXXXX";
  const int capture = ::mkstemp(path);
  const int saved = ::dup(2);
  ::dup2(capture, 2);
  const BundleAdjustmentSummary summary = adjuster.Solve();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  ::close(capture);
  std::ifstream in(path);
  const std::string captured((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ::unlink(path);
  EXPECT_FALSE(summary.ok);
  return captured;
}

TEST(BundleAdjusterTest, CeresLoggingIsOffUnlessVerbose) {
  const std::string quiet = StderrOfSolve(false);
  EXPECT_TRUE(quiet.empty()) << quiet.substr(0, 2000);
  const std::string verbose = StderrOfSolve(true);
  EXPECT_FALSE(verbose.empty());
  std::cout << "verbose Ceres log: " << std::count(verbose.begin(), verbose.end(), '\n') << " lines\n";
}

}  // namespace
}  // namespace plucker

namespace plucker {
namespace {

// Issue 18's plumb-line case: 12 views, 200 lines (no points), SIMPLE_RADIAL k = −0.05, 0.5 px of noise,
// the poses held, the intrinsics free (focal length, principal point, k), started with the principal
// point 20 px off and k at 0. Returns the refined k (and the truth's in `truth_k`).
double PlumbLineK(const std::string& scene, uint64_t seed, bool use_samples, double* truth_k,
                  BundleAdjustmentSummary* summary) {
  simulation::SimulationOptions options;
  options.scene = scene;
  options.views = 12;
  options.points = 0;
  options.lines = 200;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  options.noise_px = 0.5;
  options.segment_samples = 6;
  options.seed = seed;
  Reconstruction model;
  std::string error;
  EXPECT_TRUE(simulation::SimulateNoisyScene(options, &model, &error)) << error;
  colmap::Camera& camera = model.cameras.begin()->second;
  *truth_k = camera.params[3];
  camera.params[1] += 20.0;
  camera.params[3] = 0.0;
  BundleAdjustmentOptions refine;
  refine.constant_poses = true;
  refine.refine_principal_point = true;
  refine.use_segment_samples = use_samples;
  refine.function_tolerance = 1e-10;
  refine.num_threads = 1;
  *summary = AdjustBundle(refine, &model);
  EXPECT_TRUE(summary->ok) << summary->message;
  return model.cameras.begin()->second.params[3];
}

// The lines' residuals, measured in the image, leave k unbiased, and the segments' interior samples
// determine it better than the endpoints alone. (Measured in the ideal pinhole image, as before
// 2026-12-24, k came out biased towards 0 by ~σ²: on the box by +0.010 at 0.5 px with samples, on the
// planes at +0.005 to +0.034 for −0.05. docs/ceres.md, "Line residuals in the image".)
TEST(BundleAdjusterTest, LinesLeaveTheDistortionUnbiasedAndInteriorSamplesDetermineIt) {
  for (const char* scene : {"box", "planes"}) {
    double sum_with = 0.0, sum_without = 0.0, squares_with = 0.0, squares_without = 0.0;
    const int seeds = 4;
    for (uint64_t seed = 1; seed <= seeds; ++seed) {
      double truth = 0.0;
      BundleAdjustmentSummary with_summary, without_summary;
      const double with = PlumbLineK(scene, seed, true, &truth, &with_summary);
      const double without = PlumbLineK(scene, seed, false, &truth, &without_summary);
      EXPECT_GT(with_summary.num_segment_samples, 0) << scene;
      EXPECT_EQ(without_summary.num_segment_samples, 0) << scene;
      EXPECT_EQ(with_summary.num_line_observations, without_summary.num_line_observations) << scene;
      std::printf("%s seed %d: k %+.4f with samples, %+.4f without (truth %+.4f)\n", scene, static_cast<int>(seed),
                  with, without, truth);
      sum_with += with - truth;
      sum_without += without - truth;
      squares_with += (with - truth) * (with - truth);
      squares_without += (without - truth) * (without - truth);
    }
    const double rms_with = std::sqrt(squares_with / seeds), rms_without = std::sqrt(squares_without / seeds);
    std::printf("%s: mean error of k %+.4f with samples, %+.4f without; RMS %.4f, %.4f\n", scene, sum_with / seeds,
                sum_without / seeds, rms_with, rms_without);
    EXPECT_LT(std::abs(sum_with / seeds), 0.004) << scene;
    EXPECT_LT(rms_with, 0.01) << scene;
    EXPECT_LT(rms_with, rms_without) << scene;
  }
}

}  // namespace
}  // namespace plucker
