// How well the data determine freed intrinsics (intrinsics_constraint.h), on simulated scenes with known
// truth: which parameters the analysis flags, and its σ against the Monte-Carlo spread of the estimate
// over noise seeds (an independent computation: many solves, no information matrix).
#include "plucker/ceres/intrinsics_constraint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/steps/triangulate.h"

namespace plucker {
namespace {

using colmap::Reconstruction;

// The exact scene of `options` (true poses, structure and intrinsics).
Reconstruction Truth(const simulation::SimulationOptions& options) {
  Reconstruction truth;
  std::string error;
  EXPECT_TRUE(simulation::SimulateScene(options, &truth, &error)) << error;
  return truth;
}

// `truth` with Gaussian noise of `sigma_px` per coordinate on every keypoint and segment endpoint, drawn
// from `seed` (our own generator: the scene stays the same from seed to seed, only the noise changes).
Reconstruction WithNoise(Reconstruction model, double sigma_px, uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma_px);
  for (auto& [id, image] : model.images) {
    for (colmap::Point2D& point : image.points2D) point.xy += Eigen::Vector2d(noise(random), noise(random));
  }
  for (auto& [key, segment] : model.segments2D) {
    segment.p1 += Eigen::Vector2d(noise(random), noise(random));
    segment.p2 += Eigen::Vector2d(noise(random), noise(random));
  }
  return model;
}

BundleAdjustmentOptions IntrinsicsFree(bool poses_free) {
  BundleAdjustmentOptions options;
  options.constant_poses = !poses_free;
  options.refine_focal_length = true;
  options.refine_principal_point = true;
  options.refine_extra_params = true;
  options.num_threads = 1;
  return options;
}

// The analysis' entry for parameter `name` of the first camera (fails the test if absent).
const IntrinsicParameterConstraint& Parameter(const BundleAdjustmentSummary& summary, const std::string& name) {
  static const IntrinsicParameterConstraint missing;
  EXPECT_TRUE(summary.intrinsics.analysed) << summary.intrinsics.not_analysed;
  if (summary.intrinsics.cameras.empty()) return ADD_FAILURE() << "no camera analysed", missing;
  for (const IntrinsicParameterConstraint& p : summary.intrinsics.cameras.front().parameters) {
    if (p.name == name) return p;
  }
  return ADD_FAILURE() << "no parameter " << name, missing;
}

void Print(const char* what, const BundleAdjustmentSummary& summary, const Reconstruction& truth) {
  std::printf("%s: RMS points %.3f px, lines %.3f px; sigma-hat points %.3f, lines %.3f\n", what,
              summary.final_rms_point_px, summary.final_rms_line_px, summary.intrinsics.point_sigma_px,
              summary.intrinsics.line_sigma_px);
  const std::vector<double>& true_params = truth.cameras.begin()->second.params;
  for (const CameraIntrinsicsConstraint& camera : summary.intrinsics.cameras) {
    for (const IntrinsicParameterConstraint& p : camera.parameters) {
      std::printf("  %-3s truth %10.5g  refined %10.5g  sigma %9.3g  corner %8.3g px  %s %.3f  %s\n", p.name.c_str(),
                  true_params[p.index], p.value, p.sigma, p.corner_shift_px, p.partner.c_str(), p.correlation,
                  p.poorly_constrained ? "POORLY CONSTRAINED" : "");
    }
  }
}

// Every freed parameter's error against the truth within 4 σ (the σ is not wildly optimistic).
void ExpectErrorsWithinFourSigma(const BundleAdjustmentSummary& summary, const Reconstruction& truth) {
  const std::vector<double>& true_params = truth.cameras.begin()->second.params;
  for (const CameraIntrinsicsConstraint& camera : summary.intrinsics.cameras) {
    for (const IntrinsicParameterConstraint& p : camera.parameters) {
      EXPECT_LT(std::abs(p.value - true_params[p.index]), 4.0 * p.sigma) << p.name;
    }
  }
}

// Issue 18's simulation, through its own pipeline: 12 views, 200 lines and no points, SIMPLE_RADIAL
// k = −0.05, SimulateModels' input (noisy endpoints, lines to triangulate), the lines triangulated (ml),
// the principal point moved 20 px, then refined with the poses held and f, cx, cy, k freed. The endpoints
// determine the principal point (0.01–0.08 px) and the focal length (0.6 px), and k to ±0.005 — but the
// box covers only the middle of the frame (~260 px around the centre of 1024 x 768), so at the corner
// that 1σ of k is 1.7–1.9 px: flagged, and f and the principal point not.
TEST(IntrinsicsConstraintTest, EndpointsInTheFrameCentreLeaveDistortionAtTheCornersUndetermined) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.points = 0;
  options.lines = 200;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  for (uint64_t seed : {1, 2, 3}) {
    options.seed = seed;
    Reconstruction model, truth;
    std::string error;
    ASSERT_TRUE(simulation::SimulateModels(options, &model, &truth, &error)) << error;
    steps::TriangulateReport triangulation;
    ASSERT_TRUE(steps::Triangulate(steps::TriangulateOptions(), &model, &triangulation).ok());
    model.cameras.begin()->second.params[1] += 20.0;
    const BundleAdjustmentSummary summary = AdjustBundle(IntrinsicsFree(/*poses_free=*/false), &model);
    ASSERT_TRUE(summary.ok) << summary.message;
    Print(("box, 200 lines, poses held, seed " + std::to_string(seed)).c_str(), summary, truth);
    EXPECT_TRUE(Parameter(summary, "k").poorly_constrained) << "seed " << seed;
    for (const char* name : {"f", "cx", "cy"}) {
      EXPECT_FALSE(Parameter(summary, name).poorly_constrained) << name << ", seed " << seed;
    }
    EXPECT_EQ(summary.intrinsics.PoorlyConstrainedLines().size(), 1u);
    ExpectErrorsWithinFourSigma(summary, truth);
  }
}

// `model` (noise-free) seen through SIMPLE_RADIAL distortion `k` instead of its own: every keypoint and
// segment endpoint remapped along its ray (the pinhole part unchanged, so the ray, and the 3D point on
// it, stay the same), the cameras' k set.
Reconstruction WithDistortion(Reconstruction model, double k) {
  for (auto& [id, camera] : model.cameras) {
    const colmap::Camera old = camera;
    camera.params[3] = k;
    for (auto& [image_id, image] : model.images) {
      if (image.camera_id != id) continue;
      for (colmap::Point2D& point : image.points2D) point.xy = camera.ImgFromCam(old.CamFromImg(point.xy));
    }
    for (auto& [key, segment] : model.segments2D) {
      if (model.images.at(key.first).camera_id != id) continue;
      segment.p1 = camera.ImgFromCam(old.CamFromImg(segment.p1));
      segment.p2 = camera.ImgFromCam(old.CamFromImg(segment.p2));
    }
  }
  return model;
}

// The "volume" scene filling the frame (its cube is ~20° across from the ring, so f = 1100 px on 640 x
// 480 puts points near the corners), SIMPLE_RADIAL with a strong k = −0.3 (−3.7 % at the corner).
simulation::SimulationOptions FrameFillingVolume(int points, int lines) {
  simulation::SimulationOptions options;
  options.scene = "volume";
  options.views = 12;
  options.points = points;
  options.lines = lines;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  options.focal = 1100.0;
  return options;
}

// Points to the corners with the poses free: f and k are determined; the principal point is not (σ 1.4
// and 1.9 px: with free poses it trades against the cameras' rotations, why COLMAP holds it by default).
TEST(IntrinsicsConstraintTest, PointsSpreadToTheCornersDetermineStrongDistortionNotThePrincipalPoint) {
  const Reconstruction truth = WithDistortion(Truth(FrameFillingVolume(/*points=*/300, /*lines=*/0)), -0.3);
  Reconstruction model = WithNoise(truth, 0.5, 1);
  const BundleAdjustmentSummary summary = AdjustBundle(IntrinsicsFree(/*poses_free=*/true), &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  Print("volume, 300 points, k -0.3, poses free", summary, truth);
  EXPECT_FALSE(Parameter(summary, "f").poorly_constrained);
  EXPECT_FALSE(Parameter(summary, "k").poorly_constrained);
  EXPECT_TRUE(Parameter(summary, "cx").poorly_constrained);
  EXPECT_TRUE(Parameter(summary, "cy").poorly_constrained);
  ExpectErrorsWithinFourSigma(summary, truth);
}

// The command a COLMAP user types (--refine-poses --refine-intrinsics: f and k freed, the principal point
// held) on a well-posed points problem: nothing flagged.
TEST(IntrinsicsConstraintTest, AWellPosedPointsProblemFlagsNothing) {
  const Reconstruction truth = WithDistortion(Truth(FrameFillingVolume(/*points=*/300, /*lines=*/0)), -0.3);
  Reconstruction model = WithNoise(truth, 0.5, 2);
  BundleAdjustmentOptions options = IntrinsicsFree(/*poses_free=*/true);
  options.refine_principal_point = false;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  Print("volume, 300 points, k -0.3, poses free, principal point held", summary, truth);
  ASSERT_EQ(summary.intrinsics.cameras.size(), 1u);
  EXPECT_EQ(summary.intrinsics.cameras.front().parameters.size(), 2u);  // f, k
  EXPECT_EQ(summary.intrinsics.NumPoorlyConstrained(), 0);
  EXPECT_TRUE(summary.intrinsics.PoorlyConstrainedLines().empty());
  ExpectErrorsWithinFourSigma(summary, truth);
}

// Strong distortion (k = −0.3) and lines that fill the frame: the endpoints alone determine k (and
// everything else) with the poses held.
TEST(IntrinsicsConstraintTest, EndpointsFillingTheFrameDetermineStrongDistortion) {
  const Reconstruction truth = WithDistortion(Truth(FrameFillingVolume(/*points=*/0, /*lines=*/300)), -0.3);
  Reconstruction model = WithNoise(truth, 0.5, 1);
  const BundleAdjustmentSummary summary = AdjustBundle(IntrinsicsFree(/*poses_free=*/false), &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  Print("volume, 300 lines, k -0.3, poses held", summary, truth);
  EXPECT_EQ(summary.intrinsics.NumPoorlyConstrained(), 0);
  ExpectErrorsWithinFourSigma(summary, truth);
}

// Every intrinsic held: no analysis, nothing reported.
TEST(IntrinsicsConstraintTest, HeldIntrinsicsAreNotAnalysed) {
  const Reconstruction truth = Truth(FrameFillingVolume(/*points=*/100, /*lines=*/0));
  Reconstruction model = WithNoise(truth, 0.5, 1);
  BundleAdjustmentOptions options = IntrinsicsFree(/*poses_free=*/true);
  options.constant_intrinsics = true;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_FALSE(summary.intrinsics.analysed);
  EXPECT_TRUE(summary.intrinsics.cameras.empty());
  EXPECT_TRUE(summary.intrinsics.not_analysed.empty());
}

// The free gauge (GaugeFixing::kNone): the reduced matrix is singular, said rather than guessed.
TEST(IntrinsicsConstraintTest, AFreeGaugeIsNotAnalysed) {
  const Reconstruction truth = Truth(FrameFillingVolume(/*points=*/100, /*lines=*/0));
  Reconstruction model = WithNoise(truth, 0.5, 1);
  BundleAdjustmentOptions options = IntrinsicsFree(/*poses_free=*/true);
  options.gauge = GaugeFixing::kNone;
  const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_FALSE(summary.intrinsics.analysed);
  EXPECT_NE(summary.intrinsics.not_analysed.find("gauge"), std::string::npos);
  EXPECT_NE(summary.Report().find("not analysed"), std::string::npos);
}

// The spread of the estimates over noise seeds (Monte-Carlo, started at the truth each time) against the
// analysis' σ at each solution (its median over the seeds).
void CompareWithMonteCarlo(const char* what, const Reconstruction& truth, const BundleAdjustmentOptions& options,
                           int seeds) {
  std::vector<std::vector<double>> estimates, sigmas;
  std::vector<std::string> names;
  for (int seed = 1; seed <= seeds; ++seed) {
    Reconstruction model = WithNoise(truth, 0.5, 1000 + seed);
    const BundleAdjustmentSummary summary = AdjustBundle(options, &model);
    ASSERT_TRUE(summary.ok) << summary.message;
    ASSERT_TRUE(summary.intrinsics.analysed) << summary.intrinsics.not_analysed;
    const std::vector<IntrinsicParameterConstraint>& parameters = summary.intrinsics.cameras.front().parameters;
    estimates.resize(parameters.size());
    sigmas.resize(parameters.size());
    names.resize(parameters.size());
    for (size_t j = 0; j < parameters.size(); ++j) {
      estimates[j].push_back(parameters[j].value);
      sigmas[j].push_back(parameters[j].sigma);
      names[j] = parameters[j].name;
    }
  }
  for (size_t j = 0; j < names.size(); ++j) {
    double mean = 0.0, spread = 0.0;
    for (double v : estimates[j]) mean += v / seeds;
    for (double v : estimates[j]) spread += (v - mean) * (v - mean) / (seeds - 1);
    spread = std::sqrt(spread);
    std::vector<double> s = sigmas[j];
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    const double sigma = s[s.size() / 2];
    std::printf("%s: %-3s Monte-Carlo spread %.4g over %d seeds, analysis sigma %.4g (ratio %.3f)\n", what,
                names[j].c_str(), spread, seeds, sigma, sigma / spread);
    // With 40 seeds the sample spread is within ±25 % of the true one at ~2.2 standard errors
    // (relative standard error 1/√(2·39) = 11 %).
    EXPECT_NEAR(sigma / spread, 1.0, 0.25) << what << " " << names[j];
  }
}

TEST(IntrinsicsConstraintTest, SigmaAgreesWithTheMonteCarloSpreadOfTheEstimate) {
  const Reconstruction truth = WithDistortion(Truth(FrameFillingVolume(/*points=*/150, /*lines=*/0)), -0.3);
  CompareWithMonteCarlo("volume, 150 points, poses free", truth, IntrinsicsFree(/*poses_free=*/true), 40);
}

TEST(IntrinsicsConstraintTest, SigmaAgreesWithTheMonteCarloSpreadFromEndpointsAlone) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.points = 0;
  options.lines = 200;
  options.camera_model = "SIMPLE_RADIAL";
  options.cameras = 1;
  CompareWithMonteCarlo("box, 200 lines, poses held", Truth(options), IntrinsicsFree(/*poses_free=*/false), 40);
}

}  // namespace
}  // namespace plucker
