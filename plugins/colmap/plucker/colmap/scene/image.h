#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "plucker/colmap/scene/camera.h"

namespace plucker {
namespace colmap {

using image_t = uint32_t;    // COLMAP's image id type (uint32 in images.bin)
using point3D_t = uint64_t;  // COLMAP's 3D point id type (uint64 in images.bin / points3D.bin)
using point2D_t = uint32_t;  // index of a keypoint within its image

// "No 3D point": 2^64 - 1 in binary files, -1 in text files (COLMAP's kInvalidPoint3DId).
constexpr point3D_t kInvalidPoint3DId = std::numeric_limits<point3D_t>::max();

// A rigid transform. Named by its frames, COLMAP's way: `cam_from_world` maps world coordinates into the
// camera frame, X_cam = R · X_world + t, with R the rotation of the unit quaternion `rotation`.
struct Rigid3d {
  // Stored as read (not re-normalised) so that files round-trip bit-exactly; written in COLMAP's
  // order QW, QX, QY, QZ. Eigen::Quaterniond(w, x, y, z) takes the same order.
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  // `rotation` at unit norm, normalised safely: divided by its largest coefficient first, so that a
  // quaternion whose norm overflows (1e300 1e300 0 0) or underflows (1e-300 ...) still gives its
  // rotation instead of the identity. The identity for an all-zero quaternion, which the readers and
  // ValidateReconstruction refuse (HasZeroRotation).
  Eigen::Quaterniond UnitRotation() const {
    // The plain normalisation where |q|² is a normal, finite number (every realistic quaternion: the
    // result is bit-identical to Eigen's); the scaled one only where it would overflow or underflow.
    const double squared = rotation.squaredNorm();
    if (squared >= 1e-290 && squared <= 1e290) return rotation.normalized();
    const double largest = rotation.coeffs().cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(rotation.coeffs() / largest).normalized();
  }
  bool HasZeroRotation() const { return rotation.coeffs().cwiseAbs().maxCoeff() == 0.0; }
  Eigen::Matrix3d RotationMatrix() const { return UnitRotation().toRotationMatrix(); }
  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const { return RotationMatrix() * x + translation; }
  bool operator==(const Rigid3d& other) const {
    return rotation.coeffs() == other.rotation.coeffs() && translation == other.translation;
  }
};

struct Point2D {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // pixels, origin at the image's upper-left corner
  point3D_t point3D_id = kInvalidPoint3DId;

  bool HasPoint3D() const { return point3D_id != kInvalidPoint3DId; }
  bool operator==(const Point2D& other) const { return xy == other.xy && point3D_id == other.point3D_id; }
};

// A registered image, as in COLMAP's images.txt/.bin. A name with whitespace can be read from images.bin
// and written back as binary, but not as text (the text layout separates fields by spaces).
struct Image {
  image_t image_id = 0;
  std::string name;
  camera_t camera_id = 0;
  Rigid3d cam_from_world;
  std::vector<Point2D> points2D;

  // The camera centre in world coordinates, −Rᵀt.
  Eigen::Vector3d ProjectionCenter() const {
    return -(cam_from_world.RotationMatrix().transpose() * cam_from_world.translation);
  }
  bool operator==(const Image& other) const {
    return image_id == other.image_id && name == other.name && camera_id == other.camera_id &&
           cam_from_world == other.cam_from_world && points2D == other.points2D;
  }
};

}  // namespace colmap
}  // namespace plucker
