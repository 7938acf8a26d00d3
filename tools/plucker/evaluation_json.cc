#include "evaluation_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "plucker/version.h"

namespace plucker::cli {

namespace {

using Json = nlohmann::ordered_json;  // keys in insertion order: the published order

// `object[key] = value`, or null with "<key>_reason" when the value is not finite (see the header).
void PutNumber(Json& object, const std::string& key, double value) {
  if (std::isfinite(value)) {
    object[key] = value;
    return;
  }
  object[key] = nullptr;
  object[key + "_reason"] =
      std::string("not a finite number (") + (std::isnan(value) ? "NaN" : value > 0 ? "+Inf" : "-Inf") + ")";
}

Json LinesJson(const pipeline::ModelEvaluation& e) {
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
  for (const pipeline::LineComparison& c : e.lines) {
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
  return lines;
}

Json PointsJson(const pipeline::ModelEvaluation& e) {
  Json points = Json::object();
  points["count"] = e.point_error.count;
  points["reference_count"] = e.reference_points;
  PutNumber(points, "rms_3d", e.point_error.rms);
  PutNumber(points, "median_3d", e.point_error.median);
  Json per_point = Json::array();
  for (const pipeline::PointComparison& c : e.points) {
    Json point = Json::object();
    point["id"] = c.id;
    PutNumber(point, "error", c.error);
    per_point.push_back(std::move(point));
  }
  points["per_point"] = std::move(per_point);
  return points;
}

Json ReprojectionJson(const pipeline::ModelEvaluation& e) {
  Json reprojection = Json::object();
  PutNumber(reprojection, "points_rms_px", e.points_reprojection_px.rms);
  PutNumber(reprojection, "points_median_px", e.points_reprojection_px.median);
  reprojection["points_observations"] = e.points_reprojection_px.count;
  PutNumber(reprojection, "lines_rms_px", e.lines_reprojection_px.rms);
  PutNumber(reprojection, "lines_median_px", e.lines_reprojection_px.median);
  reprojection["lines_endpoints"] = e.lines_reprojection_px.count;
  return reprojection;
}

}  // namespace

std::string EvaluationJson(const pipeline::ModelEvaluation& e) {
  Json root = Json::object();
  root["plucker_version"] = PLUCKER_VERSION_STRING;
  root["frame"] = e.frame == pipeline::EvaluationFrame::kWorld ? "world" : "normalized";
  root["aligned"] = e.aligned;
  PutNumber(root, "alignment_rms_center", e.alignment_rms_center);
  root["lines"] = LinesJson(e);
  root["points"] = PointsJson(e);
  root["reprojection"] = ReprojectionJson(e);
  return root.dump(2) + "\n";
}

}  // namespace plucker::cli
