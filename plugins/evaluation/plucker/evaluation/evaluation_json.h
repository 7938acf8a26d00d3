#pragma once

// The JSON file of `plucker evaluate --json FILE` and `plucker run` (OUTPUT/evaluation.json). Its keys
// and nesting are a published interface; new keys are added, existing ones are never renamed, moved or
// reordered:
//
//   {"plucker_version": "X.Y.Z",
//    "frame": "world"|"normalized", "aligned": bool, "alignment_rms_center": number,
//    "lines": {"count", "reference_count", "rms_qr", "median_qr", "rms_orth", "rms_euclid",
//              "median_angle_deg", "rms_angle_deg", "distance_rms", "distance_median", "endpoint_rms",
//              "endpoint_median",
//              "per_line": [{"id", "d_qr", "d_orth", "d_euclid", "angle_deg", "distance", "endpoint_distance"}]},
//    "points": {"count", "reference_count", "rms_3d", "median_3d", "per_point": [{"id", "error"}],
//               "unrelated_ids"},
//    "reprojection": {"points_rms_px", "points_median_px", "points_observations", "lines_rms_px",
//                     "lines_median_px", "lines_endpoints"},
//    "alignment": "cameras"|"points"|"none", "alignment_correspondences", "alignment_rms"}
// Added with geometric matching (issue 10): "lines.match": "ids"|"geometric" after "lines.per_line", and with
// "geometric" (then "lines.count" is 0 and "per_line" empty) the object "lines.geometric":
//   {"matched", "unmatched_reference": [ids], "unmatched_estimate": [ids], "rms_qr", "median_qr",
//    "rms_orth", "rms_euclid", "median_angle_deg", "rms_angle_deg", "distance_rms", "distance_median",
//    "endpoint_rms", "endpoint_median", "tau": [..], "recall": [.. per tau], "recall_fraction": [..],
//    "precision": [..], "inliers": [..], "reference_length", "estimate_length", "scene_scale",
//    "scene_scale_from": "cameras"|"segments", "max_angle_deg", "max_distance", "allowed_pairs",
//    "per_pair": [{"reference_id", "estimate_id", "d_qr", "d_orth", "d_euclid", "angle_deg", "distance",
//                  "endpoint_distance", "gate_distance", "overlap"}]}
// (evaluation::GeometricLineEvaluation in plucker/evaluation/geometric_line_evaluation.h). The root keys
// "alignment..." are appended after "reprojection" so that the earlier keys keep their order.
// Added with the camera comparison (issue 18), last: "cameras":
//   {"count", "reference_count", "rms_center", "median_center", "max_center", "rms_rotation_deg",
//    "median_rotation_deg", "max_rotation_deg",
//    "per_image": [{"name", "reference_id", "estimate_id", "rotation_deg", "center_error"}]}
// (evaluation::CameraEvaluation in plucker/evaluation/camera_comparison.h; images paired by NAME).
// Added with issue 21, last and only when an alignment asked for could not be applied ("aligned" is
// then false): "aligned_reason": a string saying why (ModelEvaluation::not_aligned).
// Added with the dense ground truth (issue 23), last in "lines" and only when a surface was given
// (evaluate --reference-points / --reference-mesh), the object "lines.surface":
//   {"reference": "points"|"mesh", "reference_size", "unit": "model"|"m"|"mm", "tau": [.. in unit],
//    "tau_model": [.. model units], "method": "exact"|"sampled", "samples", "min_views",
//    "min_views_applied", ["min_views_applied_reason"], "lines", "kept", "kept_length",
//    "recall": [.. per tau], "precision": [..], "length_precision": [..], "inliers": [..],
//    "distance_rms", "distance_median", "fewer_than_2_views",
//    "track_lengths": {"bins": ["2", "3", "4", "5-9", "10-19", "20-49", ">=50"], "min_views": [..],
//                      "lines": [..], "length": [..], "recall": [[.. per tau] per bin], "inliers": [[..]]},
//    "per_line": [{"id", "views", "kept", "length", "distance", "within": [.. per tau]}]}
// (evaluation::SurfaceEvaluation in plucker/evaluation/surface_evaluation.h; precision is a share in
// [0, 1], LIMAP prints it × 100; lengths in model units). With no reference model (the surface alone)
// the document is only {"plucker_version", "frame": "world", "aligned": false, "lines": {"surface": ..},
// "alignment": "none"}.
//
// Units and meanings are those of evaluation::ModelEvaluation (plucker/evaluation/model_evaluation.h).
// Numbers are written as the shortest decimal that reads back to the same double (bit-exact).
// NaN and infinity never appear: a non-finite number is written as null, and a sibling string
// "<key>_reason" says what it was (e.g. "rms_qr": null, "rms_qr_reason": "not a finite number (NaN)").
// None are expected from EvaluateModel; the rule keeps the file valid JSON whatever happens.
#include <string>

#include "plucker/evaluation/model_evaluation.h"

namespace plucker::evaluation {

// The document, indented by two spaces, with a final newline.
std::string EvaluationJson(const ModelEvaluation& evaluation);

}  // namespace plucker::evaluation
