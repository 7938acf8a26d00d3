#pragma once

// Observations that a refined model's own residuals call outliers, taken out between two passes of the
// bundle adjustment — the rule COLMAP's bundle adjuster applies between its passes, with the threshold
// measured instead of fixed. Without it the user must choose between the plain loss (best when the
// tracks are clean: every observation counts fully) and a robust loss (best when some are wrong, at a
// small cost on clean ones) without knowing which case they are in (issue 18 measured both on real
// scenes: each choice lost by a sixth to a third on one of them).
//
// Per kind (points, lines), after the first pass:
//   σ̂ = 1.4826 · median r, the residuals' robust scale (outliers up to half of the observations do not
//        move it; with Gaussian noise of σ per pixel coordinate it is 1.75 σ for points, whose r is a 2D
//        distance, and 1.56 σ for segments, whose r is the larger of two perpendicular distances),
//   threshold = max(min_threshold_px, sigma_multiple · σ̂),
// where r is a point observation's reprojection distance (pixels of the image, distortion included) and,
// for a segment, the larger of its two endpoints' distances to the projected 3D line (pixels of the
// pinhole image, model_views.h). An observation above the threshold leaves its track (its keypoint or
// segment is kept, unassigned); a point or line left with fewer than two images is removed with its
// remaining observations unassigned. Nothing else changes: positions stay where the pass left them and
// the second pass starts from there.

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace model {

struct ObservationFilterOptions {
  double sigma_multiple = 3.0;
  // Never below this, so that a model fitted to a fraction of a pixel keeps its ordinary observations.
  double min_threshold_px = 1.0;
};

struct ObservationFilterKindReport {
  int observations = 0;  // before filtering
  double sigma_px = 0.0;
  double threshold_px = 0.0;
  int observations_removed = 0;
  int tracks_removed = 0;  // points or lines left with fewer than two images
};

struct ObservationFilterReport {
  ObservationFilterKindReport points;
  ObservationFilterKindReport lines;
};

ObservationFilterReport FilterObservations(const ObservationFilterOptions& options, colmap::Reconstruction* model);

}  // namespace model
}  // namespace plucker
