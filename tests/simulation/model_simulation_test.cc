#include "plucker/simulation/model_simulation.h"

#include <gtest/gtest.h>

#include "plucker/evaluation/model_evaluation.h"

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
