#include "plucker/colmap/sensor/camera_models.h"

#include <gtest/gtest.h>
#if __has_include(<ceres/jet.h>)
#include <ceres/jet.h>  // header only: the Jet test needs no Ceres library
#define PLUCKER_HAVE_CERES_JET 1
#endif

#include <cmath>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ExampleParams;

TEST(CameraModels, IdsNamesAndParamCountsAreCOLMAPs) {
  const std::vector<std::pair<std::string, int>> expected = {{"SIMPLE_PINHOLE", 3},
                                                             {"PINHOLE", 4},
                                                             {"SIMPLE_RADIAL", 4},
                                                             {"RADIAL", 5},
                                                             {"OPENCV", 8},
                                                             {"OPENCV_FISHEYE", 8},
                                                             {"FULL_OPENCV", 12},
                                                             {"FOV", 5},
                                                             {"SIMPLE_RADIAL_FISHEYE", 4},
                                                             {"RADIAL_FISHEYE", 5},
                                                             {"THIN_PRISM_FISHEYE", 12}};
  ASSERT_EQ(CameraModelIds().size(), expected.size());
  for (int id = 0; id < static_cast<int>(expected.size()); ++id) {
    EXPECT_EQ(CameraModelIds()[id], id);
    EXPECT_EQ(CameraModelIdToName(id), expected[id].first);
    EXPECT_EQ(CameraModelNameToId(expected[id].first), id);
    EXPECT_EQ(CameraModelNumParams(id), expected[id].second);
    // The params info lists one name per parameter.
    const std::string info = CameraModelParamsInfo(id);
    EXPECT_EQ(static_cast<int>(std::count(info.begin(), info.end(), ',')) + 1, expected[id].second) << info;
  }
  EXPECT_EQ(CameraModelParamsInfo(6), "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, k5, k6");
  EXPECT_EQ(CameraModelParamsInfo(10), "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, sx1, sy1");
}

TEST(CameraModels, UnknownModelsAreRejected) {
  EXPECT_FALSE(CameraModelExists(-1));
  EXPECT_FALSE(CameraModelExists(11));  // COLMAP 4's RAD_TAN_THIN_PRISM_FISHEYE is not a 3.8 model
  EXPECT_EQ(CameraModelNameToId("pinhole"), kInvalidCameraModelId);
  EXPECT_EQ(CameraModelNameToId("SIMPLE_DIVISION"), kInvalidCameraModelId);
  EXPECT_EQ(CameraModelIdToName(42), "");
  EXPECT_EQ(CameraModelNumParams(42), 0);
}

// The formulas written out directly (COLMAP's documentation / OpenCV's), not through the model structs.
TEST(CameraModels, ProjectionMatchesFormulasWrittenOut) {
  const Eigen::Vector3d point(0.31, -0.22, 1.7);
  const double x = point.x() / point.z();
  const double y = point.y() / point.z();
  const double r2 = x * x + y * y;
  const double r = std::sqrt(r2);
  const double theta = std::atan(r);
  {  // SIMPLE_RADIAL
    const std::vector<double> p = ExampleParams(2);
    const double s = 1.0 + p[3] * r2;
    const Eigen::Vector2d expected(p[0] * s * x + p[1], p[0] * s * y + p[2]);
    EXPECT_LT((CameraModelImgFromCam(2, p, point) - expected).norm(), 1e-10);
  }
  {  // OPENCV
    const std::vector<double> p = ExampleParams(4);
    const double radial = 1.0 + p[4] * r2 + p[5] * r2 * r2;
    const double xd = x * radial + 2.0 * p[6] * x * y + p[7] * (r2 + 2.0 * x * x);
    const double yd = y * radial + p[6] * (r2 + 2.0 * y * y) + 2.0 * p[7] * x * y;
    const Eigen::Vector2d expected(p[0] * xd + p[2], p[1] * yd + p[3]);
    EXPECT_LT((CameraModelImgFromCam(4, p, point) - expected).norm(), 1e-10);
  }
  {  // FULL_OPENCV
    const std::vector<double> p = ExampleParams(6);
    const double radial = (1.0 + p[4] * r2 + p[5] * r2 * r2 + p[8] * r2 * r2 * r2) /
                          (1.0 + p[9] * r2 + p[10] * r2 * r2 + p[11] * r2 * r2 * r2);
    const double xd = x * radial + 2.0 * p[6] * x * y + p[7] * (r2 + 2.0 * x * x);
    const double yd = y * radial + p[6] * (r2 + 2.0 * y * y) + 2.0 * p[7] * x * y;
    const Eigen::Vector2d expected(p[0] * xd + p[2], p[1] * yd + p[3]);
    EXPECT_LT((CameraModelImgFromCam(6, p, point) - expected).norm(), 1e-10);
  }
  {  // OPENCV_FISHEYE
    const std::vector<double> p = ExampleParams(5);
    const double t2 = theta * theta;
    const double theta_d = theta * (1 + p[4] * t2 + p[5] * t2 * t2 + p[6] * t2 * t2 * t2 + p[7] * t2 * t2 * t2 * t2);
    const Eigen::Vector2d expected(p[0] * theta_d / r * x + p[2], p[1] * theta_d / r * y + p[3]);
    EXPECT_LT((CameraModelImgFromCam(5, p, point) - expected).norm(), 1e-10);
  }
  {  // FOV
    const std::vector<double> p = ExampleParams(7);
    const double rd = std::atan(2.0 * r * std::tan(p[4] / 2.0)) / p[4];
    const Eigen::Vector2d expected(p[0] * rd / r * x + p[2], p[1] * rd / r * y + p[3]);
    EXPECT_LT((CameraModelImgFromCam(7, p, point) - expected).norm(), 1e-10);
  }
  {  // THIN_PRISM_FISHEYE: OpenCV-style distortion of the angle-scaled point plus thin prism terms.
    const std::vector<double> p = ExampleParams(10);
    const double xt = theta * x / r;
    const double yt = theta * y / r;
    const double t2 = xt * xt + yt * yt;
    const double radial = 1 + p[4] * t2 + p[5] * t2 * t2 + p[8] * t2 * t2 * t2 + p[9] * t2 * t2 * t2 * t2;
    const double xd = xt * radial + 2 * p[6] * xt * yt + p[7] * (t2 + 2 * xt * xt) + p[10] * t2;
    const double yd = yt * radial + 2 * p[7] * xt * yt + p[6] * (t2 + 2 * yt * yt) + p[11] * t2;
    const Eigen::Vector2d expected(p[0] * xd + p[2], p[1] * yd + p[3]);
    EXPECT_LT((CameraModelImgFromCam(10, p, point) - expected).norm(), 1e-10);
  }
  {  // Points are projected along rays: scaling the point does not move its image.
    for (int id : CameraModelIds()) {
      const std::vector<double> p = ExampleParams(id);
      EXPECT_LT((CameraModelImgFromCam(id, p, point) - CameraModelImgFromCam(id, p, 3.5 * point)).norm(), 1e-10)
          << CameraModelIdToName(id);
    }
  }
}

// CamFromImg inverts ImgFromCam: every pixel of a grid over the image comes back to within 1e-9 px.
TEST(CameraModels, UnprojectThenProjectRoundTripsOverTheImage) {
  for (int id : CameraModelIds()) {
    const std::vector<double> params = ExampleParams(id);
    double max_error = 0.0;
    for (double y = 0.5; y < 480.0; y += 9.5) {
      for (double x = 0.5; x < 640.0; x += 9.5) {
        const Eigen::Vector2d pixel(x, y);
        const Eigen::Vector3d ray = CameraModelCamFromImg(id, params, pixel);
        ASSERT_EQ(ray.z(), 1.0);
        max_error = std::max(max_error, (CameraModelImgFromCam(id, params, ray) - pixel).norm());
      }
    }
    // FOV's series near the principal point (|p|² < 1e-4, i.e. within ~4 px here) are COLMAP's and
    // not exact inverses; elsewhere it is as exact as the others (checked below).
    EXPECT_LT(max_error, 1e-9) << CameraModelIdToName(id);
  }
}

// Where COLMAP's FOV formulas switch to series (near the principal point; tiny omega), CamFromImg
// still inverts ImgFromCam; elsewhere the refinement leaves COLMAP's closed form unchanged.
TEST(CameraModels, FovUnprojectionInvertsCOLMAPsProjectionEverywhere) {
  for (double omega : {0.8, 0.005}) {
    std::vector<double> params = ExampleParams(7);
    params[4] = omega;
    double max_error = 0.0;
    for (double dx = -3.9; dx <= 3.9; dx += 0.3) {
      for (double dy = -3.9; dy <= 3.9; dy += 0.3) {
        const Eigen::Vector2d pixel(params[2] + dx, params[3] + dy);
        const Eigen::Vector3d ray = CameraModelCamFromImg(7, params, pixel);
        max_error = std::max(max_error, (CameraModelImgFromCam(7, params, ray) - pixel).norm());
      }
    }
    EXPECT_LT(max_error, 1e-9) << "omega " << omega;
  }
  const std::vector<double> params = ExampleParams(7);
  for (double x : {50.5, 200.25, 600.75}) {
    const Eigen::Vector2d pixel(x, 100.5);
    double ud, vd, u, v;
    ud = (pixel.x() - params[2]) / params[0];
    vd = (pixel.y() - params[3]) / params[1];
    FOVCameraModel::Undistortion(params.data() + 4, ud, vd, &u, &v);
    EXPECT_LT((CameraModelCamFromImg(7, params, pixel).head<2>() - Eigen::Vector2d(u, v)).norm(), 1e-13);
  }
}

#ifdef PLUCKER_HAVE_CERES_JET
// ImgFromCam is templated on the scalar: with ceres::Jet its derivative matches central differences.
TEST(CameraModels, ImgFromCamWorksWithJets) {
  using Jet = ceres::Jet<double, 3>;
  const Eigen::Vector3d point(0.31, -0.22, 1.7);
  for (int id : {2, 5, 7, 10}) {
    const std::vector<double> params = ExampleParams(id);
    std::vector<Jet> jet_params(params.begin(), params.end());
    const Jet u(point.x(), 0), v(point.y(), 1), w(point.z(), 2);
    Jet x, y;
    switch (id) {
      case 2: SimpleRadialCameraModel::ImgFromCam(jet_params.data(), u, v, w, &x, &y); break;
      case 5: OpenCVFisheyeCameraModel::ImgFromCam(jet_params.data(), u, v, w, &x, &y); break;
      case 7: FOVCameraModel::ImgFromCam(jet_params.data(), u, v, w, &x, &y); break;
      default: ThinPrismFisheyeCameraModel::ImgFromCam(jet_params.data(), u, v, w, &x, &y); break;
    }
    EXPECT_NEAR(x.a, CameraModelImgFromCam(id, params, point).x(), 1e-12);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      Eigen::Vector3d forward = point, backward = point;
      forward(k) += h;
      backward(k) -= h;
      const Eigen::Vector2d numeric =
          (CameraModelImgFromCam(id, params, forward) - CameraModelImgFromCam(id, params, backward)) / (2 * h);
      EXPECT_NEAR(x.v[k], numeric.x(), 1e-5) << CameraModelIdToName(id);
      EXPECT_NEAR(y.v[k], numeric.y(), 1e-5) << CameraModelIdToName(id);
    }
  }
}
#endif  // PLUCKER_HAVE_CERES_JET

}  // namespace
}  // namespace colmap
}  // namespace plucker
