#include "plucker/evaluation/camera_comparison.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "plucker/base/math_constants.h"
#include "plucker/evaluation/model_correspondence.h"

namespace plucker {
namespace evaluation {

namespace {

// The angle of a rotation matrix, degrees. From the quaternion, not acos((trace − 1)/2), which loses
// half the digits near 0 (the interesting end: refined cameras differ by hundredths of a degree).
double RotationAngleDeg(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return angle * 180.0 / kPi;
}

}  // namespace

CameraEvaluation CompareCameras(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                                const Eigen::Matrix4d& reference_from_estimate, double scale) {
  const Eigen::Matrix3d sR = reference_from_estimate.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = reference_from_estimate.topRightCorner<3, 1>();
  const double s = std::cbrt(sR.determinant());
  const Eigen::Matrix3d R = s != 0.0 ? Eigen::Matrix3d(sR / s) : Eigen::Matrix3d::Identity();

  CameraEvaluation evaluation;
  std::vector<double> centers, rotations;
  for (const auto& [ref_id, est_id] : ImagesByName(reference, estimate)) {
    const colmap::Image& ref = reference.images.at(ref_id);
    const colmap::Image& est = estimate.images.at(est_id);
    CameraComparison c;
    c.name = ref.name;
    c.reference_id = ref_id;
    c.estimate_id = est_id;
    c.center_error = scale * (sR * est.ProjectionCenter() + t - ref.ProjectionCenter()).norm();
    const Eigen::Matrix3d est_cw_in_ref = est.cam_from_world.RotationMatrix() * R.transpose();
    c.rotation_deg = RotationAngleDeg(ref.cam_from_world.RotationMatrix() * est_cw_in_ref.transpose());
    evaluation.max_center = std::max(evaluation.max_center, c.center_error);
    evaluation.max_rotation_deg = std::max(evaluation.max_rotation_deg, c.rotation_deg);
    centers.push_back(c.center_error);
    rotations.push_back(c.rotation_deg);
    evaluation.images.push_back(std::move(c));
  }
  evaluation.center = Summarize(centers);
  evaluation.rotation_deg = Summarize(rotations);
  return evaluation;
}

}  // namespace evaluation
}  // namespace plucker
