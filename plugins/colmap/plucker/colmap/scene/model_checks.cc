#include "plucker/colmap/scene/model_checks.h"

#include <cstdio>
#include <string>

#include "plucker/colmap/scene/camera_checks.h"

namespace plucker {
namespace colmap {
namespace {

template <typename Vector>
bool InRange(const Vector& v) {
  return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxModelCoordinate;
}

std::string OutOfRange(const std::string& what, double largest) {
  char value[32];
  std::snprintf(value, sizeof(value), "%.3g", largest);
  return what + ": a coordinate of magnitude " + value + " is out of range (at most 1e100: squared distances of " +
         "larger values overflow)";
}

}  // namespace

Status CheckModelForComputation(const Reconstruction& model) {
  Status status = ValidateReconstruction(model);
  if (!status.ok()) return status;
  for (const auto& [id, camera] : model.cameras) {
    status = CheckCameraIntrinsics(camera);
    if (!status.ok()) return status;
  }
  for (const auto& [id, image] : model.images) {
    const std::string name = "image " + std::to_string(id);
    if (!InRange(image.cam_from_world.translation)) {
      return Status::Error(OutOfRange(name + " translation", image.cam_from_world.translation.cwiseAbs().maxCoeff()));
    }
    for (size_t k = 0; k < image.points2D.size(); ++k) {
      if (!InRange(image.points2D[k].xy)) {
        return Status::Error(
            OutOfRange(name + ", point2D " + std::to_string(k), image.points2D[k].xy.cwiseAbs().maxCoeff()));
      }
    }
  }
  for (const auto& [id, point] : model.points3D) {
    if (!InRange(point.xyz))
      return Status::Error(OutOfRange("3D point " + std::to_string(id), point.xyz.cwiseAbs().maxCoeff()));
  }
  for (const auto& [key, segment] : model.segments2D) {
    if (!InRange(segment.p1) || !InRange(segment.p2)) {
      return Status::Error(OutOfRange("segment (" + std::to_string(key.first) + ", " + std::to_string(key.second) + ")",
                                      std::max(segment.p1.cwiseAbs().maxCoeff(), segment.p2.cwiseAbs().maxCoeff())));
    }
    for (const Eigen::Vector2d& sample : segment.samples) {
      if (!InRange(sample)) {
        return Status::Error(
            OutOfRange("segment (" + std::to_string(key.first) + ", " + std::to_string(key.second) + ") edge sample",
                       sample.cwiseAbs().maxCoeff()));
      }
    }
  }
  for (const auto& [id, line] : model.lines3D) {
    if (!InRange(line.p1) || !InRange(line.p2)) {
      return Status::Error(OutOfRange("3D line " + std::to_string(id) + " endpoints",
                                      std::max(line.p1.cwiseAbs().maxCoeff(), line.p2.cwiseAbs().maxCoeff())));
    }
  }
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
