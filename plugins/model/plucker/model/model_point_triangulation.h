#pragma once

#include <functional>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker {
namespace model {

struct ModelPointTriangulationReport {
  int tracks = 0;
  int triangulated = 0;
  std::vector<std::string> skipped;  // one message per removed point, naming it
  // What was done differently from the plain method, naming the point where it is one point: tracks
  // that see one image twice, two-view on tracks of three or more views.
  std::vector<std::string> notes;
};

// Re-triangulates every 3D point of `model` from its track with `triangulate` (cameras and poses
// fixed; observations mapped to the pinhole image, see model_views.h) and sets its error to the mean
// reprojection error in pixels (through the full camera model, over every observation of the track). A
// point whose track fails (degenerate, at infinity, behind a camera, invalid) is reported and removed —
// its keypoints no longer name it — and the rest completes.
// Tracks that see one image more than once (COLMAP keeps them) are triangulated from one observation
// per image: for each repeated image the one closest to the point, and a note names them. A method that
// takes exactly two views ("two-view") gets, for tracks of three or more views, the best-conditioned
// pair (BestConditionedViewPair), and a note says how many.
// Tracks are triangulated in parallel on `num_threads` threads (0: the machine's cores); each track's
// result depends on that track alone and results are applied in id order, so the model and the report
// are the same for any thread count. `triangulate` must be safe to call concurrently (every registered
// method is). `progress` (may be empty) is called from the calling thread.
ModelPointTriangulationReport TriangulateModelPoints(PointTriangulator triangulate, colmap::Reconstruction* model,
                                                     const std::function<void(int done, int total)>& progress = {},
                                                     int num_threads = 0);

}  // namespace model
}  // namespace plucker
