#pragma once

// Line matching on a posed model: 2D segments (lines2D, LINE3D_ID −1) in, line tracks out.
//
//   1. views        every image as a pinhole camera with its segments undistorted (matching_view.h)
//   2. neighbours   each image with its k most co-visible images (neighbor_views.h)
//   3. candidates   per neighbour pair, segment pairs that pass the epipolar overlap, plane angle and
//                   positive depth rules (epipolar_candidates.h)
//   4. verification each candidate's 3D segment looked up in the other neighbour views
//                   (third_view_support.h)
//   5. selection    mutual best, uniqueness margin, LBD distance (match_selection.h)
//   6. tracks       union–find with the same-image and reprojection checks (line_track_builder.h)
//   7. consolidation duplicates merged, ambiguous segments out, free segments in (line_track_consolidation.h)
//   8. purification  members the rest of their track disagrees with, or a parallel track explains too, out
//                   (line_track_purification.h)
// Steps 3–5 run per image pair in parallel; each pair writes only its own results and steps 6–8 run in
// a fixed order, so the output is the same for any thread count.
//
// Example:
//   plucker::matching::LineMatchingOptions options;
//   plucker::matching::LineMatchingReport report;
//   if (!plucker::matching::MatchModelLines(&model, &descriptors /* or nullptr */, options, &report)) {
//     std::cerr << report.message << "\n";
//   }
//   std::cerr << report.Summary();
//   // model.segments2D now carry LINE3D_IDs (1, 2, …) without lines3D rows: triangulate next.

#include <functional>
#include <string>
#include <vector>

#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/line_match.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/image_pair_matching.h"
#include "plucker/matching/line_matching_options.h"
#include "plucker/matching/line_track_builder.h"
#include "plucker/matching/line_track_consolidation.h"
#include "plucker/matching/line_track_purification.h"
#include "plucker/matching/match_selection.h"
#include "plucker/matching/matching_view.h"
#include "plucker/matching/neighbor_views.h"

namespace plucker {
namespace matching {

struct LineMatchingReport {
  bool ok = false;
  std::string message;  // why not (names the image, segment or camera at fault)
  std::vector<std::string> warnings;
  std::string neighbor_source;  // how neighbour views were chosen (co-visibility, or the frustum fallback)
  bool neighbors_from_points = true;
  int images = 0;
  int segments = 0;       // in lines2D
  int segments_used = 0;  // long enough to be matched
  int image_pairs = 0;
  CandidateStats candidates;
  SelectionStats selection;
  TrackBuildStats tracks;
  TrackConsolidationStats consolidation;
  TrackPurificationStats purification;
  double median_point_error_px = -1.0;  // over the views' point_error_px (model_accuracy.h); −1: no points
  double gate_scale = 1.0;              // the pixel gates' factor from it (model_accuracy.h)
  // The accepted pairwise matches (line_matches.txt), in the order of image pairs and segments.
  colmap::LineMatches matches;
  double seconds_candidates = 0.0;  // steps 3–5
  double seconds_tracks = 0.0;
  double seconds_total = 0.0;

  // A few lines for the CLI: the counts of every stage, so that "no tracks" explains itself.
  std::string Summary() const;
};

// Replaces the model's line tracks: every segment's LINE3D_ID is set from the matching (−1 when in no
// track) and lines3D is cleared, so that the tracks are triangulated next (model::TriangulateModelLines).
// Cameras, poses and points are not changed. `descriptors` (may be null) must describe exactly the
// segments of lines2D. `progress` (may be empty) is called with (pairs done, pairs) from one thread at a
// time. False (model untouched) with report->message on bad input.
bool MatchModelLines(colmap::Reconstruction* model, const colmap::LineDescriptors* descriptors,
                     const LineMatchingOptions& options, LineMatchingReport* report,
                     const std::function<void(int done, int total)>& progress = {});

// MatchModelLines in its three stages, for callers that run steps 3–5 elsewhere (a cluster runner:
// plucker/steps/map_lines_tasks.h); MatchModelLines is these three calls, so both give the same output.
//   1. PrepareLineMatching: views and neighbours (steps 1–2), and the options with the gates scaled to
//      the model's accuracy (model_accuracy.h) as setup.options; false with report->message on bad input.
//   2. for each pair p of setup.neighbors.pairs, in any order and anywhere:
//        results[p] = MatchImagePair(setup.views, v, w, SupportViews(setup.neighbors, v, w, ...), setup.options)
//      (image_pair_matching.h): setup.options, not the caller's, so that a pair is gated as MatchModelLines
//      gates it;
//   3. FinishLineMatching: the results in pair order → tracks (steps 6–8, which need every pair's
//      matches: they run here, on the caller's side), written into the model as MatchModelLines writes
//      them, and the report completed.
// The views point into `descriptors`, which must outlive the setup.
struct LineMatchingSetup {
  std::vector<MatchingView> views;
  NeighborViews neighbors;
  LineMatchingOptions options;  // the caller's, gates scaled (ScaleGates): what steps 3–8 use
  double start_seconds = 0.0;   // for report->seconds_total
};
bool PrepareLineMatching(const colmap::Reconstruction& model, const colmap::LineDescriptors* descriptors,
                         const LineMatchingOptions& options, LineMatchingSetup* setup, LineMatchingReport* report);
void FinishLineMatching(const LineMatchingSetup& setup, const std::vector<PairMatches>& results,
                        colmap::Reconstruction* model, LineMatchingReport* report);

}  // namespace matching
}  // namespace plucker
