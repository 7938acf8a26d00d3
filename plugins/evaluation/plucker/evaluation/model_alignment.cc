#include "plucker/evaluation/model_alignment.h"

#include "plucker/evaluation/model_correspondence.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace plucker {
namespace evaluation {

namespace {

// Umeyama from `from` to `to`; false when fewer than 3 or all at one point, with out->not_applied
// saying which (`what` names the correspondences: "images (by NAME)").
bool FitSimilarity(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to, const char* what,
                   Alignment* out) {
  if (from.size() < 3) {
    out->not_applied = (from.empty() ? std::string("no ") : "only " + std::to_string(from.size()) + " ") + what +
                       (from.size() == 1 ? " is" : " are") + " in both models; 3 are needed";
    return false;
  }
  Eigen::Matrix3Xd src(3, from.size()), dst(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) src.col(i) = from[i], dst.col(i) = to[i];
  const Eigen::Vector3d mean = src.rowwise().mean();
  if ((src.colwise() - mean).norm() == 0.0) {
    out->not_applied = std::string("the estimate's ") + what + " in both models are all at one point";
    return false;
  }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, true);
  if (!T.allFinite()) {
    out->not_applied = "the similarity is not finite";
    return false;
  }
  const Eigen::Matrix3Xd moved = (T.topLeftCorner<3, 3>() * src).colwise() + T.topRightCorner<3, 1>();
  out->reference_from_estimate = T;
  out->rms = std::sqrt((moved - dst).colwise().squaredNorm().mean());
  out->correspondences = static_cast<int>(from.size());
  out->applied = true;
  return true;
}

}  // namespace

bool ParseAlignmentMethod(const std::string& name, AlignmentMethod* method) {
  if (name == "cameras") *method = AlignmentMethod::kCameras;
  else if (name == "points") *method = AlignmentMethod::kPoints;
  else if (name == "none") *method = AlignmentMethod::kNone;
  else return false;
  return true;
}

const char* AlignmentMethodName(AlignmentMethod method) {
  switch (method) {
    case AlignmentMethod::kCameras: return "cameras";
    case AlignmentMethod::kPoints: return "points";
    case AlignmentMethod::kNone: return "none";
  }
  return "none";
}

Alignment AlignEstimate(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                        AlignmentMethod method) {
  Alignment alignment;
  alignment.method = method;
  std::vector<Eigen::Vector3d> from, to;
  if (method == AlignmentMethod::kCameras) {
    for (const auto& [ref_id, est_id] : ImagesByName(reference, estimate)) {
      from.push_back(estimate.images.at(est_id).ProjectionCenter());
      to.push_back(reference.images.at(ref_id).ProjectionCenter());
    }
  } else if (method == AlignmentMethod::kPoints) {
    for (const colmap::point3D_t id : PointsById(reference, estimate).ids) {
      from.push_back(estimate.points3D.at(id).xyz);
      to.push_back(reference.points3D.at(id).xyz);
    }
  }
  const char* what = method == AlignmentMethod::kCameras ? "images (by NAME)" : "3D points (by POINT3D_ID)";
  if (method != AlignmentMethod::kNone) FitSimilarity(from, to, what, &alignment);
  return alignment;
}

colmap::Reconstruction TransformedStructure(const colmap::Reconstruction& estimate, const Eigen::Matrix4d& T) {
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

}  // namespace evaluation
}  // namespace plucker
