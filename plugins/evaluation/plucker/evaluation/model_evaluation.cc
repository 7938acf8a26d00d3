#include "plucker/evaluation/model_evaluation.h"

#include <algorithm>
#include <cmath>

#include "plucker/colmap/scene/model_checks.h"
#include "plucker/evaluation/model_correspondence.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace evaluation {

namespace {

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

// RMS distance of the shared images' camera centres after X ↦ T·X (0 when none are shared).
double CameraCentreRms(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                       const Eigen::Matrix4d& T) {
  double sum_sq = 0.0;
  int count = 0;
  for (const auto& [ref_id, est_id] : ImagesByName(reference, estimate)) {
    const Eigen::Vector3d moved =
        T.topLeftCorner<3, 3>() * estimate.images.at(est_id).ProjectionCenter() + T.topRightCorner<3, 1>();
    sum_sq += (moved - reference.images.at(ref_id).ProjectionCenter()).squaredNorm();
    ++count;
  }
  return count > 0 ? std::sqrt(sum_sq / count) : 0.0;
}

}  // namespace

std::vector<double> PointReprojectionErrors(const colmap::Reconstruction& model) {
  // Each image's rotation once (not per observation), and the result sized once (growing it by
  // push_back doubled its peak on models with millions of observations).
  const model::ImageProjections projections = model::MakeImageProjections(model);
  size_t observations = 0;
  for (const auto& [id, point] : model.points3D) observations += point.track.size();
  std::vector<double> errors;
  errors.reserve(observations);
  for (const auto& [id, point] : model.points3D) {
    for (const colmap::TrackElement& element : point.track) {
      const auto image = model.images.find(element.image_id);
      const auto projection = projections.find(element.image_id);
      if (image == model.images.end() || projection == projections.end() ||
          element.point2D_idx >= image->second.points2D.size()) {
        continue;
      }
      const Eigen::Vector3d in_cam = projection->second.R * point.xyz + projection->second.t;
      if (!(in_cam.z() > 0.0)) continue;  // behind the camera: no reprojection
      errors.push_back(
          (projection->second.camera->ImgFromCam(in_cam) - image->second.points2D[element.point2D_idx].xy).norm());
    }
  }
  return errors;
}

std::vector<double> LineReprojectionErrors(const colmap::Reconstruction& model) {
  const model::ImageProjections projections = model::MakeImageProjections(model);
  std::vector<double> errors;
  std::vector<LineObservation> views;
  for (const auto& [id, line] : model.lines3D) {
    std::string error;
    if (!model::LineTrackObservations(model, projections, line, &views, &error)) continue;
    for (const LineObservation& view : views) {
      const Eigen::Vector3d l = ProjectLine(view.P, line.line);
      for (const Eigen::Vector2d& x : view.points) errors.push_back(std::abs(l.dot(x.homogeneous())));
    }
  }
  return errors;
}

Status CheckEvaluationInputs(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate) {
  Status status = colmap::CheckModelForComputation(reference);
  if (!status.ok()) return Status::Error("reference: " + status.message());
  status = colmap::CheckModelForComputation(estimate);
  if (!status.ok()) return Status::Error("estimate: " + status.message());
  return Status::Ok();
}

bool ParseLineMatching(const std::string& name, LineMatching* matching) {
  if (name == "auto") *matching = LineMatching::kAuto;
  else if (name == "ids") *matching = LineMatching::kIds;
  else if (name == "geometric") *matching = LineMatching::kGeometric;
  else return false;
  return true;
}

const char* LineMatchingName(LineMatching matching) {
  switch (matching) {
    case LineMatching::kAuto: return "auto";
    case LineMatching::kIds: return "ids";
    case LineMatching::kGeometric: return "geometric";
  }
  return "auto";
}

bool EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate_in,
                   const EvaluationOptions& options, ModelEvaluation* out, std::string* error) {
  ModelEvaluation evaluation;
  evaluation.frame = options.frame;
  evaluation.alignment = options.alignment;
  const Alignment alignment = AlignEstimate(reference, estimate_in, options.alignment);
  colmap::Reconstruction aligned_structure;
  evaluation.not_aligned = alignment.not_applied;
  if (alignment.applied) {
    evaluation.aligned = true;
    evaluation.alignment_correspondences = alignment.correspondences;
    evaluation.alignment_rms = alignment.rms;
    evaluation.alignment_rms_center = options.alignment == AlignmentMethod::kCameras
                                          ? alignment.rms
                                          : CameraCentreRms(reference, estimate_in, alignment.reference_from_estimate);
    aligned_structure = TransformedStructure(estimate_in, alignment.reference_from_estimate);
  }
  // Structure comparisons use the aligned copy; reprojection uses the estimate as it is.
  const colmap::Reconstruction& estimate = evaluation.aligned ? aligned_structure : estimate_in;
  evaluation.reference_lines = static_cast<int>(reference.lines3D.size());
  evaluation.reference_points = static_cast<int>(reference.points3D.size());
  const Similarity to_eval = EvaluationSimilarity(reference, options.frame);
  evaluation.line_matching = options.matching;
  if (options.matching == LineMatching::kAuto) {
    evaluation.line_matching = LineIdsShared(reference, estimate_in) ? LineMatching::kIds : LineMatching::kGeometric;
  }
  std::vector<double> qr, orth, euclid, angle, distance, endpoint, point_error;
  if (evaluation.line_matching == LineMatching::kGeometric) {
    if (!EvaluateLinesGeometrically(reference, estimate, to_eval.scale, to_eval.shift, options.geometric,
                                    &evaluation.geometric, error)) {
      return false;
    }
  } else {
    for (const auto& [id, ref] : reference.lines3D) {
      const auto est = estimate.lines3D.find(id);
      if (est == estimate.lines3D.end()) continue;
      const LineComparison c = CompareLines(ref, est->second, to_eval.scale, to_eval.shift);
      evaluation.lines.push_back(c);
      qr.push_back(c.d_qr);
      orth.push_back(c.d_orth);
      euclid.push_back(c.d_euclid);
      angle.push_back(c.angle_deg);
      distance.push_back(c.distance);
      endpoint.push_back(c.endpoint_distance);
    }
  }
  const PointCorrespondences shared_points = PointsById(reference, estimate_in);
  evaluation.unrelated_points = shared_points.unrelated;
  for (const colmap::point3D_t id : shared_points.ids) {
    PointComparison c;
    c.id = id;
    c.error = (to_eval(reference.points3D.at(id).xyz) - to_eval(estimate.points3D.at(id).xyz)).norm();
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
  evaluation.reference_images = static_cast<int>(reference.images.size());
  evaluation.cameras = CompareCameras(
      reference, estimate_in, alignment.applied ? alignment.reference_from_estimate : Eigen::Matrix4d::Identity(),
      to_eval.scale);
  if (options.surface != nullptr &&
      !EvaluateAgainstSurface(estimate, *options.surface, options.surface_options, &evaluation.surface, error)) {
    return false;
  }
  *out = std::move(evaluation);
  return true;
}

bool EvaluateAgainstSurfaceOnly(const colmap::Reconstruction& estimate, const EvaluationOptions& options,
                                ModelEvaluation* out, std::string* error) {
  if (options.surface == nullptr) {
    *error = "no reference surface";
    return false;
  }
  ModelEvaluation evaluation;
  evaluation.reference_model = false;
  evaluation.frame = EvaluationFrame::kWorld;
  evaluation.alignment = AlignmentMethod::kNone;
  if (!EvaluateAgainstSurface(estimate, *options.surface, options.surface_options, &evaluation.surface, error)) {
    return false;
  }
  *out = std::move(evaluation);
  return true;
}

ModelEvaluation EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                              EvaluationFrame frame, bool align) {
  EvaluationOptions options;
  options.frame = frame;
  options.alignment = align ? AlignmentMethod::kCameras : AlignmentMethod::kNone;
  options.matching = LineMatching::kIds;
  ModelEvaluation evaluation;
  std::string unused;
  EvaluateModel(reference, estimate, options, &evaluation, &unused);  // by id: cannot fail
  return evaluation;
}

}  // namespace evaluation
}  // namespace plucker
