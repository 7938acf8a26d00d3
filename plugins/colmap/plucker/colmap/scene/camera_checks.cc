#include "plucker/colmap/scene/camera_checks.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace plucker {
namespace colmap {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

std::string Pixel(const Eigen::Vector2d& p) { return "(" + Number(p.x()) + ", " + Number(p.y()) + ")"; }

// The names of the parameters, from the model's info string ("fx, fy, cx, cy, k1, ...").
std::string ParamName(int model_id, size_t index) {
  const std::string info = CameraModelParamsInfo(model_id);
  size_t start = 0;
  for (size_t i = 0; i < index; ++i) {
    start = info.find(',', start);
    if (start == std::string::npos) return "parameter " + std::to_string(index + 1);
    start += 2;
  }
  return info.substr(start, info.find(',', start) - start);
}

}  // namespace

Status CheckCameraIntrinsics(const Camera& camera) {
  const std::string name = "camera " + std::to_string(camera.camera_id) + " (" + camera.ModelName() + " " +
                           std::to_string(camera.width) + "x" + std::to_string(camera.height) + ")";
  if (!camera.HasValidParams()) {
    return Status::Error("camera " + std::to_string(camera.camera_id) +
                         ": unknown camera model or wrong number of parameters");
  }
  if (camera.width == 0 || camera.height == 0) return Status::Error(name + ": the image size is zero");
  for (size_t i = 0; i < camera.params.size(); ++i) {
    if (!std::isfinite(camera.params[i])) {
      return Status::Error(name + ": " + ParamName(camera.model_id, i) + " is not finite");
    }
  }
  const double side = static_cast<double>(std::max(camera.width, camera.height));
  const int num_focal = CameraModelNumFocalParams(camera.model_id);
  for (int i = 0; i < num_focal; ++i) {
    const double f = camera.params[i];
    if (!(f > kMinFocalRatio * side && f < kMaxFocalRatio * side)) {
      return Status::Error(name + ": focal length " + ParamName(camera.model_id, i) + " = " + Number(f) +
                           " px is not a usable focal length (it must be positive and between " +
                           Number(kMinFocalRatio * side) + " and " + Number(kMaxFocalRatio * side) +
                           " px for this image size)");
    }
  }
  const Eigen::Vector2d principal(camera.params[num_focal], camera.params[num_focal + 1]);
  const Eigen::Vector2d size(static_cast<double>(camera.width), static_cast<double>(camera.height));
  if (!((principal - 0.5 * size).cwiseAbs().maxCoeff() < kMaxPrincipalRatio * side)) {
    return Status::Error(name + ": principal point " + Pixel(principal) + " is implausibly far from the image");
  }
  // The distortion: one to one over the image. Corners and edge midpoints, then samples along the ray
  // from the principal point to each of them (in the normalised plane).
  const Eigen::Vector2d targets[8] = {{0, 0},
                                      {size.x(), 0},
                                      {0, size.y()},
                                      size,
                                      {0.5 * size.x(), 0},
                                      {0.5 * size.x(), size.y()},
                                      {0, 0.5 * size.y()},
                                      {size.x(), 0.5 * size.y()}};
  const std::string distortion = "the distortion parameters are outside the model's valid range";
  for (const Eigen::Vector2d& target : targets) {
    const Eigen::Vector3d ray = camera.CamFromImg(target);
    const Eigen::Vector2d back = ray.allFinite() ? camera.ImgFromCam(ray) : Eigen::Vector2d::Constant(NAN);
    if (!back.allFinite() || (back - target).norm() > 1e-3) {
      return Status::Error(name + ": " + distortion + ": the undistortion of pixel " + Pixel(target) +
                           " does not invert the projection (the model does not map the image one to one)");
    }
    const Eigen::Vector2d outward = target - principal;
    if (!(outward.norm() > 1e-9 * side)) continue;  // the principal point itself
    double previous = 0.0;
    Eigen::Vector2d last = camera.ImgFromCam(Eigen::Vector3d(0.0, 0.0, 1.0));
    constexpr int kSamples = 32;
    for (int k = 1; k <= kSamples; ++k) {
      const double t = static_cast<double>(k) / kSamples;
      const Eigen::Vector2d pixel = camera.ImgFromCam(Eigen::Vector3d(t * ray.x(), t * ray.y(), 1.0));
      const double along = (pixel - last).dot(outward);
      if (!pixel.allFinite() || !(along > 0.0) || !((pixel - principal).norm() > previous)) {
        return Status::Error(name + ": " + distortion +
                             ": the projection folds back inside the image on the way "
                             "from the principal point to pixel " +
                             Pixel(target));
      }
      previous = (pixel - principal).norm();
      last = pixel;
    }
  }
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
