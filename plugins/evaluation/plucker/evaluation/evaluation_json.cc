#include "plucker/evaluation/evaluation_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "plucker/version.h"

namespace plucker::evaluation {

namespace {

using Json = nlohmann::ordered_json;  // keys in insertion order: the published order

// `object[key] = value`, or null with "<key>_reason" when the value is not finite (see the header).
void PutNumber(Json& object, const std::string& key, double value) {
  if (std::isfinite(value)) {
    object[key] = value;
    return;
  }
  object[key] = nullptr;
  object[key + "_reason"] = std::string("not a finite number (") +
                            (std::isnan(value) ? "NaN"
                             : value > 0       ? "+Inf"
                                               : "-Inf") +
                            ")";
}

// An array of numbers; a non-finite one is null, and "<key>_reason" lists the reasons by index.
void PutNumbers(Json& object, const std::string& key, const std::vector<double>& values) {
  Json array = Json::array(), reasons = Json::object();
  for (size_t i = 0; i < values.size(); ++i) {
    Json slot = Json::object();
    PutNumber(slot, "v", values[i]);
    array.push_back(slot["v"]);
    if (slot.contains("v_reason")) reasons[std::to_string(i)] = slot["v_reason"];
  }
  object[key] = std::move(array);
  if (!reasons.empty()) object[key + "_reason"] = std::move(reasons);
}

Json GeometricJson(const evaluation::GeometricLineEvaluation& g) {
  Json out = Json::object();
  out["matched"] = g.pairs.size();
  out["unmatched_reference"] = g.unmatched_reference;
  out["unmatched_estimate"] = g.unmatched_estimate;
  PutNumber(out, "rms_qr", g.qr.rms);
  PutNumber(out, "median_qr", g.qr.median);
  PutNumber(out, "rms_orth", g.orth.rms);
  PutNumber(out, "rms_euclid", g.euclid.rms);
  PutNumber(out, "median_angle_deg", g.angle_deg.median);
  PutNumber(out, "rms_angle_deg", g.angle_deg.rms);
  PutNumber(out, "distance_rms", g.distance.rms);
  PutNumber(out, "distance_median", g.distance.median);
  PutNumber(out, "endpoint_rms", g.endpoint.rms);
  PutNumber(out, "endpoint_median", g.endpoint.median);
  PutNumbers(out, "tau", g.coverage.tau);
  PutNumbers(out, "recall", g.coverage.recall);
  PutNumbers(out, "recall_fraction", g.coverage.recall_fraction);
  PutNumbers(out, "precision", g.coverage.precision);
  out["inliers"] = g.coverage.inliers;
  PutNumber(out, "reference_length", g.coverage.reference_length);
  PutNumber(out, "estimate_length", g.coverage.estimate_length);
  PutNumber(out, "scene_scale", g.scene_scale);
  out["scene_scale_from"] = g.scale_from_cameras ? "cameras" : "segments";
  PutNumber(out, "max_angle_deg", g.max_angle_deg);
  PutNumber(out, "max_distance", g.max_distance);
  out["allowed_pairs"] = g.allowed_pairs;
  Json per_pair = Json::array();
  for (const evaluation::LinePairComparison& p : g.pairs) {
    Json pair = Json::object();
    pair["reference_id"] = p.reference_id;
    pair["estimate_id"] = p.estimate_id;
    PutNumber(pair, "d_qr", p.metrics.d_qr);
    PutNumber(pair, "d_orth", p.metrics.d_orth);
    PutNumber(pair, "d_euclid", p.metrics.d_euclid);
    PutNumber(pair, "angle_deg", p.metrics.angle_deg);
    PutNumber(pair, "distance", p.metrics.distance);
    PutNumber(pair, "endpoint_distance", p.metrics.endpoint_distance);
    PutNumber(pair, "gate_distance", p.gate_distance);
    PutNumber(pair, "overlap", p.overlap);
    per_pair.push_back(std::move(pair));
  }
  out["per_pair"] = std::move(per_pair);
  return out;
}

Json SurfaceJson(const evaluation::SurfaceEvaluation& s) {
  Json out = Json::object();
  out["reference"] = s.kind == ReferenceSurface::Kind::kPoints ? "points" : "mesh";
  out["reference_size"] = s.reference_size;
  out["unit"] = evaluation::SurfaceUnitName(s.unit);
  PutNumbers(out, "tau", s.tau);
  PutNumbers(out, "tau_model", s.tau_model);
  out["method"] = s.samples > 0 ? "sampled" : "exact";
  out["samples"] = s.samples;
  out["min_views"] = s.min_views;
  out["min_views_applied"] = s.min_views_applied;
  if (!s.min_views_applied) out["min_views_applied_reason"] = s.min_views_not_applied;
  out["lines"] = s.lines;
  out["kept"] = s.kept;
  PutNumber(out, "kept_length", s.kept_length);
  PutNumbers(out, "recall", s.recall);
  PutNumbers(out, "precision", s.precision);
  PutNumbers(out, "length_precision", s.length_precision);
  if (s.kept == 0) {
    const std::string why = "no line is kept (none has at least min_views views)";
    Json reasons = Json::object();
    for (size_t k = 0; k < s.tau.size(); ++k) reasons[std::to_string(k)] = why;
    out["precision_reason"] = reasons;
    out["length_precision_reason"] = reasons;
  }
  out["inliers"] = s.inliers;
  if (s.distance.count > 0) {
    PutNumber(out, "distance_rms", s.distance.rms);
    PutNumber(out, "distance_median", s.distance.median);
  } else {
    out["distance_rms"] = nullptr;
    out["distance_rms_reason"] = "no line is kept";
    out["distance_median"] = nullptr;
    out["distance_median_reason"] = "no line is kept";
  }
  out["fewer_than_2_views"] = s.fewer_than_2_views;
  Json bins = Json::object();
  Json labels = Json::array(), starts = Json::array(), lines = Json::array(), length = Json::array(),
       recall = Json::array(), inliers = Json::array();
  for (const evaluation::TrackLengthBin& bin : s.track_lengths) {
    labels.push_back(bin.max_views < 0 ? ">=" + std::to_string(bin.min_views)
                     : bin.max_views == bin.min_views
                         ? std::to_string(bin.min_views)
                         : std::to_string(bin.min_views) + "-" + std::to_string(bin.max_views));
    starts.push_back(bin.min_views);
    lines.push_back(bin.lines);
    Json slot = Json::object();
    PutNumber(slot, "length", bin.length);
    length.push_back(slot["length"]);
    PutNumbers(slot, "recall", bin.recall);
    recall.push_back(slot["recall"]);
    inliers.push_back(bin.inliers);
  }
  bins["bins"] = std::move(labels);
  bins["min_views"] = std::move(starts);
  bins["lines"] = std::move(lines);
  bins["length"] = std::move(length);
  bins["recall"] = std::move(recall);
  bins["inliers"] = std::move(inliers);
  out["track_lengths"] = std::move(bins);
  Json per_line = Json::array();
  for (const evaluation::SurfaceLine& l : s.per_line) {
    Json line = Json::object();
    line["id"] = l.id;
    line["views"] = l.views;
    line["kept"] = l.kept;
    PutNumber(line, "length", l.length);
    PutNumber(line, "distance", l.distance);
    PutNumbers(line, "within", l.within);
    per_line.push_back(std::move(line));
  }
  out["per_line"] = std::move(per_line);
  return out;
}

Json LinesJson(const evaluation::ModelEvaluation& e) {
  Json lines = Json::object();
  lines["count"] = e.qr.count;
  lines["reference_count"] = e.reference_lines;
  PutNumber(lines, "rms_qr", e.qr.rms);
  PutNumber(lines, "median_qr", e.qr.median);
  PutNumber(lines, "rms_orth", e.orth.rms);
  PutNumber(lines, "rms_euclid", e.euclid.rms);
  PutNumber(lines, "median_angle_deg", e.angle_deg.median);
  PutNumber(lines, "rms_angle_deg", e.angle_deg.rms);
  PutNumber(lines, "distance_rms", e.distance.rms);
  PutNumber(lines, "distance_median", e.distance.median);
  PutNumber(lines, "endpoint_rms", e.endpoint.rms);
  PutNumber(lines, "endpoint_median", e.endpoint.median);
  Json per_line = Json::array();
  for (const evaluation::LineComparison& c : e.lines) {
    Json line = Json::object();
    line["id"] = c.id;
    PutNumber(line, "d_qr", c.d_qr);
    PutNumber(line, "d_orth", c.d_orth);
    PutNumber(line, "d_euclid", c.d_euclid);
    PutNumber(line, "angle_deg", c.angle_deg);
    PutNumber(line, "distance", c.distance);
    PutNumber(line, "endpoint_distance", c.endpoint_distance);
    per_line.push_back(std::move(line));
  }
  lines["per_line"] = std::move(per_line);
  lines["match"] = evaluation::LineMatchingName(e.line_matching);
  if (e.line_matching == evaluation::LineMatching::kGeometric) lines["geometric"] = GeometricJson(e.geometric);
  if (e.surface.evaluated) lines["surface"] = SurfaceJson(e.surface);  // issue 23, last
  return lines;
}

Json PointsJson(const evaluation::ModelEvaluation& e) {
  Json points = Json::object();
  points["count"] = e.point_error.count;
  points["reference_count"] = e.reference_points;
  PutNumber(points, "rms_3d", e.point_error.rms);
  PutNumber(points, "median_3d", e.point_error.median);
  Json per_point = Json::array();
  for (const evaluation::PointComparison& c : e.points) {
    Json point = Json::object();
    point["id"] = c.id;
    PutNumber(point, "error", c.error);
    per_point.push_back(std::move(point));
  }
  points["per_point"] = std::move(per_point);
  points["unrelated_ids"] = e.unrelated_points;  // appended: earlier keys keep their order
  return points;
}

Json ReprojectionJson(const evaluation::ModelEvaluation& e) {
  Json reprojection = Json::object();
  PutNumber(reprojection, "points_rms_px", e.points_reprojection_px.rms);
  PutNumber(reprojection, "points_median_px", e.points_reprojection_px.median);
  reprojection["points_observations"] = e.points_reprojection_px.count;
  PutNumber(reprojection, "lines_rms_px", e.lines_reprojection_px.rms);
  PutNumber(reprojection, "lines_median_px", e.lines_reprojection_px.median);
  reprojection["lines_endpoints"] = e.lines_reprojection_px.count;
  return reprojection;
}

Json CamerasJson(const evaluation::ModelEvaluation& e) {
  const evaluation::CameraEvaluation& c = e.cameras;
  Json cameras = Json::object();
  cameras["count"] = c.center.count;
  cameras["reference_count"] = e.reference_images;
  PutNumber(cameras, "rms_center", c.center.rms);
  PutNumber(cameras, "median_center", c.center.median);
  PutNumber(cameras, "max_center", c.max_center);
  PutNumber(cameras, "rms_rotation_deg", c.rotation_deg.rms);
  PutNumber(cameras, "median_rotation_deg", c.rotation_deg.median);
  PutNumber(cameras, "max_rotation_deg", c.max_rotation_deg);
  Json per_image = Json::array();
  for (const evaluation::CameraComparison& image : c.images) {
    Json item = Json::object();
    item["name"] = image.name;
    item["reference_id"] = image.reference_id;
    item["estimate_id"] = image.estimate_id;
    PutNumber(item, "rotation_deg", image.rotation_deg);
    PutNumber(item, "center_error", image.center_error);
    per_image.push_back(std::move(item));
  }
  cameras["per_image"] = std::move(per_image);
  return cameras;
}

}  // namespace

std::string EvaluationJson(const evaluation::ModelEvaluation& e) {
  Json root = Json::object();
  root["plucker_version"] = PLUCKER_VERSION_STRING;
  if (!e.reference_model) {
    // Against a surface alone: nothing but the surface part means anything.
    root["frame"] = "world";
    root["aligned"] = false;
    Json lines = Json::object();
    lines["surface"] = SurfaceJson(e.surface);
    root["lines"] = std::move(lines);
    root["alignment"] = "none";
    return root.dump(2) + "\n";
  }
  root["frame"] = e.frame == evaluation::EvaluationFrame::kWorld ? "world" : "normalized";
  root["aligned"] = e.aligned;
  PutNumber(root, "alignment_rms_center", e.alignment_rms_center);
  root["lines"] = LinesJson(e);
  root["points"] = PointsJson(e);
  root["reprojection"] = ReprojectionJson(e);
  root["alignment"] = evaluation::AlignmentMethodName(e.alignment);
  root["alignment_correspondences"] = e.alignment_correspondences;
  PutNumber(root, "alignment_rms", e.alignment_rms);
  root["cameras"] = CamerasJson(e);  // appended (issue 18): earlier keys keep their order
  if (!e.not_aligned.empty()) root["aligned_reason"] = e.not_aligned;
  return root.dump(2) + "\n";
}

}  // namespace plucker::evaluation
