#pragma once

// COLMAP's text layout of a sparse model: cameras.txt, images.txt, points3D.txt, as COLMAP 3.8 and
// pycolmap write and read them.
//  - '#' starts a comment line; blank lines are skipped (except that the keypoint line of an image,
//    which may be empty, always follows the image's line; missing at the end of the file it means
//    "no keypoints", as in COLMAP).
//  - Fields are separated by whitespace; numbers are written with 17 significant digits
//    (bit-exact round trip); NaN and Inf are rejected on reading.
//  - images.txt has two lines per image: IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, then
//    POINTS2D[] as (X, Y, POINT3D_ID) with -1 for "no 3D point". The pose is cam_from_world (see
//    image.h); names cannot contain whitespace.
//  - Pixel origin at the upper-left image corner (first pixel centre at (0.5, 0.5)).
//
// The readers add to `reconstruction` and check references as they go, so read cameras, then images,
// then points3D. Every error names the file and line.

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

Status ReadCamerasText(const std::string& path, Reconstruction* reconstruction);
Status ReadImagesText(const std::string& path, Reconstruction* reconstruction);
// Also checks that every keypoint naming a 3D point is in that point's track.
Status ReadPoints3DText(const std::string& path, Reconstruction* reconstruction);

// The files' contents (the model is assumed valid, see ValidateReconstruction).
std::string CamerasText(const Reconstruction& reconstruction);
std::string ImagesText(const Reconstruction& reconstruction);
std::string Points3DText(const Reconstruction& reconstruction);

}  // namespace colmap
}  // namespace plucker
