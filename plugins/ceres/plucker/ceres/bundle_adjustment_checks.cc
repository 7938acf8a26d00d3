#include "plucker/ceres/bundle_adjustment_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "plucker/colmap/scene/camera_checks.h"

namespace plucker {
namespace {

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::string Str(const Eigen::Vector2d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ")";
  return out.str();
}

Status CheckCameras(const colmap::Reconstruction& model) {
  for (const auto& [id, camera] : model.cameras) {
    if (!camera.HasValidParams()) {
      return Status::Error("camera " + std::to_string(id) + ": unknown model or wrong number of parameters");
    }
    if (!AllFinite(camera.params)) return Status::Error("camera " + std::to_string(id) + ": non-finite parameter");
    const Status usable = colmap::CheckCameraIntrinsics(camera);
    if (!usable.ok()) return usable;
  }
  return Status::Ok();
}

Status CheckImages(const colmap::Reconstruction& model) {
  for (const auto& [id, image] : model.images) {
    const colmap::Rigid3d& pose = image.cam_from_world;
    if (!pose.rotation.coeffs().allFinite() || !pose.translation.allFinite()) {
      return Status::Error("image " + std::to_string(id) + ": non-finite cam_from_world");
    }
    if (pose.HasZeroRotation()) return Status::Error("image " + std::to_string(id) + ": zero quaternion");
    if (model.cameras.count(image.camera_id) == 0) {
      return Status::Error("image " + std::to_string(id) + ": camera " + std::to_string(image.camera_id) +
                           " does not exist");
    }
  }
  return Status::Ok();
}

Status CheckPoints(const colmap::Reconstruction& model) {
  for (const auto& [id, point] : model.points3D) {
    if (!point.xyz.allFinite()) return Status::Error("point3D " + std::to_string(id) + ": non-finite xyz");
    for (const colmap::TrackElement& element : point.track) {
      const auto image = model.images.find(element.image_id);
      if (image == model.images.end() || element.point2D_idx >= image->second.points2D.size()) {
        return Status::Error("point3D " + std::to_string(id) + ": track refers to a missing image or keypoint");
      }
      const Eigen::Vector2d& xy = image->second.points2D[element.point2D_idx].xy;
      if (!xy.allFinite()) {
        return Status::Error("image " + std::to_string(element.image_id) + " keypoint " +
                             std::to_string(element.point2D_idx) + " (point3D " + std::to_string(id) +
                             "): non-finite observation " + Str(xy));
      }
    }
  }
  return Status::Ok();
}

Status CheckLines(const colmap::Reconstruction& model) {
  for (const auto& [id, line] : model.lines3D) {
    if (!line.line.coords().allFinite() || !(line.line.direction().norm() > 0.0)) {
      return Status::Error("line3D " + std::to_string(id) + ": non-finite Plücker coordinates or zero direction");
    }
    for (const colmap::LineTrackElement& element : line.track) {
      const auto segment = model.segments2D.find({element.image_id, element.segment_id});
      if (segment == model.segments2D.end() || model.images.count(element.image_id) == 0) {
        return Status::Error("line3D " + std::to_string(id) + ": track refers to a missing image or segment");
      }
      if (!segment->second.p1.allFinite() || !segment->second.p2.allFinite()) {
        return Status::Error("image " + std::to_string(element.image_id) + " segment " +
                             std::to_string(element.segment_id) + " (line3D " + std::to_string(id) +
                             "): non-finite endpoint");
      }
    }
  }
  return Status::Ok();
}

}  // namespace

Status CheckModelForAdjustment(const colmap::Reconstruction& model) {
  if (Status status = CheckCameras(model); !status.ok()) return status;
  if (Status status = CheckImages(model); !status.ok()) return status;
  if (Status status = CheckPoints(model); !status.ok()) return status;
  return CheckLines(model);
}

}  // namespace plucker
