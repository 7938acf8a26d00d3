#include "plucker/colmap/scene/camera_checks.h"

#include <gtest/gtest.h>

#include <limits>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

Camera Make(int model_id, std::vector<double> params) {
  Camera camera;
  camera.camera_id = 7;
  camera.model_id = model_id;
  camera.width = 640;
  camera.height = 480;
  camera.params = std::move(params);
  return camera;
}

TEST(CameraChecks, RealisticCamerasOfEveryModelPass) {
  for (int model_id : CameraModelIds()) {
    const Status status = CheckCameraIntrinsics(Make(model_id, testing::ExampleParams(model_id)));
    EXPECT_TRUE(status.ok()) << CameraModelIdToName(model_id) << ": " << status.message();
  }
}

TEST(CameraChecks, BadFocalLengthsAreRefusedNamingTheCamera) {
  for (double f : {0.0, -500.0, 1e300, 1e-300, std::numeric_limits<double>::quiet_NaN()}) {
    const Status status = CheckCameraIntrinsics(Make(1, {f, 500.0, 320.0, 240.0}));
    ASSERT_FALSE(status.ok()) << f;
    EXPECT_NE(status.message().find("camera 7 (PINHOLE 640x480): "), std::string::npos) << status.message();
    EXPECT_NE(status.message().find(std::isnan(f) ? "fx is not finite" : "focal length fx"), std::string::npos)
        << status.message();
  }
  EXPECT_FALSE(CheckCameraIntrinsics(Make(0, {500.0, 1e300, 240.0})).ok());  // principal point
  Camera no_size = Make(0, {500.0, 320.0, 240.0});
  no_size.width = 0;
  EXPECT_NE(CheckCameraIntrinsics(no_size).message().find("image size is zero"), std::string::npos);
}

TEST(CameraChecks, DistortionThatFoldsTheImageOverIsRefused) {
  // SIMPLE_RADIAL r(1 + k r²) turns back at r² = −1/(3k): inside the image (corner r ≈ 0.8) for k = −1.
  const Status fold = CheckCameraIntrinsics(Make(2, {500.0, 320.0, 240.0, -1.0}));
  ASSERT_FALSE(fold.ok());
  EXPECT_NE(fold.message().find("camera 7 (SIMPLE_RADIAL 640x480): the distortion parameters are outside the "
                                "model's valid range"),
            std::string::npos)
      << fold.message();
  // Strong but one to one: accepted.
  EXPECT_TRUE(CheckCameraIntrinsics(Make(2, {500.0, 320.0, 240.0, 0.4})).ok());
  // OPENCV with a k1 that folds, FOV with ω beyond π, fisheye beyond 90° at the corners.
  EXPECT_FALSE(CheckCameraIntrinsics(Make(4, {500.0, 500.0, 320.0, 240.0, -2.0, 0.0, 0.0, 0.0})).ok());
  EXPECT_FALSE(CheckCameraIntrinsics(Make(7, {400.0, 400.0, 320.0, 240.0, 4.0})).ok());
  EXPECT_FALSE(CheckCameraIntrinsics(Make(8, {100.0, 320.0, 240.0, 0.0})).ok());
  EXPECT_FALSE(CheckCameraIntrinsics(Make(2, {500.0, 320.0, 240.0, std::numeric_limits<double>::infinity()})).ok());
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
