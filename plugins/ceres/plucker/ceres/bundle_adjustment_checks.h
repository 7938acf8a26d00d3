#pragma once

// What BundleAdjuster::Build checks before it builds anything (see bundle_adjuster.h): every value the
// problem would read is finite — intrinsics, poses (and not a zero quaternion), points, lines (and a
// non-zero direction), and each observation a point or line track uses — every track refers to an
// image, keypoint or segment that exists, every image's camera exists, and every camera is usable
// (a known model with the right number of parameters; colmap::CheckCameraIntrinsics: a non-zero focal
// length, a distortion inside the model's valid range).
//
// Convention: the first problem found is returned, with a message naming the element ("camera 3: ...",
// "image 7 keypoint 12 (point3D 40): ..."); elements are visited by kind (cameras, images, points,
// lines) and id.

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {

Status CheckModelForAdjustment(const colmap::Reconstruction& model);

}  // namespace plucker
