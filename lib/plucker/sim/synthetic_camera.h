#pragma once

#include <Eigen/Core>

#include "plucker/types.h"

namespace plucker {

// A pinhole camera at `center` looking at `target`, image `width`×`height` pixels with the principal
// point at the image centre and square pixels of focal length `focal` (pixels). Pose convention:
// x_cam = R·(X − center), P = K·[R | −R·center]; camera +z looks at the target, +y points down the
// image, as in COLMAP. `up_hint` fixes the roll (the image's up direction, approximately).
Matrix34d LookAtCamera(const Eigen::Vector3d& center, const Eigen::Vector3d& target, double focal, double width,
                       double height, const Eigen::Vector3d& up_hint = Eigen::Vector3d::UnitZ());

}  // namespace plucker
