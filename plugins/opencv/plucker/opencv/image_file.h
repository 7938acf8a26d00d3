#pragma once

// Reading one image file of a model: the one way every command (detect-lines, map-lines, run --images,
// overlay) decodes images, so that they skip and name the same images for the same reasons and none of
// them can abort or hang on one. In order, without decoding anything until the last step:
//   1. the path must be a regular file (a directory, FIFO — which would block a reader —, device,
//      socket, dangling symlink or symlink loop is named for what it is);
//   2. it is read whole (at most `max_file_bytes`) and its header parsed (image_header.h): the size it
//      claims must fit `max_pixels` and, when given, the camera's width × height; a file cut short
//      (truncated JPEG or PNG) is refused rather than decoded into grey;
//   3. OpenCV decodes it (any format it reads; 8-bit grey or BGR, EXIF orientation ignored as COLMAP
//      ignores it) with every OpenCV exception and allocation failure caught, and the decoded size is
//      checked against the camera again (formats whose header is not parsed are checked only here).
// The message of a refusal says what is wrong, without the path: the caller names the path and image.

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/camera.h"

namespace plucker::opencv {

struct ImageReadOptions {
  bool colour = false;  // BGR; grey otherwise
  // The camera's size, when the image must have it (0: any size).
  uint64_t expected_width = 0;
  uint64_t expected_height = 0;
  std::string camera;  // "camera 3": how the message names whose size it is
  // Larger images are refused before decoding: 2^28 pixels (16384 × 16384) is 256 MiB in grey.
  uint64_t max_pixels = uint64_t{1} << 28;
  uint64_t max_file_bytes = uint64_t{1} << 31;
};

// The options for an image of `camera`: its width × height expected, the message naming it.
ImageReadOptions CameraImageReadOptions(const colmap::Camera& camera);

Status ReadImageFile(const std::string& path, const ImageReadOptions& options, cv::Mat* image);

// ReadImageFile in two halves, for a client that ships images to workers without a shared file system:
// ReadImageFileBytes is step 1 and the reading of step 2 (the file's bytes, not decoded), where the file
// is; DecodeImageFileBytes the rest (header, decoding, sizes), where the bytes arrive. ReadImageFile is
// the two calls, so that a shipped image is refused or decoded exactly as a read one.
Status ReadImageFileBytes(const std::string& path, const ImageReadOptions& options, std::string* bytes);
Status DecodeImageFileBytes(const std::string& bytes, const ImageReadOptions& options, cv::Mat* image);

}  // namespace plucker::opencv
