#pragma once

namespace plucker {
namespace matching {

// The thresholds of line matching (match_model_lines.h), grouped by stage. Pixels are pixels of each
// camera's pinhole image (model_views.h), angles degrees. Every rule can be switched off on its own
// (a zero threshold or a false flag), which is how the ablation table of docs/line_matching.md is made.
struct LineMatchingOptions {
  // ---- Neighbour views (neighbor_views.h)
  // Each image is matched with at most this many others: those sharing the most 3D points (or, in a
  // model without points, whose viewing frusta overlap most). Keeps the cost linear in the images.
  int num_neighbors = 20;
  // Co-visibility: a neighbour must share at least this many 3D points.
  int min_shared_points = 5;

  // ---- Segments
  // Shorter segments are not matched (they stay in no track): their direction is too uncertain.
  double min_segment_length_px = 15.0;

  // ---- evaluation::Candidates (epipolar_candidates.h)
  // Symmetric epipolar overlap: in each image, the other segment's endpoints' epipolar lines cut this
  // segment's line in an interval; its overlap with the segment over their union must reach this in
  // both images.
  double min_overlap = 0.2;
  // The smallest angle between a viewing ray of one segment's endpoints and the other segment's
  // back-projected plane. Near zero the pair's 3D line is undetermined (a line seen under motion along
  // it, or a segment along the epipolar lines). 1°, the line triangulator's own degeneracy threshold
  // (LineTriangulationOptions::min_plane_angle_deg); at 2° (before 25 December) the house's roof ridge,
  // nearly along the turntable's epipolar lines in views 0–6, was never a candidate
  // (docs/line_matching.md, "The plane angle").
  double min_plane_angle_deg = 1.0;
  // The triangulated 3D segment must lie in front of both cameras, and within each camera's depth
  // range of the model's 3D points (2nd–98th percentile) widened by depth_range_factor (0: no range).
  bool require_positive_depth = true;
  double depth_range_factor = 2.0;
  // Segments are oriented by their edge's contrast: the darker side on the left of x1 → x2 (y down;
  // OpenCV's detector and OrientSegment, lbd_descriptors.h, orient them so, and the lines2D.txt files
  // plucker writes keep it). A 3D edge seen from cameras on one side of its surfaces keeps that side in
  // every view, so two segments whose 3D directions disagree are two edges of opposite contrast — the
  // inner and the outer edge of a window frame, 3–5 px apart. With use_polarity, the two segments of a
  // candidate and two segments of one track in one image must agree in orientation (never for segments
  // of arbitrary orientation: hand-drawn or other tools' files). Third-view support ignores orientation:
  // asking it there too cost the house's track precision on VGG's cameras (0.931 → 0.899) and bought
  // nothing. Off by default: measured in docs/line_matching.md ("Segment orientation"), it gives more
  // lines and better cameras from `run --images`, and fewer pure tracks on VGG's cameras. `run --images`
  // turns it on for the segments it detects (steps::RunOptions::polarity_with_images).
  bool use_polarity = false;

  // Per segment, only the candidates among its best this many by overlap (in either image) go on to
  // verification (0: all). Verification is the costly step; true matches overlap well.
  int max_candidates_per_segment = 0;

  // ---- Third-view verification (third_view_support.h)
  // A segment of another view supports a candidate when it lies within this distance of the candidate's
  // projected 3D line (both endpoints), at most this angle from it, and overlaps the projected segment
  // by this fraction of the shorter of the two.
  bool use_third_view = true;
  double support_distance_px = 3.0;
  double support_angle_deg = 3.0;
  double support_min_overlap = 0.3;
  // The views that verify a pair: the neighbours of its two images, most co-visible first, at most this
  // many (0: all of them): so that the cost per pair stays the same when the neighbours are many.
  int max_support_views = 12;
  // A candidate needs at least this many supporting views (0: support only ranks candidates).
  int min_support_views = 1;

  // ---- Selection (match_selection.h)
  // Keep a candidate only if it is the best for both of its segments (counting segments collinear with
  // the best as equivalent: fragments of one line).
  bool mutual_best = true;
  // ...and the runner-up that is not collinear with the best scores at most (1 − margin) × the best.
  double uniqueness_margin = 0.25;
  // evaluation::Candidates are ranked by their strength (MatchStrength): the support score, times the epipolar
  // overlap when weight_by_overlap, times exp(−LBD distance / descriptor_scale) when descriptors are
  // given and descriptor_scale > 0.
  bool weight_by_overlap = true;
  double descriptor_scale = 64.0;
  // LBD descriptors (when given): a candidate's Hamming distance must be at most this (of 256).
  // Negative: not used.
  int max_descriptor_distance = 150;

  // ---- Tracks (line_track_builder.h)
  // Two segments of one image may share a track only when collinear: angle and both endpoint distances
  // to the other's line within these.
  bool check_same_image_collinear = true;
  double collinear_angle_deg = 2.0;
  double collinear_distance_px = 2.0;
  // A merge is refused when the merged track's triangulated line reprojects any member endpoint farther
  // than this (0: no check).
  double max_track_reprojection_px = 2.0;
  // Tracks seen in fewer images are dropped (their segments get no LINE3D_ID).
  int min_track_views = 3;
  // Second pass with the tracks' lines known (line_track_consolidation.h): merge tracks that are one
  // line, take out segments that two tracks' lines explain, add free segments that lie on one track.
  bool merge_duplicate_tracks = true;
  bool remove_ambiguous_segments = true;
  bool complete_tracks = true;
  // Last pass (line_track_purification.h): a member that the line of its track's other views misses by
  // more than purity_outlier_px leaves (0: no test) if that line, fitted without it, fits the other views
  // better by at least purity_min_pull_px (their largest residual, against the line of all members;
  // negative: no such condition); when none does, the view whose removal leaves the other views agreeing
  // best leaves if their line misses it by more than purity_far_outlier_px, whether or not it pulls, down
  // to min_track_views views (0: no such test); a member within purity_separation_px of another track's
  // line (a parallel edge) leaves (0: no test).
  double purity_outlier_px = 1.5;
  double purity_min_pull_px = 0.1;
  double purity_far_outlier_px = 3.0;
  double purity_separation_px = 3.0;
  // Applied by the line map after its lines' refinement (steps/line_map.h, step 4; model/unlike_segments.h),
  // when the segments have descriptors: a member whose LBD distance to its nearest fellow member in another
  // image exceeds the median of its track's by more than this many bits (of 256), and whose leave-one-out
  // residual is above its track's median, leaves the track, unless the track would keep fewer than
  // min_track_views images (0: no such test). 20, the smallest margin tried that keeps the coverage of
  // VGG's house lines on VGG's cameras (at 18 and below the roof ridge loses its far views): pure tracks
  // better or equal on all 21 camera sets measured, 3–13 % fewer true pairs (docs/line_matching.md, "The
  // descriptor test by default").
  int purity_descriptor_margin = 20;

  // ---- Model accuracy (model_accuracy.h)
  // The gates that compare a 3D line with a 2D segment (support_distance_px, max_track_reprojection_px,
  // purity_outlier_px, purity_far_outlier_px, purity_separation_px) widen by
  // max(1, e / reference_point_error_px) on a model whose cameras fit their points to a median error e
  // worse than that.
  bool adapt_to_model_accuracy = true;
  double reference_point_error_px = 0.5;

  // Results do not depend on it.
  int num_threads = 1;
};

// `options` with the purification pass switched off: both of its tests' gates (purity_outlier_px, which
// carries the far test too, and purity_separation_px) at 0. `run --images` matches so by default
// (steps/run.h), and plucker_line_bench measures the matcher without the pass so.
inline void SwitchOffPurification(LineMatchingOptions* options) {
  options->purity_outlier_px = 0.0;
  options->purity_separation_px = 0.0;
}

}  // namespace matching
}  // namespace plucker
