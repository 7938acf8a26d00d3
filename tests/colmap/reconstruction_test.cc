#include "plucker/colmap/scene/reconstruction.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

std::string Problem(const Reconstruction& model) {
  const Status status = ValidateReconstruction(model);
  EXPECT_FALSE(status.ok());
  return status.message();
}

TEST(Reconstruction, ExampleModelIsValid) {
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  const Status status = ValidateReconstruction(model);
  EXPECT_TRUE(status.ok()) << status.message();
}

TEST(Reconstruction, ValidationNamesTheOffendingElement) {
  const Reconstruction valid = testing::MakeModelWithEveryCameraModel();
  {
    Reconstruction model = valid;
    model.cameras.begin()->second.model_id = 11;
    EXPECT_NE(Problem(model).find("unknown camera model id 11"), std::string::npos);
  }
  {
    Reconstruction model = valid;
    model.images.begin()->second.camera_id = 12345;
    EXPECT_NE(Problem(model).find("camera 12345 does not exist"), std::string::npos);
  }
  {
    Reconstruction model = valid;
    Point3D& point = model.points3D.begin()->second;
    point.track.push_back(point.track.front());
    EXPECT_NE(Problem(model).find("twice"), std::string::npos);
  }
  {
    Reconstruction model = valid;
    Point3D& point = model.points3D.begin()->second;
    const TrackElement dropped = point.track.back();
    point.track.pop_back();
    const std::string message = Problem(model);
    EXPECT_NE(
        message.find("image " + std::to_string(dropped.image_id) + ", point2D " + std::to_string(dropped.point2D_idx)),
        std::string::npos)
        << message;
  }
  {
    Reconstruction model = valid;
    model.lines3D.begin()->second.track.pop_back();
    EXPECT_NE(Problem(model).find("but the track of that line"), std::string::npos);
  }
  {
    Reconstruction model = valid;
    model.segments2D.begin()->second.p1.x() = std::numeric_limits<double>::infinity();
    EXPECT_NE(Problem(model).find("not finite"), std::string::npos);
  }
}

TEST(Reconstruction, ProjectionCenter) {
  Image image;
  image.cam_from_world.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d center(1.0, -2.0, 0.5);
  image.cam_from_world.translation = -(image.cam_from_world.RotationMatrix() * center);
  EXPECT_LT((image.ProjectionCenter() - center).norm(), 1e-12);
  EXPECT_LT((image.cam_from_world * center).norm(), 1e-12);
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
