#pragma once

// Every field of LineMatchingOptions (line_matching_options.h) by name, for the code that must treat
// them one at a time: CheckLineMatchingOptions, and the cluster tasks, which carry each field as its
// own value (steps/map_lines_tasks.cc: a flag as one byte that must be 0 or 1, so that no byte sequence
// makes a bool that is neither). `visit(name, field)` is called once per field, in declaration order,
// with `field` a (const) reference of the field's own type.
//
// A field added to the struct must be added here: line_matching_options_check.cc lays out the listed
// fields as the compiler would and fails to compile when that is not the struct's size (a new field
// that fits in the padding of another is not caught: keep the list in declaration order).

#include "plucker/matching/line_matching_options.h"

namespace plucker {
namespace matching {

template <typename Options, typename Visit>
constexpr void ForEachLineMatchingOption(Options& o, Visit&& visit) {
  visit("num_neighbors", o.num_neighbors);
  visit("min_shared_points", o.min_shared_points);
  visit("min_segment_length_px", o.min_segment_length_px);
  visit("min_overlap", o.min_overlap);
  visit("min_plane_angle_deg", o.min_plane_angle_deg);
  visit("require_positive_depth", o.require_positive_depth);
  visit("depth_range_factor", o.depth_range_factor);
  visit("use_polarity", o.use_polarity);
  visit("max_candidates_per_segment", o.max_candidates_per_segment);
  visit("use_third_view", o.use_third_view);
  visit("support_distance_px", o.support_distance_px);
  visit("support_angle_deg", o.support_angle_deg);
  visit("support_min_overlap", o.support_min_overlap);
  visit("max_support_views", o.max_support_views);
  visit("min_support_views", o.min_support_views);
  visit("mutual_best", o.mutual_best);
  visit("uniqueness_margin", o.uniqueness_margin);
  visit("weight_by_overlap", o.weight_by_overlap);
  visit("descriptor_scale", o.descriptor_scale);
  visit("max_descriptor_distance", o.max_descriptor_distance);
  visit("check_same_image_collinear", o.check_same_image_collinear);
  visit("collinear_angle_deg", o.collinear_angle_deg);
  visit("collinear_distance_px", o.collinear_distance_px);
  visit("max_track_reprojection_px", o.max_track_reprojection_px);
  visit("min_track_views", o.min_track_views);
  visit("merge_duplicate_tracks", o.merge_duplicate_tracks);
  visit("remove_ambiguous_segments", o.remove_ambiguous_segments);
  visit("complete_tracks", o.complete_tracks);
  visit("purity_outlier_px", o.purity_outlier_px);
  visit("purity_min_pull_px", o.purity_min_pull_px);
  visit("purity_far_outlier_px", o.purity_far_outlier_px);
  visit("purity_separation_px", o.purity_separation_px);
  visit("purity_descriptor_margin", o.purity_descriptor_margin);
  visit("adapt_to_model_accuracy", o.adapt_to_model_accuracy);
  visit("reference_point_error_px", o.reference_point_error_px);
  visit("num_threads", o.num_threads);
}

}  // namespace matching
}  // namespace plucker
