#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "plucker/colmap/scene/image.h"

namespace plucker {
namespace colmap {

// One observation of a 3D point: keypoint `point2D_idx` of image `image_id`.
struct TrackElement {
  image_t image_id = 0;
  point2D_t point2D_idx = 0;
  bool operator==(const TrackElement& other) const {
    return image_id == other.image_id && point2D_idx == other.point2D_idx;
  }
};

// A triangulated point, as in COLMAP's points3D.txt/.bin (world frame).
struct Point3D {
  point3D_t point3D_id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Matrix<uint8_t, 3, 1> rgb = Eigen::Matrix<uint8_t, 3, 1>::Zero();
  double error = -1.0;  // mean reprojection error in pixels; COLMAP uses -1 for "not computed"
  std::vector<TrackElement> track;

  bool operator==(const Point3D& other) const {
    return point3D_id == other.point3D_id && xyz == other.xyz && rgb == other.rgb && error == other.error &&
           track == other.track;
  }
};

}  // namespace colmap
}  // namespace plucker
