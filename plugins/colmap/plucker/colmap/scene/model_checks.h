#pragma once

// What a model must satisfy before plucker computes with it (triangulate, refine, evaluate): more than a
// file format needs (ValidateReconstruction) — values that arithmetic can use. A focal length of 0, a
// folding distortion, a point at 1e300 read fine but turn into NaN or Inf further on; this refuses them
// up front, naming the element.

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

// Coordinates (translations, 3D points, line endpoints, 2D observations) must be at most this large in
// magnitude: squared distances of larger ones overflow.
constexpr double kMaxModelCoordinate = 1e100;

// ValidateReconstruction, CheckCameraIntrinsics for every camera (camera_checks.h), and every
// coordinate within ±kMaxModelCoordinate. The message names the element ("3D point 7: ...").
Status CheckModelForComputation(const Reconstruction& model);

}  // namespace colmap
}  // namespace plucker
