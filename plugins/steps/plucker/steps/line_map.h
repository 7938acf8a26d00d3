#pragma once

// A line map from a posed model whose images' 2D segments are known (lines2D, e.g. from detection):
//
//   1. match        segments into tracks (matching/match_model_lines.h)
//   2. triangulate  every track with `line_method` (default ml: maximum likelihood from OPTa)
//   3. refine       the lines with the bundle adjuster under a robust loss (Cauchy, 1 px), cameras,
//                   poses and points fixed: a wrongly matched member no longer pulls its line
//   4. drop         the segments the refined line still misses by more than max_segment_error_px, and
//                   the tracks left in too few images (model/model_line_outliers.h); then, when the
//                   segments have descriptors, the members unlike the rest of their track
//                   (matching.purity_descriptor_margin, model/unlike_segments.h)
//   5. again        triangulate and refine what remains
//   6. drop         lines longer than max_line_length_fraction × the scene's diagonal (overlong_lines.h)
// The model keeps its cameras, poses and points; its segments get their LINE3D_IDs and lines3D holds the
// refined lines. Steps report through `progress` (stage name, done, total) and the report.
//
// Example:
//   plucker::steps::LineMapOptions options;
//   plucker::steps::LineMapReport report;
//   plucker::Status status = plucker::steps::BuildLineMap(&model, descriptors_or_null, options, &report);
//   if (!status.ok()) std::cerr << status.message() << "\n";
//   std::cerr << report.Summary();

#include <functional>
#include <string>

#include "plucker/base/status.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/model/model_line_outliers.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/overlong_lines.h"
#include "plucker/model/poorly_determined_lines.h"
#include "plucker/model/unlike_segments.h"
#include "plucker/steps/stage_progress.h"

namespace plucker {
namespace steps {

struct LineMapOptions {
  matching::LineMatchingOptions matching;
  std::string line_method = "ml";  // any name of FindLineTriangulatorWithCeres
  // Degenerate tracks (e.g. a line coplanar with a straight camera path) are skipped and named in the
  // warnings; see LineTriangulationOptions (plucker/triangulation/algebraic_line_problem.h).
  LineTriangulationOptions triangulation;
  RobustLoss loss = RobustLoss::kCauchy;
  double loss_scale_px = 1.0;
  // After refinement, segments with an endpoint farther than this from their line leave the track.
  double max_segment_error_px = 1.5;
  // Then lines longer than this × the scene's diagonal leave the map (model/overlong_lines.h: extents
  // fixed by near end-on views, which can stall a joint adjustment). 0 (the default) keeps them: at
  // 0.5 the rule un-stalls the joint adjustment on Herz-Jesus-P25 but also drops two 11-view lines of
  // VGG's house and one of its reference lines with them (docs/ceres.md), so it is opt-in.
  double max_line_length_fraction = 0.0;
  int num_threads = 2;  // matching and refinement
};

struct LineMapReport {
  std::vector<std::string> warnings;  // matching's, and tracks that could not be triangulated
  matching::LineMatchingReport matching;
  model::ModelLineTriangulationReport first_triangulation;
  BundleAdjustmentSummary first_refinement;
  model::LineOutlierReport outliers;
  model::UnlikeSegmentsReport unlike;  // when the segments had descriptors
  model::ModelLineTriangulationReport triangulation;
  BundleAdjustmentSummary refinement;
  model::OverlongLinesReport overlong;
  // Lines of the final map that their views leave poorly determined at the default limit
  // (BundleAdjustmentOptions::max_line_sigma, model/poorly_determined_lines.h): they stay in the map, and
  // a refinement that moves the cameras keeps them out of the cameras' solve (steps/refine.h).
  int poorly_determined_lines = 0;
  double max_line_sigma = 0.0;
  int images = 0;
  int segments = 0;
  int lines = 0;          // in the final map
  int line_segments = 0;  // segments in its tracks
  double rms_px = 0.0;    // RMS endpoint-to-line distance of those segments (pinhole image), final map
  double seconds_matching = 0.0;
  double seconds_triangulation = 0.0;  // both rounds
  double seconds_refinement = 0.0;     // both rounds

  std::string Summary() const;
};

// An error (model unchanged) when matching refuses the input or refinement fails.
Status BuildLineMap(colmap::Reconstruction* model, const colmap::LineDescriptors* descriptors,
                    const LineMapOptions& options, LineMapReport* report, const StageProgress& progress = {},
                    const StageSnapshot& snapshot = {});

// Steps 2–6 on a model whose segments have just been matched into tracks (step 1), in place: what
// BuildLineMap does after matching::MatchModelLines, for callers that matched another way (a cluster
// runner, map_lines_job.h) and filled report->matching, report->warnings (the matching's) and
// report->seconds_matching. `descriptors` (or null) are the segments', for step 4's appearance test. On
// error `work_model` is partly mapped: call it on a copy.
Status MapMatchedLines(colmap::Reconstruction* work_model, const colmap::LineDescriptors* descriptors,
                       const LineMapOptions& options, LineMapReport* report, const StageProgress& progress = {},
                       const StageSnapshot& snapshot = {});

// RMS distance (pixels, pinhole image) of the endpoints of every segment in a line's track from the
// projection of that line; 0 without lines.
double LineReprojectionRms(const colmap::Reconstruction& model, int* endpoints = nullptr);

}  // namespace steps
}  // namespace plucker
