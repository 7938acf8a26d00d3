#pragma once

// COLMAP's binary layout of a sparse model: cameras.bin, images.bin, points3D.bin, little-endian, as
// COLMAP 3.8 and pycolmap write and read them:
//   cameras.bin:  u64 num_cameras; per camera: u32 camera_id, i32 model_id, u64 width, u64 height,
//                 f64 params[num_params(model_id)]
//   images.bin:   u64 num_images; per image: u32 image_id, f64 qw qx qy qz, f64 tx ty tz (cam_from_world),
//                 u32 camera_id, name bytes + NUL, u64 num_points2D, per keypoint: f64 x, f64 y,
//                 u64 point3D_id (2^64 - 1 = none)
//   points3D.bin: u64 num_points; per point: u64 point3D_id, f64 x y z, u8 r g b, f64 error,
//                 u64 track_length, per element: u32 image_id, u32 point2D_idx
// Counts are checked against the remaining file size before anything is allocated for them; unknown
// model ids, NaN/Inf, duplicate ids and dangling references are errors naming the byte offset. The
// readers add to `reconstruction`: read cameras, then images, then points3D.

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

Status ReadCamerasBinary(const std::string& path, Reconstruction* reconstruction);
Status ReadImagesBinary(const std::string& path, Reconstruction* reconstruction);
Status ReadPoints3DBinary(const std::string& path, Reconstruction* reconstruction);

std::string CamerasBinary(const Reconstruction& reconstruction);
std::string ImagesBinary(const Reconstruction& reconstruction);
std::string Points3DBinary(const Reconstruction& reconstruction);

}  // namespace colmap
}  // namespace plucker
