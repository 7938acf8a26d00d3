#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::opencv {

// Draws one image's view of a model so that a person sees what was matched and where the
// reconstruction and the image disagree:
//  - segments in a line track in the track's colour (2 px, the same colour for a LINE3D_ID in every
//    image, TrackColor) with the LINE3D_ID written beside them, whether or not the track is
//    triangulated yet (match-lines writes tracks without lines3D rows); a label goes at the middle, a
//    quarter or three quarters of its segment, above or below, wherever it overlaps no label written
//    before (longest segments first), and is left out when it fits nowhere;
//  - segments in no track (LINE3D_ID -1) mid grey (2 px) on a dark halo (never a track's colour);
//  - each triangulated line's 3D extent P1–P2 reprojected, 1 px in its track's colour, sampled so
//    that lens distortion bends it as it should;
//  - observed keypoints of triangulated points as green circles, the reprojected points as red crosses.
// `map` (may be null) takes model pixels back to the original image's pixels (image_maps.h; import-vgg
// writes one), so `bgr` is the original image.
struct OverlayStats {
  int segments = 0;
  int tracked_segments = 0;
  int lines = 0;  // reprojected 3D lines
  int points = 0;
  std::vector<cv::Rect> labels;  // where the LINE3D_IDs were written (no two overlap)
  int labels_left_out = 0;       // segments whose label fit nowhere free
};
OverlayStats DrawModelOverlay(const colmap::Reconstruction& model, colmap::image_t image_id,
                              const colmap::ImageMap* map, cv::Mat* bgr);

// The overlay with a legend band below it (the image's pixels unchanged above), saying what each mark
// is: a track's colour and its LINE3D_ID, the reprojected 3D line, the grey of untracked segments, the
// keypoints and the reprojected points. The band's height is returned in `band_height` (may be null).
cv::Mat WithOverlayLegend(const cv::Mat& overlay, int* band_height = nullptr);

// `line`'s 3D extent P1–P2 in `image`, 1 px in `color`, sampled so that lens distortion bends it; the parts
// behind the camera are left out. `map` as for DrawModelOverlay.
void DrawReprojectedLine(const colmap::Line3D& line, const colmap::Image& image, const colmap::Camera& camera,
                         const colmap::ImageMap* map, const cv::Scalar& color, cv::Mat* bgr);

// A bright, saturated BGR colour that depends on the id alone (a hash of it), so that a track has one
// colour in every image and in every run; neighbouring ids get unrelated hues.
cv::Scalar TrackColor(colmap::line3D_t line3D_id);
// The colour of segments in no track.
inline const cv::Scalar kUntrackedColor(150, 150, 150);

}  // namespace plucker::opencv
