#include "plucker/pipeline/model_line_triangulation.h"

#include <gtest/gtest.h>

#include "plucker/pipeline/model_evaluation.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::pipeline {
namespace {

using colmap::Reconstruction;
using colmap::ValidateReconstruction;

ModelEvaluation SimulateAndTriangulate(double noise, const std::string& camera, const std::string& scene = "planes") {
  SimulationOptions options;
  options.noise_px = noise;
  options.camera_model = camera;
  options.scene = scene;
  options.lines = 60;
  Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
  const ModelLineTriangulationReport report = TriangulateModelLines(FindLineTriangulator("opta"), &input);
  EXPECT_EQ(report.triangulated, report.tracks);
  EXPECT_TRUE(report.skipped.empty());
  EXPECT_TRUE(ValidateReconstruction(input).ok());
  return EvaluateModel(reference, input, EvaluationFrame::kNormalized);
}

TEST(ModelLineTriangulationTest, NoiseFreeScenesGiveTheTrueLinesForEveryCameraModel) {
  for (const char* camera : {"PINHOLE", "SIMPLE_RADIAL", "OPENCV"}) {
    for (const char* scene : {"planes", "box"}) {
      const ModelEvaluation e = SimulateAndTriangulate(0.0, camera, scene);
      EXPECT_EQ(e.qr.count, e.reference_lines) << camera << " " << scene;
      EXPECT_LT(e.qr.rms, 1e-8) << camera << " " << scene;
      EXPECT_LT(e.lines_reprojection_px.rms, 1e-6) << camera << " " << scene;
    }
  }
}

TEST(ModelLineTriangulationTest, ErrorsScaleWithTheNoise) {
  const ModelEvaluation low = SimulateAndTriangulate(0.5, "SIMPLE_RADIAL");
  const ModelEvaluation high = SimulateAndTriangulate(1.0, "SIMPLE_RADIAL");
  // First order: the 3D error is linear in σ (same scene and noise draws, scaled).
  EXPECT_NEAR(high.qr.rms / low.qr.rms, 2.0, 0.2);
  // Endpoint residuals: 2 per segment, 4 line parameters per track, so the RMS sits just below σ.
  EXPECT_GT(low.lines_reprojection_px.rms, 0.7 * 0.5);
  EXPECT_LT(low.lines_reprojection_px.rms, 1.0 * 0.5);
}

TEST(ModelLineTriangulationTest, ABadTrackIsReportedAndTheRestCompletes) {
  SimulationOptions options;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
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

TEST(ModelLineTriangulationTest, SameResultForAnyThreadCount) {
  SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.lines = 200;
  options.camera_model = "SIMPLE_RADIAL";
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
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
}  // namespace plucker::pipeline
