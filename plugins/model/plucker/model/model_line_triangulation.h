#pragma once

#include <functional>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker {
namespace model {

// The line tracks of a model: segments grouped by their LINE3D_ID (ascending ids, elements sorted).
std::map<colmap::line3D_t, std::vector<colmap::LineTrackElement>> LineTracksFromSegments(
    const colmap::Reconstruction& model);

struct ModelLineTriangulationReport {
  int tracks = 0;        // tracks considered (≥ 1 segment)
  int triangulated = 0;  // written to lines3D
  // One message per skipped track, naming it: too few views, degenerate, failed.
  std::vector<std::string> skipped;
  // The skipped tracks whose status was kDegenerate (e.g. a line coplanar with a straight camera path,
  // see plucker/triangulation/line_centre_guard.h), by LINE3D_ID.
  std::vector<colmap::line3D_t> degenerate;
  // One message per triangulated track whose method departed from its own solution (the result's note,
  // e.g. the algebraic optimum was the camera path of collinear centres), naming the track.
  std::vector<std::string> notes;
};

// Triangulates every line track of `model` with `triangulate` (cameras and poses fixed) and replaces
// model->lines3D with the results: line, the 3D extent of the observations (p1, p2), the mean endpoint
// reprojection error (pixels, pinhole image; see model_views.h) and the track. A track that fails is
// reported and skipped — its segments keep their LINE3D_ID (an untriangulated track) — and the rest
// completes. `progress` (may be empty) is called with (done, total) now and then, from the calling thread.
// Tracks are triangulated in parallel on `num_threads` threads (0: the machine's cores), each from its
// own observations only, and assembled in id order: the result is the same for any thread count.
// `triangulate` must be safe to call concurrently (every registered method is).
ModelLineTriangulationReport TriangulateModelLines(LineTriangulator triangulate, colmap::Reconstruction* model,
                                                   const std::function<void(int done, int total)>& progress = {},
                                                   int num_threads = 0);
// The same with the options every line method shares (degenerate tracks, LineTriangulationOptions).
ModelLineTriangulationReport TriangulateModelLines(ConfigurableLineTriangulator triangulate,
                                                   const LineTriangulationOptions& options,
                                                   colmap::Reconstruction* model,
                                                   const std::function<void(int done, int total)>& progress = {},
                                                   int num_threads = 0);

// Recomputes every 3D line's extent (p1, p2) and mean endpoint error from its track and the current
// poses, as TriangulateModelLines does; for use after refinement moves poses and lines.
void UpdateLineExtents(colmap::Reconstruction* model);

}  // namespace model
}  // namespace plucker
