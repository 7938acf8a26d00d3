#include "plucker/pipeline/model_point_triangulation.h"

#include <gtest/gtest.h>

#include "plucker/pipeline/model_evaluation.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::pipeline {
namespace {

using colmap::Reconstruction;
using colmap::Point3D;
using colmap::point2D_t;
using colmap::ValidateReconstruction;

TEST(ModelPointTriangulationTest, NoiseFreePointsAreExactThroughDistortion) {
  for (const char* camera : {"PINHOLE", "SIMPLE_RADIAL", "OPENCV"}) {
    SimulationOptions options;
    options.noise_px = 0.0;
    options.camera_model = camera;
    Reconstruction input, reference;
    std::string error;
    ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
    const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
    EXPECT_EQ(report.triangulated, report.tracks) << camera;
    const ModelEvaluation e = EvaluateModel(reference, input, EvaluationFrame::kWorld);
    EXPECT_LT(e.point_error.rms, 1e-9) << camera;
    EXPECT_LT(e.points_reprojection_px.rms, 1e-6) << camera;
  }
}

TEST(ModelPointTriangulationTest, ABadTrackIsRemovedAndTheRestCompletes) {
  SimulationOptions options;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
  // Point 5 observed twice in the same image: invalid.
  Point3D& bad = input.points3D.at(5);
  bad.track.push_back(bad.track.front());
  input.images.at(bad.track.front().image_id).points2D.push_back(
      input.images.at(bad.track.front().image_id).points2D.at(bad.track.front().point2D_idx));
  bad.track.back().point2D_idx = static_cast<point2D_t>(input.images.at(bad.track.front().image_id).points2D.size() - 1);
  const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].find("point 5"), std::string::npos) << report.skipped[0];
  EXPECT_EQ(input.points3D.count(5), 0u);
  EXPECT_EQ(report.triangulated, report.tracks - 1);
  EXPECT_TRUE(ValidateReconstruction(input).ok()) << ValidateReconstruction(input).message();
}

TEST(ModelPointTriangulationTest, SameResultForAnyThreadCount) {
  SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.points = 600;
  options.camera_model = "OPENCV";
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
  // One bad track, so that the removal path is part of the comparison.
  input.points3D.at(7).track.push_back(input.points3D.at(7).track.front());
  Reconstruction one = input;
  const ModelPointTriangulationReport report_one = TriangulateModelPoints(FindPointTriangulator("trifocal"), &one, {}, 1);
  ASSERT_EQ(report_one.skipped.size(), 1u);
  for (const int threads : {2, 3, 8}) {
    Reconstruction many = input;
    int last_done = 0;
    const ModelPointTriangulationReport report =
        TriangulateModelPoints(FindPointTriangulator("trifocal"), &many, [&](int done, int) { last_done = done; }, threads);
    EXPECT_TRUE(many == one) << threads << " threads";
    EXPECT_EQ(report.skipped, report_one.skipped);
    EXPECT_EQ(report.triangulated, report_one.triangulated);
    EXPECT_EQ(last_done, report.tracks);
  }
}

}  // namespace
}  // namespace plucker::pipeline
