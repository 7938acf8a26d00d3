#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::opencv {

// Draws one image's view of a model so that a person sees at a glance where the reconstruction and the
// image disagree: observed segments in green, the reprojected 3D lines (their 3D extent P1–P2, sampled
// so lens distortion bends them as it should) in red; observed keypoints of triangulated points as
// green circles and the reprojected points as red crosses. `map` (may be null) takes model pixels back
// to the original image's pixels (see image_maps.h; import-vgg writes one).
struct OverlayStats {
  int segments = 0;
  int lines = 0;
  int points = 0;
};
OverlayStats DrawModelOverlay(const colmap::Reconstruction& model, colmap::image_t image_id,
                              const colmap::ImageMap* map, cv::Mat* bgr);

}  // namespace plucker::opencv
