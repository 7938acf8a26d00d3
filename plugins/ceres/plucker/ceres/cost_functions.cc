// All autodiff instantiations of the point and line functors live in this one translation unit: they
// are the slow part of the build, and ccache keeps them cached as long as this file and its headers
// do not change.
#include "plucker/ceres/cost_functions.h"

#include <Eigen/Eigenvalues>

#include "plucker/ceres/line_reprojection_cost.h"

namespace plucker {

LineAnchor MakeLineAnchor(const PluckerLine& line_in_world, double scale) {
  const Vector6d l = line_in_world.coords();
  const Eigen::Vector3d m = l.head<3>();
  const Eigen::Vector3d d = l.tail<3>();
  const Eigen::Vector3d closest = d.cross(m) / d.squaredNorm();
  const Eigen::Vector3d u = d.normalized();
  Eigen::Vector3d e = closest - closest.dot(u) * u;
  if (e.norm() > 1e-3 * scale) {
    e.normalize();
  } else {  // the line passes (nearly) through the world origin: any perpendicular direction will do
    Eigen::Index axis = 0;
    u.cwiseAbs().minCoeff(&axis);
    e = Eigen::Vector3d::Unit(axis);
    e = (e - e.dot(u) * u).normalized();
  }
  LineAnchor anchor;
  anchor.scale = scale;
  anchor.origin = closest - scale * e;
  return anchor;
}

PluckerLine LineInAnchorFrame(const PluckerLine& line_in_world, const LineAnchor& anchor) {
  // X_line = (X_world − origin) / scale.
  return TransformLine(line_in_world, 1.0 / anchor.scale, -anchor.origin / anchor.scale);
}

PluckerLine LineInWorldFrame(const PluckerLine& line_in_anchor, const LineAnchor& anchor) {
  return TransformLine(line_in_anchor, anchor.scale, anchor.origin);
}

AlgebraicLineCost::AlgebraicLineCost(const Matrix6d& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(0.5 * (A + A.transpose()));
  const Vector6d sqrt_values = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  sqrt_A_ = sqrt_values.asDiagonal() * eigen.eigenvectors().transpose();
}

bool internal::IsUndistortedModel(int model_id) {
  switch (model_id) {
#define PLUCKER_UNDISTORTED_CASE(Model) \
  case colmap::Model::kModelId: return IsPinholeModel<colmap::Model>();
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_UNDISTORTED_CASE)
#undef PLUCKER_UNDISTORTED_CASE
    default: return false;
  }
}

ceres::CostFunction* CreatePointReprojectionCost(int model_id, const Eigen::Vector2d& observed) {
  switch (model_id) {
#define PLUCKER_POINT_CASE(Model) \
  case colmap::Model::kModelId: return PointReprojectionCost<colmap::Model>::Create(observed);
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_POINT_CASE)
#undef PLUCKER_POINT_CASE
    default: return nullptr;
  }
}

ceres::CostFunction* CreatePosePointReprojectionCost(int model_id, const Eigen::Vector2d& observed,
                                                     const double* constant_intrinsics) {
  switch (model_id) {
#define PLUCKER_POSE_POINT_CASE(Model)                                                                      \
  case colmap::Model::kModelId:                                                                             \
    return constant_intrinsics != nullptr                                                                   \
               ? FixedIntrinsicsPointReprojectionCost<colmap::Model>::Create(observed, constant_intrinsics) \
               : PosePointReprojectionCost<colmap::Model>::Create(observed);
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_POSE_POINT_CASE)
#undef PLUCKER_POSE_POINT_CASE
    default: return nullptr;
  }
}

template <typename CameraModel>
ceres::CostFunction* LineReprojectionCost<CameraModel>::Create(const Eigen::Vector2d& endpoint1,
                                                               const Eigen::Vector2d& endpoint2, double weight,
                                                               const LineAnchor& anchor) {
  return CreateAnalyticLineReprojectionCost(CameraModel::kModelId, PoseLayout::kRotationTranslation, endpoint1,
                                            endpoint2, weight, anchor);
}

#define PLUCKER_LINE_INSTANTIATION(Model) template class LineReprojectionCost<colmap::Model>;
PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_LINE_INSTANTIATION)
#undef PLUCKER_LINE_INSTANTIATION

ceres::CostFunction* CreateLineReprojectionCost(int model_id, const Eigen::Vector2d& endpoint1,
                                                const Eigen::Vector2d& endpoint2, double weight,
                                                const LineAnchor& anchor) {
  return CreateAnalyticLineReprojectionCost(model_id, PoseLayout::kRotationTranslation, endpoint1, endpoint2, weight,
                                            anchor);
}

ceres::CostFunction* CreateAutoDiffLineReprojectionCost(int model_id, const Eigen::Vector2d& endpoint1,
                                                        const Eigen::Vector2d& endpoint2, double weight,
                                                        const LineAnchor& anchor) {
  switch (model_id) {
#define PLUCKER_LINE_CASE(Model) \
  case colmap::Model::kModelId:  \
    return LineReprojectionCost<colmap::Model>::CreateAutoDiff(endpoint1, endpoint2, weight, anchor);
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_LINE_CASE)
#undef PLUCKER_LINE_CASE
    default: return nullptr;
  }
}

}  // namespace plucker
