#pragma once

#include <opencv2/core.hpp>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::opencv {

// One line track drawn over one image, to look at a track that seems wrong (`plucker overlay --track`):
//  - every segment of the image thin and grey, so that the edges the track could have taken are seen;
//  - the track's members in this image in its colour (TrackColor, 3 px), each with its SEGMENT_ID;
//  - the track's 3D line (its lines3D row, when triangulated) reprojected, 1 px in the same colour, in
//    every image in front of which it lies, whether or not the image holds a member: where it runs
//    beside a member, or along a segment that is not one, the track and the image disagree.
// `map` (may be null) takes model pixels to the original image's (image_maps.h).
struct TrackOverlayStats {
  int segments = 0;  // of the image
  int members = 0;   // of the track, in the image
  bool line_drawn = false;
};
TrackOverlayStats DrawTrackOverlay(const colmap::Reconstruction& model, colmap::line3D_t line3D_id,
                                   colmap::image_t image_id, const colmap::ImageMap* map, cv::Mat* bgr);

}  // namespace plucker::opencv
