#pragma once

// The point reprojection residual of PointReprojectionCost<CameraModel> (cost_functions.h),
// ImgFromCam(R·X + t) − observed in pixels, as a ceres::CostFunction for the bundle adjuster's layout:
// pose (7: q_w, q_x, q_y, q_z, t_x, t_y, t_z, cam_from_world), point (3, world), and the intrinsics block
// unless `constant_intrinsics` is given (then they are copied into the cost function).
//
// Why not autodiff: the rigid part is written out (X_cam = R X + t is linear in X and t, its derivative in
// q a small closed form, rotation_jacobians.h), and only the camera model's ImgFromCam is differentiated,
// with 3-wide Jets (3 + kNumParams with free intrinsics) instead of 10- to 22-wide ones through the whole
// functor. Same residuals and Jacobians as the autodiff functor to rounding, for every camera model
// (tests/ceres/point_reprojection_cost_test.cc, which also runs ceres::GradientChecker).

#include <ceres/cost_function.h>

#include <Eigen/Core>

namespace plucker {

// nullptr for an unknown model id. `constant_intrinsics`, if given, must hold the model's parameters.
ceres::CostFunction* CreateAnalyticPointReprojectionCost(int model_id, const Eigen::Vector2d& observed,
                                                         const double* constant_intrinsics = nullptr);

}  // namespace plucker
