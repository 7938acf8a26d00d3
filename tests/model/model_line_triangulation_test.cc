#include "plucker/model/model_line_triangulation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "plucker/ceres/line_ml.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/sim/trajectory_scene.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::model {
namespace {

using colmap::Camera;
using colmap::CameraModelNameToId;
using colmap::Image;
using colmap::image_t;
using colmap::line3D_t;
using colmap::LineSegment2D;
using colmap::Reconstruction;
using colmap::segment_t;
using colmap::ValidateReconstruction;

evaluation::ModelEvaluation SimulateAndTriangulate(double noise, const std::string& camera,
                                                   const std::string& scene = "planes") {
  simulation::SimulationOptions options;
  options.noise_px = noise;
  options.camera_model = camera;
  options.scene = scene;
  options.lines = 60;
  Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  const ModelLineTriangulationReport report = TriangulateModelLines(FindLineTriangulator("opta"), &input);
  EXPECT_EQ(report.triangulated, report.tracks);
  EXPECT_TRUE(report.skipped.empty());
  EXPECT_TRUE(ValidateReconstruction(input).ok());
  return evaluation::EvaluateModel(reference, input, evaluation::EvaluationFrame::kNormalized);
}

TEST(ModelLineTriangulationTest, NoiseFreeScenesGiveTheTrueLinesForEveryCameraModel) {
  for (const char* camera : {"PINHOLE", "SIMPLE_RADIAL", "OPENCV"}) {
    for (const char* scene : {"planes", "box"}) {
      const evaluation::ModelEvaluation e = SimulateAndTriangulate(0.0, camera, scene);
      EXPECT_EQ(e.qr.count, e.reference_lines) << camera << " " << scene;
      EXPECT_LT(e.qr.rms, 1e-8) << camera << " " << scene;
      EXPECT_LT(e.lines_reprojection_px.rms, 1e-6) << camera << " " << scene;
    }
  }
}

TEST(ModelLineTriangulationTest, ErrorsScaleWithTheNoise) {
  const evaluation::ModelEvaluation low = SimulateAndTriangulate(0.5, "SIMPLE_RADIAL");
  const evaluation::ModelEvaluation high = SimulateAndTriangulate(1.0, "SIMPLE_RADIAL");
  // First order: the 3D error is linear in σ (same scene and noise draws, scaled).
  EXPECT_NEAR(high.qr.rms / low.qr.rms, 2.0, 0.2);
  // Endpoint residuals: 2 per segment, 4 line parameters per track, so the RMS sits just below σ.
  EXPECT_GT(low.lines_reprojection_px.rms, 0.7 * 0.5);
  EXPECT_LT(low.lines_reprojection_px.rms, 1.0 * 0.5);
}

TEST(ModelLineTriangulationTest, ABadTrackIsReportedAndTheRestCompletes) {
  simulation::SimulationOptions options;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  // Collapse every segment of line 3 to a point: that track cannot be triangulated.
  for (auto& [key, segment] : input.segments2D) {
    if (segment.line3D_id == 3) segment.p2 = segment.p1;
  }
  const ModelLineTriangulationReport report = TriangulateModelLines(FindLineTriangulator("opta"), &input);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].find("line track 3"), std::string::npos) << report.skipped[0];
  EXPECT_NE(report.skipped[0].find("do not span a line"), std::string::npos) << report.skipped[0];
  EXPECT_EQ(report.triangulated, report.tracks - 1);
  EXPECT_EQ(input.lines3D.count(3), 0u);
  EXPECT_TRUE(ValidateReconstruction(input).ok());  // the segments keep their id: an untriangulated track
}

// A model of a straight camera path (lib/plucker/sim/trajectory_scene.h) with SIMPLE_RADIAL cameras:
// the scene's poses, its segments observed through the distortion, one track per segment (LINE3D_ID =
// index + 1).
Reconstruction TrajectoryModel(const TrajectoryScene& scene) {
  Reconstruction model;
  Camera camera;
  camera.camera_id = 1;
  camera.model_id = CameraModelNameToId("SIMPLE_RADIAL");
  camera.width = 640;
  camera.height = 480;
  camera.params = {400.0, 320.0, 240.0, 0.05};
  model.cameras[1] = camera;
  Eigen::Matrix3d K;
  K << 400.0, 0.0, 320.0, 0.0, 400.0, 240.0, 0.0, 0.0, 1.0;
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    const Matrix34d Rt = K.inverse() * scene.cameras[i].P;
    Image image;
    image.image_id = static_cast<image_t>(i + 1);
    image.name = "frame" + std::to_string(i) + ".png";
    image.camera_id = 1;
    image.cam_from_world.rotation = Eigen::Quaterniond(Eigen::Matrix3d(Rt.leftCols<3>()));
    image.cam_from_world.translation = Rt.col(3);
    model.images[image.image_id] = image;
  }
  for (size_t k = 0; k < scene.segments.size(); ++k) {
    for (const auto& [image_id, image] : model.images) {
      LineSegment2D segment;
      segment.image_id = image_id;
      segment.segment_id = static_cast<segment_t>(k);
      segment.p1 = camera.ImgFromCam(image.cam_from_world * scene.segments[k].start);
      segment.p2 = camera.ImgFromCam(image.cam_from_world * scene.segments[k].end);
      segment.line3D_id = k + 1;
      model.segments2D[{image_id, segment.segment_id}] = segment;
    }
  }
  return model;
}

TEST(ModelLineTriangulationTest, CollinearCentresRecoverTheLinesAndReportTheDegenerateOnesById) {
  constexpr double kOneDegree = 3.14159265358979323846 / 180.0;
  for (TrajectoryKind kind : {TrajectoryKind::kSideways, TrajectoryKind::kForward, TrajectoryKind::kAlongOpticalAxis}) {
    const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, 30, 8, 21);
    std::vector<line3D_t> expected_degenerate;  // coplanar with the path, or nearly (plane spread < 1°)
    for (size_t k = 0; k < scene.segments.size(); ++k) {
      if (PlaneAngleSpread(scene, scene.segments[k].Line()) < kOneDegree) expected_degenerate.push_back(k + 1);
    }
    ASSERT_GE(expected_degenerate.size(), 8u);
    for (const char* method : {"lin", "lina", "opta", "opta-enum", "ml"}) {
      Reconstruction model = TrajectoryModel(scene);
      const ModelLineTriangulationReport report = TriangulateModelLines(FindLineTriangulatorWithCeres(method), &model);
      const std::string where = std::string(method) + " " + ToString(kind);
      EXPECT_EQ(report.degenerate, expected_degenerate) << where;
      EXPECT_EQ(report.triangulated + static_cast<int>(report.degenerate.size()), report.tracks) << where;
      for (size_t i = 0; i < report.degenerate.size(); ++i) {
        EXPECT_NE(report.skipped[i].find("line track " + std::to_string(report.degenerate[i])), std::string::npos)
            << where << ": " << report.skipped[i];
      }
      EXPECT_FALSE(report.notes.empty()) << where;  // the algebraic optimum was the path for most tracks
      for (const auto& [id, line] : model.lines3D) {
        EXPECT_LT(QuasiRiemannianLineDistance(line.line, scene.segments[id - 1].Line()), 1e-8)
            << where << " line " << id;
        EXPECT_LT(line.error, 1e-6) << where << " line " << id;
      }
      EXPECT_TRUE(ValidateReconstruction(model).ok()) << where;
    }
  }
}

// The degeneracy threshold (LineTriangulationOptions) of every method through the model level: with 5°
// instead of 1°, exactly the tracks whose planes spread less than 5° are the degenerate ones.
TEST(ModelLineTriangulationTest, TheDegeneracyThresholdIsAnOptionOfEveryMethod) {
  constexpr double kFiveDegrees = 5.0 * 3.14159265358979323846 / 180.0;
  const TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kSideways, 6, 30, 8, 21);
  std::vector<line3D_t> expected;
  for (size_t k = 0; k < scene.segments.size(); ++k) {
    if (PlaneAngleSpread(scene, scene.segments[k].Line()) < kFiveDegrees) expected.push_back(k + 1);
  }
  LineTriangulationOptions options;
  options.min_plane_angle_deg = 5.0;
  for (const char* method : {"lin", "lina", "opta", "opta-enum", "ml"}) {
    Reconstruction model = TrajectoryModel(scene);
    const ModelLineTriangulationReport defaults = TriangulateModelLines(FindLineTriangulatorWithCeres(method), &model);
    model = TrajectoryModel(scene);
    const ModelLineTriangulationReport report =
        TriangulateModelLines(FindConfigurableLineTriangulatorWithCeres(method), options, &model);
    EXPECT_EQ(report.degenerate, expected) << method;
    EXPECT_GT(report.degenerate.size(), defaults.degenerate.size()) << method;
    EXPECT_EQ(report.triangulated + static_cast<int>(report.degenerate.size()), report.tracks) << method;
  }
}

TEST(ModelLineTriangulationTest, SameResultForAnyThreadCount) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.lines = 200;
  options.camera_model = "SIMPLE_RADIAL";
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  for (auto& [key, segment] : input.segments2D) {
    if (segment.line3D_id == 5) segment.p2 = segment.p1;  // one bad track in the comparison
  }
  Reconstruction one = input;
  const ModelLineTriangulationReport report_one = TriangulateModelLines(FindLineTriangulator("opta"), &one, {}, 1);
  ASSERT_EQ(report_one.skipped.size(), 1u);
  for (const int threads : {2, 3, 8}) {
    Reconstruction many = input;
    const ModelLineTriangulationReport report = TriangulateModelLines(FindLineTriangulator("opta"), &many, {}, threads);
    EXPECT_TRUE(many == one) << threads << " threads";
    EXPECT_EQ(report.skipped, report_one.skipped);
    EXPECT_EQ(report.triangulated, report_one.triangulated);
  }
}

}  // namespace
}  // namespace plucker::model
