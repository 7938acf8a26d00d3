#include "plucker/evaluation/geometric_line_evaluation.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "plucker/evaluation/line_association.h"

namespace plucker {
namespace evaluation {

namespace {

struct SceneFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 0.0;  // RMS distance from the centre
};

bool RmsFrame(const std::vector<Eigen::Vector3d>& points, SceneFrame* frame) {
  if (points.size() < 2) return false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  double sum_sq = 0.0;
  for (const Eigen::Vector3d& p : points) sum_sq += (p - centre).squaredNorm();
  const double rms = std::sqrt(sum_sq / points.size());
  if (!(rms > 0.0) || !std::isfinite(rms)) return false;
  frame->centre = centre;
  frame->scale = rms;
  return true;
}

std::vector<MapLine> MapLines(const colmap::Reconstruction& model, double scale, const Eigen::Vector3d& shift,
                              std::vector<colmap::line3D_t>* ids) {
  std::vector<MapLine> lines;
  lines.reserve(model.lines3D.size());
  ids->clear();
  for (const auto& [id, line] : model.lines3D) {
    lines.push_back({TransformLine(line.line, scale, shift), scale * line.p1 + shift, scale * line.p2 + shift});
    ids->push_back(id);
  }
  return lines;
}

bool CheckFinite(const colmap::Reconstruction& model, const char* side, std::string* error) {
  for (const auto& [id, line] : model.lines3D) {
    if (!line.line.IsFinite() || !line.p1.allFinite() || !line.p2.allFinite()) {
      *error = std::string("the ") + side + "'s 3D line " + std::to_string(id) + " has non-finite coordinates";
      return false;
    }
  }
  return true;
}

}  // namespace

bool EvaluateLinesGeometrically(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                                double scale, const Eigen::Vector3d& shift, const GeometricMatchOptions& options,
                                GeometricLineEvaluation* evaluation, std::string* error) {
  if (reference.lines3D.empty()) {
    *error = "the reference has no 3D lines: nothing to compare with";
    return false;
  }
  if (estimate.lines3D.empty()) {
    *error = "the estimate has no 3D lines: nothing to associate";
    return false;
  }
  if (!CheckFinite(reference, "reference", error) || !CheckFinite(estimate, "estimate", error)) return false;
  GeometricLineEvaluation result;
  std::vector<colmap::line3D_t> reference_ids, estimate_ids;
  const std::vector<MapLine> reference_lines = MapLines(reference, scale, shift, &reference_ids);
  const std::vector<MapLine> estimate_lines = MapLines(estimate, scale, shift, &estimate_ids);

  // The scene frame: reference camera centres, else reference segment endpoints.
  SceneFrame frame;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& [id, image] : reference.images) centres.push_back(scale * image.ProjectionCenter() + shift);
  result.scale_from_cameras = RmsFrame(centres, &frame);
  if (!result.scale_from_cameras) {
    std::vector<Eigen::Vector3d> endpoints;
    for (const MapLine& l : reference_lines) endpoints.push_back(l.p1), endpoints.push_back(l.p2);
    if (!RmsFrame(endpoints, &frame)) {
      *error = "the reference's cameras and segments are all at one point: no scene scale";
      return false;
    }
  }
  result.scene_scale = frame.scale;

  LineAssociationOptions association_options;
  association_options.max_angle_deg = options.max_angle_deg;
  association_options.max_distance =
      options.max_distance > 0.0 ? options.max_distance : kDefaultMaxDistanceFraction * frame.scale;
  association_options.cost_scale = 1.0 / frame.scale;
  association_options.cost_shift = -frame.centre / frame.scale;
  result.max_angle_deg = association_options.max_angle_deg;
  result.max_distance = association_options.max_distance;
  LineAssociation association;
  if (!AssociateLines(reference_lines, estimate_lines, association_options, &association, error)) return false;
  result.allowed_pairs = association.allowed_pairs;

  std::vector<double> qr, orth, euclid, angle, distance, endpoint;
  for (const LinePair& pair : association.pairs) {
    LinePairComparison c;
    c.reference_id = reference_ids[pair.reference];
    c.estimate_id = estimate_ids[pair.estimate];
    // Measured exactly as an id-matched pair is (same function, same frame).
    c.metrics = CompareLines(reference.lines3D.at(c.reference_id), estimate.lines3D.at(c.estimate_id), scale, shift);
    c.gate_distance = pair.distance;
    c.overlap = pair.overlap;
    result.pairs.push_back(c);
    qr.push_back(c.metrics.d_qr);
    orth.push_back(c.metrics.d_orth);
    euclid.push_back(c.metrics.d_euclid);
    angle.push_back(c.metrics.angle_deg);
    distance.push_back(c.metrics.distance);
    endpoint.push_back(c.metrics.endpoint_distance);
  }
  for (int i : association.unmatched_reference) result.unmatched_reference.push_back(reference_ids[i]);
  for (int j : association.unmatched_estimate) result.unmatched_estimate.push_back(estimate_ids[j]);
  result.qr = Summarize(qr);
  result.orth = Summarize(orth);
  result.euclid = Summarize(euclid);
  result.angle_deg = Summarize(angle);
  result.distance = Summarize(distance);
  result.endpoint = Summarize(endpoint);

  std::vector<double> tau = options.tau;
  if (tau.empty()) {
    for (double fraction : kDefaultTauFractions) tau.push_back(fraction * frame.scale);
  }
  if (!ComputeLineCoverage(reference_lines, estimate_lines, tau, &result.coverage, error)) return false;
  *evaluation = std::move(result);
  return true;
}

bool LineIdsShared(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate) {
  int agreeing = 0;
  for (const auto& [id, line] : estimate.lines3D) {
    const auto ref = reference.lines3D.find(id);
    if (ref == reference.lines3D.end() || line.track.empty() || ref->second.track.empty()) continue;
    std::vector<colmap::LineTrackElement> a = line.track, b = ref->second.track, common;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    if (common.empty()) return false;
    ++agreeing;
  }
  return agreeing > 0;
}

}  // namespace evaluation
}  // namespace plucker
