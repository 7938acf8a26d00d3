#include "plucker/simulation/model_simulation.h"

#include <gtest/gtest.h>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker::simulation {
namespace {

using colmap::CameraModelIds;
using colmap::CameraModelIdToName;
using colmap::Reconstruction;
using colmap::ValidateReconstruction;

TEST(ModelSimulationTest, ReferenceIsExactAndInputNoiseHasTheRequestedSigma) {
  for (const char* scene : {"planes", "box"}) {
    SimulationOptions options;
    options.scene = scene;
    options.noise_px = 1.0;
    options.points = 2000;
    Reconstruction input, reference;
    std::string error;
    ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
    ASSERT_TRUE(ValidateReconstruction(reference).ok());
    ASSERT_TRUE(ValidateReconstruction(input).ok());
    EXPECT_LT(evaluation::Summarize(evaluation::PointReprojectionErrors(reference)).rms, 1e-9);
    EXPECT_LT(evaluation::Summarize(evaluation::LineReprojectionErrors(reference)).rms, 1e-9);
    // Input keypoints vs the true points: 2D Gaussian with σ = 1 per axis, so E|e|² = 2.
    Reconstruction truth_points = input;
    truth_points.points3D = reference.points3D;
    const evaluation::Summary s = evaluation::Summarize(evaluation::PointReprojectionErrors(truth_points));
    EXPECT_NEAR(s.rms, std::sqrt(2.0), 0.05) << scene;
    EXPECT_TRUE(input.lines3D.empty());
    EXPECT_GT(reference.lines3D.size(), 20u);
  }
}

TEST(ModelSimulationTest, BadOptionsAreNamed) {
  Reconstruction input, reference;
  std::string error;
  SimulationOptions options;
  options.scene = "castle";
  EXPECT_FALSE(SimulateModels(options, &input, &reference, &error));
  EXPECT_NE(error.find("--scene"), std::string::npos);
  options = SimulationOptions();
  options.views = 1;
  EXPECT_FALSE(SimulateModels(options, &input, &reference, &error));
  EXPECT_NE(error.find("--views"), std::string::npos);
  options = SimulationOptions();
  options.noise_px = -1.0;
  EXPECT_FALSE(SimulateModels(options, &input, &reference, &error));
  options = SimulationOptions();
  options.camera_model = "FISHEYE42";
  EXPECT_FALSE(SimulateModels(options, &input, &reference, &error));
  EXPECT_NE(error.find("--camera"), std::string::npos);
  for (int samples : {-1, 101}) {
    options = SimulationOptions();
    options.segment_samples = samples;
    EXPECT_FALSE(SimulateModels(options, &input, &reference, &error)) << samples;
    EXPECT_NE(error.find("--segment-samples"), std::string::npos) << error;
  }
}

// Noise-free samples lie on the image of their 3D line: undistorted (the camera model's own CamFromImg),
// each is on the line's projection through the normalised camera [R | t] (ProjectLine, an independent
// projection of the Plücker line), strictly between the endpoints' images.
TEST(ModelSimulationTest, SegmentSamplesLieOnTheImageOfTheirLine) {
  SimulationOptions options;
  options.camera_model = "SIMPLE_RADIAL";
  options.noise_px = 0.0;
  options.segment_samples = 4;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
  int checked = 0;
  for (const auto& [key, segment] : reference.segments2D) {
    if (!segment.HasLine3D()) continue;
    EXPECT_LE(segment.samples.size(), 4u);
    const colmap::Image& image = reference.images.at(segment.image_id);
    const colmap::Camera& camera = reference.cameras.at(image.camera_id);
    Matrix34d P;
    P << image.cam_from_world.rotation.toRotationMatrix(), image.cam_from_world.translation;
    const Eigen::Vector3d l = ProjectLine(P, reference.lines3D.at(segment.line3D_id).line);
    const Eigen::Vector2d along = segment.p2 - segment.p1;
    for (const Eigen::Vector2d& sample : segment.samples) {
      const Eigen::Vector3d ray = colmap::CameraModelCamFromImg(camera.model_id, camera.params, sample);
      EXPECT_LT(std::abs(l.dot(ray / ray.z())) / l.head<2>().norm(), 1e-9) << "segment " << key.second;
      const double fraction = along.dot(sample - segment.p1) / along.squaredNorm();
      EXPECT_GT(fraction, 0.0);
      EXPECT_LT(fraction, 1.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // Input and reference carry the same samples up to the noise (none here).
  EXPECT_EQ(input.segments2D.begin()->second.samples, reference.segments2D.begin()->second.samples);
}

TEST(ModelSimulationTest, EveryCameraModelSimulatesExactly) {
  for (int model_id : CameraModelIds()) {
    SimulationOptions options;
    options.camera_model = CameraModelIdToName(model_id);
    options.noise_px = 0.0;
    Reconstruction input, reference;
    std::string error;
    ASSERT_TRUE(SimulateModels(options, &input, &reference, &error)) << error;
    ASSERT_TRUE(ValidateReconstruction(reference).ok()) << options.camera_model;
    EXPECT_GT(reference.points3D.size(), 100u) << options.camera_model;
    EXPECT_LT(evaluation::Summarize(evaluation::PointReprojectionErrors(reference)).rms, 1e-9) << options.camera_model;
    EXPECT_LT(evaluation::Summarize(evaluation::LineReprojectionErrors(reference)).rms, 1e-6) << options.camera_model;
  }
}

}  // namespace
}  // namespace plucker::simulation
