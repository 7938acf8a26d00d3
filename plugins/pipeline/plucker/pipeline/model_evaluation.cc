#include "plucker/pipeline/model_evaluation.h"

#include <algorithm>
#include <cmath>

#include "plucker/pipeline/model_views.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/metrics/line_metrics.h"

namespace plucker {
namespace pipeline {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

// X_eval = scale·X + shift: identity for kWorld, the reference-normalising similarity otherwise.
struct Similarity {
  double scale = 1.0;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return scale * x + shift; }
};

Similarity EvaluationSimilarity(const colmap::Reconstruction& reference, EvaluationFrame frame) {
  Similarity similarity;
  if (frame == EvaluationFrame::kWorld || reference.images.empty()) return similarity;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : reference.images) centroid += image.ProjectionCenter();
  centroid /= static_cast<double>(reference.images.size());
  double mean = 0.0;
  for (const auto& [id, image] : reference.images) mean += (image.ProjectionCenter() - centroid).norm();
  mean /= static_cast<double>(reference.images.size());
  if (!(mean > 0.0)) return similarity;
  similarity.scale = 1.0 / mean;
  similarity.shift = -centroid / mean;
  return similarity;
}

// The similarity taking the estimate's camera centres onto the reference's; false if fewer than three
// shared images or degenerate.
bool AlignmentSimilarity(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate, Eigen::Matrix4d* T,
                         double* rms) {
  std::vector<Eigen::Vector3d> from, to;
  for (const auto& [id, image] : estimate.images) {
    const auto ref = reference.images.find(id);
    if (ref == reference.images.end()) continue;
    from.push_back(image.ProjectionCenter());
    to.push_back(ref->second.ProjectionCenter());
  }
  if (from.size() < 3) return false;
  Eigen::Matrix3Xd src(3, from.size()), dst(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) src.col(i) = from[i], dst.col(i) = to[i];
  const Eigen::Vector3d mean = src.rowwise().mean();
  if ((src.colwise() - mean).norm() == 0.0) return false;
  *T = Eigen::umeyama(src, dst, true);
  if (!T->allFinite()) return false;
  const Eigen::Matrix3Xd moved = (T->topLeftCorner<3, 3>() * src).colwise() + T->topRightCorner<3, 1>();
  *rms = std::sqrt((moved - dst).colwise().squaredNorm().mean());
  return true;
}

// The estimate's 3D structure under X ↦ T·X (poses are not needed by the comparison).
colmap::Reconstruction Transformed(const colmap::Reconstruction& estimate, const Eigen::Matrix4d& T) {
  colmap::Reconstruction out;
  out.points3D = estimate.points3D;
  out.lines3D = estimate.lines3D;
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  for (auto& [id, point] : out.points3D) point.xyz = sR * point.xyz + t;
  for (auto& [id, line] : out.lines3D) {
    line.p1 = sR * line.p1 + t;
    line.p2 = sR * line.p2 + t;
    // Through two points of the line, so the moment follows the translation.
    const Eigen::Vector3d p = sR * line.line.PointClosestToOrigin() + t;
    line.line = PluckerLine::FromPointDirection(p, sR * line.line.UnitDirection()).Normalized();
  }
  return out;
}

}  // namespace

Summary Summarize(std::vector<double> values) {
  Summary summary;
  summary.count = static_cast<int>(values.size());
  if (values.empty()) return summary;
  double sum_sq = 0.0;
  for (double v : values) sum_sq += v * v;
  summary.rms = std::sqrt(sum_sq / values.size());
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  summary.median = values[mid];
  if (values.size() % 2 == 0) {
    summary.median = 0.5 * (summary.median + *std::max_element(values.begin(), values.begin() + mid));
  }
  return summary;
}

std::vector<double> PointReprojectionErrors(const colmap::Reconstruction& model) {
  std::vector<double> errors;
  for (const auto& [id, point] : model.points3D) {
    for (const colmap::TrackElement& element : point.track) {
      const auto image = model.images.find(element.image_id);
      if (image == model.images.end() || element.point2D_idx >= image->second.points2D.size()) continue;
      const colmap::Camera& camera = model.cameras.at(image->second.camera_id);
      const Eigen::Vector3d in_cam = image->second.cam_from_world * point.xyz;
      if (!(in_cam.z() > 0.0)) continue;  // behind the camera: no reprojection
      errors.push_back((camera.ImgFromCam(in_cam) - image->second.points2D[element.point2D_idx].xy).norm());
    }
  }
  return errors;
}

std::vector<double> LineReprojectionErrors(const colmap::Reconstruction& model) {
  std::vector<double> errors;
  for (const auto& [id, line] : model.lines3D) {
    std::vector<LineObservation> views;
    std::string error;
    if (!LineTrackObservations(model, line, &views, &error)) continue;
    for (const LineObservation& view : views) {
      const Eigen::Vector3d l = ProjectLine(view.P, line.line);
      for (const Eigen::Vector2d& x : view.points) errors.push_back(std::abs(l.dot(x.homogeneous())));
    }
  }
  return errors;
}

ModelEvaluation EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate_in,
                              EvaluationFrame frame, bool align) {
  ModelEvaluation evaluation;
  evaluation.frame = frame;
  Eigen::Matrix4d T;
  colmap::Reconstruction aligned_structure;
  if (align && AlignmentSimilarity(reference, estimate_in, &T, &evaluation.alignment_rms_center)) {
    evaluation.aligned = true;
    aligned_structure = Transformed(estimate_in, T);
  }
  // Structure comparisons use the aligned copy; reprojection uses the estimate as it is.
  const colmap::Reconstruction& estimate = evaluation.aligned ? aligned_structure : estimate_in;
  evaluation.reference_lines = static_cast<int>(reference.lines3D.size());
  evaluation.reference_points = static_cast<int>(reference.points3D.size());
  const Similarity to_eval = EvaluationSimilarity(reference, frame);
  std::vector<double> qr, orth, euclid, angle, distance, endpoint, point_error;
  for (const auto& [id, ref] : reference.lines3D) {
    const auto est = estimate.lines3D.find(id);
    if (est == estimate.lines3D.end()) continue;
    const PluckerLine a = TransformLine(ref.line, to_eval.scale, to_eval.shift);
    const PluckerLine b = TransformLine(est->second.line, to_eval.scale, to_eval.shift);
    LineComparison c;
    c.id = id;
    c.d_qr = QuasiRiemannianLineDistance(a, b);
    c.d_orth = OrthogonalLineDistance(a, b);
    c.d_euclid = EuclideanLineDistance(a, b);
    c.angle_deg = LineAngle(a, b) * kRadToDeg;
    c.distance = LineDistance(a, b);
    const Eigen::Vector3d r1 = to_eval(ref.p1), r2 = to_eval(ref.p2);
    const Eigen::Vector3d e1 = to_eval(est->second.p1), e2 = to_eval(est->second.p2);
    c.endpoint_distance = 0.5 * std::min((r1 - e1).norm() + (r2 - e2).norm(), (r1 - e2).norm() + (r2 - e1).norm());
    evaluation.lines.push_back(c);
    qr.push_back(c.d_qr);
    orth.push_back(c.d_orth);
    euclid.push_back(c.d_euclid);
    angle.push_back(c.angle_deg);
    distance.push_back(c.distance);
    endpoint.push_back(c.endpoint_distance);
  }
  for (const auto& [id, ref] : reference.points3D) {
    const auto est = estimate.points3D.find(id);
    if (est == estimate.points3D.end()) continue;
    PointComparison c;
    c.id = id;
    c.error = (to_eval(ref.xyz) - to_eval(est->second.xyz)).norm();
    evaluation.points.push_back(c);
    point_error.push_back(c.error);
  }
  evaluation.qr = Summarize(qr);
  evaluation.orth = Summarize(orth);
  evaluation.euclid = Summarize(euclid);
  evaluation.angle_deg = Summarize(angle);
  evaluation.distance = Summarize(distance);
  evaluation.endpoint = Summarize(endpoint);
  evaluation.point_error = Summarize(point_error);
  evaluation.points_reprojection_px = Summarize(PointReprojectionErrors(estimate_in));
  evaluation.lines_reprojection_px = Summarize(LineReprojectionErrors(estimate_in));
  return evaluation;
}

}  // namespace pipeline
}  // namespace plucker
