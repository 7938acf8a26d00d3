#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::opencv {

// A picture of a model's 3D line map, so that a person can judge it by looking: the 3D segments P1–P2,
// coloured by the number of views that see them (the distinct images of the track: kTrackLength, the
// colour bar titled "views") or by reprojection error (a colour bar says which values), the 3D points as
// small grey dots and the cameras as small pyramids (centre and image rectangle).
//
// Views. kCamera: the model as image `image_id` sees it, through its camera model (segments sampled, so
// that distortion bends them; only what lies in front of the camera), at the camera's size scaled to
// `width`. Another camera is drawn only when all of its pyramid lies beyond the near distance (the
// pyramid's own depth, 4 % of the scene's extent) in front of the viewing camera: one beside or behind
// the viewer would project to lines across the whole picture (RenderStats::cameras_hidden counts them). The
// orthographic views look at the scene from outside along axes taken from the cameras: up = the mean of the cameras' up
// directions (−y of each camera frame), forward = the mean viewing direction made orthogonal to up, right = forward ×
// up (world z, y and x when there are no cameras).
//   kTop    looks down, along −up: right to the right, forward to the top of the picture;
//   kFront  looks along forward, as the cameras do: right to the right, up to the top;
//   kSide   looks along −right (from the right-hand side): forward to the right, up to the top.
// The extent fitted into the picture is that of the middle 98 % of the segment endpoints and camera
// centres per axis (so that a few far outliers do not shrink the rest to a dot), with a 5 % margin;
// farther geometry is clipped. Segments are drawn far to near, so nearer ones stay visible.
enum class RenderView { kTop, kFront, kSide, kCamera };
enum class RenderColour { kTrackLength, kError };

constexpr int kMaxRenderSide = 16384;

struct RenderOptions {
  RenderView view = RenderView::kTop;
  colmap::image_t image_id = 0;  // for kCamera
  RenderColour colour = RenderColour::kTrackLength;
  // Pixels; orthographic pictures are width × height, each side in [64, kMaxRenderSide], and tall
  // enough for the title band (which grows with the width).
  int width = 1600;
  int height = 1200;
  bool points = true;
  bool cameras = true;
};

struct RenderStats {
  int lines = 0;  // segments drawn (at least partly)
  int points = 0;
  int cameras = 0;
  int cameras_hidden = 0;                     // kCamera: cameras too near the viewing camera, or behind it, not drawn
  double colour_min = 0.0, colour_max = 0.0;  // the values at the ends of the colour bar
};

// False with a message for a model with neither lines nor points, an image id that is not in the
// model, non-finite coordinates (named by line or point id), or a size below 64 × 64.
bool RenderLineMap(const colmap::Reconstruction& model, const RenderOptions& options, cv::Mat* bgr, RenderStats* stats,
                   std::string* error);

// "top", "front", "side" or "camera:IMAGE_ID"; "track-length" or "error". False for anything else.
bool ParseRenderView(const std::string& text, RenderOptions* options);
bool ParseRenderColour(const std::string& text, RenderColour* colour);

}  // namespace plucker::opencv
