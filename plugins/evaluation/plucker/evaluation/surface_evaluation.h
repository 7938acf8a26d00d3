#pragma once

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_comparison.h"
#include "plucker/geometry/reference_surface.h"

namespace plucker {
namespace evaluation {

// A line map against dense ground truth — a point cloud or a triangle mesh (reference_surface.h) — as
// LIMAP evaluates line maps on Hypersim and Tanks and Temples (cvg/limap scripts/eval_hypersim.py,
// eval_tnt.py; limap/evaluation/base_evaluator.cc, point_cloud_evaluator.cc, mesh_evaluator.cc).
//
// LIMAP's protocol, as read in its code (pylimap 2.0):
//   - the lines are the map's 3D segments whose track is seen in at least n_visible_views = 4 images
//     (track.count_images(); a map read without tracks is not filtered);
//   - for each threshold τ (Hypersim 1, 5, 10 mm; Tanks and Temples up to 1 m; the model in metres),
//     each segment's inlier ratio r_τ is the share of its 1000 midpoints p1 + (i + 0.5)/1000·(p2 − p1)
//     whose distance to the ground truth is at most τ: to the nearest point of the cloud (a k-d tree) or
//     to the mesh (libigl's AABB tree, exact point–triangle distance; the mesh first scaled by the
//     metres per asset unit, Hypersim's 0.0254);
//   - recall R_τ = Σ length · r_τ (in the model's units: metres), precision P_τ = 100 · (number of
//     segments with r_τ > 0) / (number of segments).
//
// plucker computes the same quantities with one difference by default: the part of a segment within τ
// is measured exactly, not sampled. W_τ = {t ∈ [0, 1] : d(p(t), S) ≤ τ} is a union of intervals in
// closed form (ReferenceSurface::LengthWithin), so
//   within_τ   = |W_τ| · length                       (LIMAP: r_τ · length)
//   recall     R_τ = Σ within_τ over the kept lines   (LIMAP's R_τ, same units)
//   precision  P_τ = share of kept lines with within_τ > 0, in [0, 1]   (LIMAP's P_τ / 100)
//   length_precision = R_τ / Σ length of the kept lines (the share of the map's length within τ)
//   inliers    N_τ = number of kept lines with within_τ > 0
// The two differ by at most length/2000 per end of a stretch of W_τ (each midpoint stands for a cell of
// length/1000, misjudged only where an end cuts it, by at most half of it), and for precision only through lines whose
// part within τ is so short (or so placed) that no midpoint falls in it: LIMAP's P_τ ≤ plucker's. `samples` = N > 0
// computes LIMAP's estimate instead (r_τ from the same N midpoints, in LIMAP's order of operations), which then differs
// from LIMAP's numbers only where a midpoint's distance rounds differently on either side of τ.
//
// Track lengths: a line's views are the distinct images of its track (LIMAP's count_images). Lines
// with fewer than `min_views` are reported (per line and in the track-length bins) but not counted in
// R_τ, P_τ and N_τ. When no line of the map has a track (a map imported from another tool's file) the
// filter cannot apply: every line is kept, as LIMAP does for maps read without tracks, and the result
// says so.
//
// Frame and units: the estimate must already be in the surface's frame (model_evaluation.h aligns it
// to a reference model's frame first; without one it is taken as it is). τ is given in `unit`: kMm or kM
// for a model in metres (τ_model = τ / 1000 or τ), kModel for τ in the model's own units. Lengths,
// recall and distances are in the model's units (metres for kMm and kM, as LIMAP reports recall).
enum class SurfaceUnit { kModel, kM, kMm };
// "model", "m", "mm" (the --unit values). False for anything else.
bool ParseSurfaceUnit(const std::string& name, SurfaceUnit* unit);
const char* SurfaceUnitName(SurfaceUnit unit);
// `length` in `unit` as a model length: as it is for kModel and kM, length / 1000 for kMm (a division,
// so that 5 mm is the double 0.005, as LIMAP writes its thresholds).
double ToModelLength(double length, SurfaceUnit unit);

// The track-length bins: lines seen in 2, 3, 4, 5–9, 10–19, 20–49 and ≥ 50 views (lower bounds).
inline const std::vector<int>& TrackLengthBinStarts() {
  static const std::vector<int> starts = {2, 3, 4, 5, 10, 20, 50};
  return starts;
}

struct SurfaceEvaluationOptions {
  std::vector<double> tau;  // in `unit`; empty: LIMAP's Hypersim thresholds, 0.001, 0.005, 0.01 model units
  SurfaceUnit unit = SurfaceUnit::kModel;
  int min_views = 4;    // LIMAP's n_visible_views; 0 or 1 keeps every line
  int samples = 0;      // 0: exact; N > 0: LIMAP's N midpoints
  int num_threads = 0;  // lines in parallel (parallel_for.h: 0 = all cores); results independent of it
};

struct SurfaceLine {
  colmap::line3D_t id = 0;
  int views = 0;      // distinct images of its track
  bool kept = false;  // counted in recall and precision (views ≥ min_views, or no filter)
  double length = 0.0;
  double distance = 0.0;       // closest distance of the segment to the surface
  std::vector<double> within;  // length within each τ
};

struct TrackLengthBin {
  int min_views = 0;
  int max_views = -1;  // −1: no upper bound (the last bin)
  int lines = 0;
  double length = 0.0;
  std::vector<double> recall;  // Σ within_τ over the bin's lines (kept or not)
  std::vector<int> inliers;    // the bin's lines with within_τ > 0
};

struct SurfaceEvaluation {
  bool evaluated = false;
  ReferenceSurface::Kind kind = ReferenceSurface::Kind::kPoints;
  size_t reference_size = 0;  // points or triangles
  SurfaceUnit unit = SurfaceUnit::kModel;
  std::vector<double> tau;        // as given, in `unit`
  std::vector<double> tau_model;  // in model units
  int samples = 0;
  int min_views = 0;
  bool min_views_applied = true;
  std::string min_views_not_applied;  // why not ("" when applied)
  int lines = 0;                      // every 3D line of the estimate
  int kept = 0;
  double kept_length = 0.0;
  std::vector<double> recall;            // R_τ
  std::vector<double> precision;         // P_τ in [0, 1]; NaN when no line is kept
  std::vector<double> length_precision;  // R_τ / kept_length; NaN when nothing is kept
  std::vector<int> inliers;              // N_τ
  Summary distance;                      // RMS and median of the kept lines' distances
  int fewer_than_2_views = 0;            // lines below the first bin (no track, or one image)
  std::vector<TrackLengthBin> track_lengths;
  std::vector<SurfaceLine> per_line;  // ascending LINE3D_ID
};

// Every coordinate of the surface finite and within ±colmap::kMaxModelCoordinate (beyond it squared
// distances overflow). The message names the vertex.
Status CheckSurfaceForComputation(const ReferenceSurface& surface);

// False with a message for a τ that is not positive and finite, a negative min_views or samples, or an
// empty surface. The estimate's lines are taken in its own frame (see above).
bool EvaluateAgainstSurface(const colmap::Reconstruction& estimate, const ReferenceSurface& surface,
                            const SurfaceEvaluationOptions& options, SurfaceEvaluation* evaluation, std::string* error);

}  // namespace evaluation
}  // namespace plucker
