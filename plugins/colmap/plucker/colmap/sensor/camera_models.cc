#include "plucker/colmap/sensor/camera_models.h"

#include <cassert>

namespace plucker {
namespace colmap {

bool CameraModelExists(int model_id) {
#define PLUCKER_CASE(Model) \
  if (model_id == Model::kModelId) return true;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return false;
}

int CameraModelNameToId(const std::string& name) {
#define PLUCKER_CASE(Model) \
  if (name == Model::kModelName) return Model::kModelId;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return kInvalidCameraModelId;
}

std::string CameraModelIdToName(int model_id) {
#define PLUCKER_CASE(Model) \
  if (model_id == Model::kModelId) return Model::kModelName;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return "";
}

int CameraModelNumParams(int model_id) {
#define PLUCKER_CASE(Model) \
  if (model_id == Model::kModelId) return Model::kNumParams;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return 0;
}

int CameraModelNumFocalParams(int model_id) {
#define PLUCKER_CASE(Model) \
  if (model_id == Model::kModelId) return Model::kNumFocal;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return 0;
}

std::string CameraModelParamsInfo(int model_id) {
#define PLUCKER_CASE(Model) \
  if (model_id == Model::kModelId) return Model::kParamsInfo;
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return "";
}

std::vector<int> CameraModelIds() {
  std::vector<int> ids;
#define PLUCKER_CASE(Model) ids.push_back(Model::kModelId);
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return ids;
}

Eigen::Vector2d CameraModelImgFromCam(int model_id, const std::vector<double>& params,
                                      const Eigen::Vector3d& point_in_cam) {
  assert(static_cast<int>(params.size()) == CameraModelNumParams(model_id));
  Eigen::Vector2d xy = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
#define PLUCKER_CASE(Model)                                                                                   \
  if (model_id == Model::kModelId) {                                                                          \
    Model::ImgFromCam(params.data(), point_in_cam.x(), point_in_cam.y(), point_in_cam.z(), &xy.x(), &xy.y()); \
    return xy;                                                                                                \
  }
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return xy;
}

Eigen::Vector3d CameraModelCamFromImg(int model_id, const std::vector<double>& params,
                                      const Eigen::Vector2d& image_point) {
  assert(static_cast<int>(params.size()) == CameraModelNumParams(model_id));
  Eigen::Vector3d uvw = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
#define PLUCKER_CASE(Model)                                                                           \
  if (model_id == Model::kModelId) {                                                                  \
    Model::CamFromImg(params.data(), image_point.x(), image_point.y(), &uvw.x(), &uvw.y(), &uvw.z()); \
    return uvw;                                                                                       \
  }
  PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_CASE)
#undef PLUCKER_CASE
  return uvw;
}

}  // namespace colmap
}  // namespace plucker
