#include "plucker/model/model_point_triangulation.h"

#include <gtest/gtest.h>

#include "plucker/evaluation/model_evaluation.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::model {
namespace {

using colmap::Image;
using colmap::image_t;
using colmap::kInvalidPoint3DId;
using colmap::point2D_t;
using colmap::Point3D;
using colmap::point3D_t;
using colmap::Reconstruction;
using colmap::TrackElement;
using colmap::ValidateReconstruction;

TEST(ModelPointTriangulationTest, NoiseFreePointsAreExactThroughDistortion) {
  for (const char* camera : {"PINHOLE", "SIMPLE_RADIAL", "OPENCV"}) {
    simulation::SimulationOptions options;
    options.noise_px = 0.0;
    options.camera_model = camera;
    Reconstruction input, reference;
    std::string error;
    ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
    const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
    EXPECT_EQ(report.triangulated, report.tracks) << camera;
    const evaluation::ModelEvaluation e =
        evaluation::EvaluateModel(reference, input, evaluation::EvaluationFrame::kWorld);
    EXPECT_LT(e.point_error.rms, 1e-9) << camera;
    EXPECT_LT(e.points_reprojection_px.rms, 1e-6) << camera;
  }
}

TEST(ModelPointTriangulationTest, ABadTrackIsRemovedAndTheRestCompletes) {
  simulation::SimulationOptions options;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  // Point 5 keeps one observation: a track of one view cannot be triangulated.
  Point3D& bad = input.points3D.at(5);
  for (size_t k = 1; k < bad.track.size(); ++k) {
    input.images.at(bad.track[k].image_id).points2D.at(bad.track[k].point2D_idx).point3D_id = kInvalidPoint3DId;
  }
  bad.track.resize(1);
  const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].find("point 5"), std::string::npos) << report.skipped[0];
  EXPECT_NE(report.skipped[0].find("at least 2 views"), std::string::npos) << report.skipped[0];
  EXPECT_EQ(input.points3D.count(5), 0u);
  EXPECT_EQ(report.triangulated, report.tracks - 1);
  EXPECT_TRUE(ValidateReconstruction(input).ok()) << ValidateReconstruction(input).message();
}

// A keypoint of `image_id` at `xy` naming `point_id`, added to the point's track at `position`.
void AddObservation(Reconstruction* model, point3D_t point_id, image_t image_id, const Eigen::Vector2d& xy,
                    size_t position) {
  Image& image = model->images.at(image_id);
  image.points2D.push_back({xy, point_id});
  Point3D& point = model->points3D.at(point_id);
  point.track.insert(point.track.begin() + static_cast<long>(position),
                     {image_id, static_cast<point2D_t>(image.points2D.size() - 1)});
}

TEST(ModelPointTriangulationTest, TracksThatSeeAnImageTwiceAreKept) {
  // COLMAP keeps them. Point 5 gets a second, 6 px-off observation in the image of its first one,
  // listed before the true one; point 9 a second, exact one. Both are kept; point 5 is triangulated from
  // its true observation (the one closest to the point), exactly, and the note names it.
  simulation::SimulationOptions options;
  options.noise_px = 0.0;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  const TrackElement first = input.points3D.at(5).track.front();
  const Eigen::Vector2d xy = input.images.at(first.image_id).points2D.at(first.point2D_idx).xy;
  AddObservation(&input, 5, first.image_id, xy + Eigen::Vector2d(6.0, 0.0), 0);
  const TrackElement first9 = input.points3D.at(9).track.front();
  AddObservation(&input, 9, first9.image_id, input.images.at(first9.image_id).points2D.at(first9.point2D_idx).xy, 1);
  ASSERT_TRUE(ValidateReconstruction(input).ok()) << ValidateReconstruction(input).message();

  const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
  EXPECT_TRUE(report.skipped.empty()) << report.skipped.front();
  EXPECT_EQ(report.triangulated, report.tracks);
  ASSERT_EQ(report.notes.size(), 2u);
  const std::string expected =
      "image " + std::to_string(first.image_id) + " keypoint " + std::to_string(first.point2D_idx);
  EXPECT_NE(report.notes[0].find("point 5"), std::string::npos) << report.notes[0];
  EXPECT_NE(report.notes[0].find(expected + ")"), std::string::npos) << report.notes[0];
  EXPECT_LT((input.points3D.at(5).xyz - reference.points3D.at(5).xyz).norm(), 1e-9);
  EXPECT_LT((input.points3D.at(9).xyz - reference.points3D.at(9).xyz).norm(), 1e-9);
  // The error is over the whole track: the 6 px-off observation counts.
  EXPECT_NEAR(input.points3D.at(5).error, 6.0 / input.points3D.at(5).track.size(), 1e-6);
  EXPECT_TRUE(ValidateReconstruction(input).ok());
}

TEST(ModelPointTriangulationTest, TwoViewUsesTheBestConditionedPairOfLongerTracksAndSaysSo) {
  simulation::SimulationOptions options;
  options.noise_px = 0.0;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  int longer = 0;
  for (const auto& [id, point] : input.points3D) longer += point.track.size() > 2;
  ASSERT_GT(longer, 0);
  const ModelPointTriangulationReport report = TriangulateModelPoints(FindPointTriangulator("two-view"), &input);
  EXPECT_TRUE(report.skipped.empty()) << report.skipped.front();
  EXPECT_EQ(report.triangulated, report.tracks);
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("two-view: " + std::to_string(longer) + " points"), std::string::npos)
      << report.notes[0];
  const evaluation::ModelEvaluation e =
      evaluation::EvaluateModel(reference, input, evaluation::EvaluationFrame::kWorld);
  EXPECT_LT(e.point_error.rms, 1e-9);
}

TEST(ModelPointTriangulationTest, SameResultForAnyThreadCount) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 12;
  options.points = 600;
  options.camera_model = "OPENCV";
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  // One bad track (a single view), so that the removal path is part of the comparison, and one that sees
  // an image twice (kept, with a note).
  input.points3D.at(7).track.resize(1);
  input.points3D.at(8).track.push_back(input.points3D.at(8).track.front());
  Reconstruction one = input;
  const ModelPointTriangulationReport report_one =
      TriangulateModelPoints(FindPointTriangulator("trifocal"), &one, {}, 1);
  ASSERT_EQ(report_one.skipped.size(), 1u);
  for (const int threads : {2, 3, 8}) {
    Reconstruction many = input;
    int last_done = 0;
    const ModelPointTriangulationReport report = TriangulateModelPoints(
        FindPointTriangulator("trifocal"), &many, [&](int done, int) { last_done = done; }, threads);
    EXPECT_TRUE(many == one) << threads << " threads";
    EXPECT_EQ(report.skipped, report_one.skipped);
    EXPECT_EQ(report.notes, report_one.notes);
    EXPECT_EQ(report.triangulated, report_one.triangulated);
    EXPECT_EQ(last_done, report.tracks);
  }
}

}  // namespace
}  // namespace plucker::model
