#pragma once

#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace model {

struct LineOutlierReport {
  int segments_dropped = 0;  // segments whose error was above the threshold
  int tracks_dropped = 0;    // tracks left with fewer than min_views images (all their segments freed)
  int segments_freed = 0;    // the segments of those tracks
};

// Takes out of every 3D line's track the segments that its line misses: those with an endpoint farther
// than `max_error_px` from the line's projection (pixels of the pinhole image, model_views.h). A track
// left with fewer than `min_views` images is dissolved. Freed segments get LINE3D_ID −1. lines3D is
// cleared — the remaining tracks are to be triangulated again (TriangulateModelLines) — and so are the
// LINE3D_IDs of segments whose line has no lines3D row (tracks that could not be triangulated).
LineOutlierReport DropLineOutliers(double max_error_px, int min_views, colmap::Reconstruction* model);

}  // namespace model
}  // namespace plucker
