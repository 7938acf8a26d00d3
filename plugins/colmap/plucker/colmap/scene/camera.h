#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "plucker/colmap/sensor/camera_models.h"

namespace plucker {
namespace colmap {

using camera_t = uint32_t;  // COLMAP's camera id type (uint32 in cameras.bin)

// A camera's intrinsics, as in COLMAP's cameras.txt/.bin. Pixel origin at the upper-left corner of the
// image (first pixel centre at (0.5, 0.5)); see camera_models.h for the models and their parameters.
struct Camera {
  camera_t camera_id = 0;
  int model_id = kInvalidCameraModelId;
  uint64_t width = 0;
  uint64_t height = 0;
  std::vector<double> params;  // in the order of CameraModelParamsInfo(model_id)

  std::string ModelName() const { return CameraModelIdToName(model_id); }
  bool HasValidParams() const {
    return CameraModelExists(model_id) && static_cast<int>(params.size()) == CameraModelNumParams(model_id);
  }
  // Requires HasValidParams().
  Eigen::Vector2d ImgFromCam(const Eigen::Vector3d& point_in_cam) const {
    return CameraModelImgFromCam(model_id, params, point_in_cam);
  }
  Eigen::Vector3d CamFromImg(const Eigen::Vector2d& image_point) const {
    return CameraModelCamFromImg(model_id, params, image_point);
  }
  // The pinhole part K = [fx 0 cx; 0 fy cy; 0 0 1] of the model (fx = fy = f for one-focal models):
  // the "pinhole image" in which plucker measures line residuals of distorted cameras. Requires
  // HasValidParams().
  Eigen::Matrix3d CalibrationMatrix() const {
    const int num_focal = CameraModelNumFocalParams(model_id);
    const double fx = params[0];
    const double fy = params[num_focal - 1];
    Eigen::Matrix3d K;
    K << fx, 0.0, params[num_focal], 0.0, fy, params[num_focal + 1], 0.0, 0.0, 1.0;
    return K;
  }

  bool operator==(const Camera& other) const {
    return camera_id == other.camera_id && model_id == other.model_id && width == other.width &&
           height == other.height && params == other.params;
  }
};

}  // namespace colmap
}  // namespace plucker
