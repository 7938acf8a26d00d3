#pragma once

// Checks that a camera's intrinsics describe a usable camera, before anything computes with them: a focal
// length of 0 or 1e300, or a distortion that folds the image over, otherwise surfaces as NaN/Inf in an
// evaluation or as "Residual and Jacobian evaluation failed" after thousands of lines of solver log.

#include "plucker/base/status.h"
#include "plucker/colmap/scene/camera.h"

namespace plucker {
namespace colmap {

// The focal length and principal point, relative to the image's larger side s = max(width, height):
// focal lengths in (kMinFocalRatio·s, kMaxFocalRatio·s) — fields of view from ~1e-4° to just under 180° —
// and a principal point within kMaxPrincipalRatio·s of the image.
constexpr double kMinFocalRatio = 1e-6;
constexpr double kMaxFocalRatio = 1e6;
constexpr double kMaxPrincipalRatio = 1e3;

// OK, or an error naming the camera ("camera 3 (OPENCV 640x480): ...") when: the model is unknown or has
// the wrong number of parameters; the image size is zero; a parameter is not finite; a focal length or the
// principal point is out of the range above; or the distortion is outside the model's valid range —
// the model must map the image one to one: at the image's corners and edge midpoints the undistortion
// must invert the projection (to 1e-3 px), and along the ray from the principal point to each of them
// the projection must move steadily outwards (it does not fold back inside the image).
Status CheckCameraIntrinsics(const Camera& camera);

}  // namespace colmap
}  // namespace plucker
