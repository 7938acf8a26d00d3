#pragma once

#include <vector>

#include "plucker/matching/line_matching_options.h"
#include "plucker/matching/matching_view.h"

namespace plucker {
namespace matching {

// How exact the model's cameras are, and the gates of line matching that follow from it. The pixel gates
// of LineMatchingOptions were tuned on cameras that fit their 3D points to ~0.3 px (VGG's house, and
// COLMAP's model of it); on a model whose cameras fit worse, a true match misses by more, and fixed
// gates would refuse it. So every gate that measures a 3D line against a 2D segment (support_distance_px,
// max_track_reprojection_px, purity_outlier_px, purity_separation_px) is multiplied by
//   scale = max(1, e / reference_point_error_px),
// e the median over the images of MatchingView::point_error_px (the median reprojection error of the
// points each image sees). Gates never narrow below the defaults: the detections' own noise sets that
// floor, whatever the cameras. Gates on one image's segments (collinear_distance_px) are not scaled.
struct ModelAccuracy {
  double point_error_px = -1.0;  // e; −1 when no image sees 10 points (then scale = 1)
  double gate_scale = 1.0;
};

ModelAccuracy MeasureModelAccuracy(const std::vector<MatchingView>& views, const LineMatchingOptions& options);

// `options` with the gates above multiplied by `scale`.
LineMatchingOptions ScaleGates(const LineMatchingOptions& options, double scale);

}  // namespace matching
}  // namespace plucker
