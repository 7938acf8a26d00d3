#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/model_simulation.h"

#include <gtest/gtest.h>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker {
namespace {

// The "volume" scene as the bundle-adjustment tests use it: 12 images, 300 points, 40 lines.
simulation::SimulationOptions VolumeScene() {
  simulation::SimulationOptions options;
  options.scene = "volume";
  options.views = 12;
  options.points = 300;
  options.lines = 40;
  return options;
}

colmap::Reconstruction Simulate(const simulation::SimulationOptions& options) {
  colmap::Reconstruction model;
  std::string error;
  EXPECT_TRUE(simulation::SimulateScene(options, &model, &error)) << error;
  return model;
}

TEST(ModelSimulationVolumeTest, NoiseFreeObservationsAreExactProjections) {
  simulation::SimulationOptions options = VolumeScene();
  options.camera_model = "OPENCV";
  options.cameras = 2;
  const colmap::Reconstruction model = Simulate(options);
  EXPECT_TRUE(colmap::ValidateReconstruction(model).ok()) << colmap::ValidateReconstruction(model).message();
  EXPECT_EQ(model.images.size(), 12u);
  EXPECT_GT(model.points3D.size(), 250u);
  EXPECT_GT(model.lines3D.size(), 30u);
  for (const auto& [id, point] : model.points3D) {
    ASSERT_GE(point.track.size(), 2u);
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const Eigen::Vector2d projected = model.cameras.at(image.camera_id).ImgFromCam(image.cam_from_world * point.xyz);
      EXPECT_LT((projected - image.points2D[element.point2D_idx].xy).norm(), 1e-9);
    }
  }
  // Segment endpoints lie on the line's image (after undistortion).
  for (const auto& [id, line] : model.lines3D) {
    for (const colmap::LineTrackElement& element : line.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      const colmap::LineSegment2D& segment = model.segments2D.at({element.image_id, element.segment_id});
      Matrix34d P;
      P << image.cam_from_world.RotationMatrix(), image.cam_from_world.translation;
      const Eigen::Vector3d l = ProjectLine(P, line.line);  // normalised image coordinates
      for (const Eigen::Vector2d& p : {segment.p1, segment.p2}) {
        EXPECT_LT(std::abs(l.dot(camera.CamFromImg(p))), 1e-10);
      }
    }
  }
}

TEST(ModelPerturbationTest, PerturbationMovesWhatItShould) {
  const colmap::Reconstruction truth = Simulate(VolumeScene());
  colmap::Reconstruction model = truth;
  simulation::PerturbationOptions perturbation;
  perturbation.keep = {1};
  simulation::PerturbReconstruction(perturbation, &model);
  EXPECT_EQ(model.images.at(1).cam_from_world.translation, truth.images.at(1).cam_from_world.translation);
  for (const auto& [id, image] : model.images) {
    if (id == 1) continue;
    const double angle = image.cam_from_world.rotation.angularDistance(truth.images.at(id).cam_from_world.rotation);
    EXPECT_NEAR(angle, M_PI / 180.0, 1e-9);
    EXPECT_NEAR((image.ProjectionCenter() - truth.images.at(id).ProjectionCenter()).norm(), 0.4, 1e-9);
  }
  for (const auto& [id, line] : model.lines3D) {
    EXPECT_LT(std::abs(line.line.KleinResidual()), 1e-12);
    EXPECT_NEAR(LineAngle(line.line, truth.lines3D.at(id).line), M_PI / 180.0, 1e-9);
  }
}

}  // namespace
}  // namespace plucker
