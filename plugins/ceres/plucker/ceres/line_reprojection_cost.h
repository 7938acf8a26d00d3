#pragma once

// The line reprojection residual of LineReprojectionCost<CameraModel> (cost_functions.h) as a
// ceres::CostFunction with analytic Jacobians, in the parameter layouts plucker uses. Same residuals, same
// conventions (pose cam_from_world, Hamilton quaternion w first; the line block is the orthonormal
// representation of the line in a LineAnchor frame; residuals are the signed perpendicular distances of
// the two observed endpoints to the projected line in the camera's ideal pinhole image, in pixels).
//
// Why not autodiff: the autodiff functor carries 16-wide Jets through ~110 operations (two quaternion
// rotations, the orthonormal-to-Plücker conversion, the pixel normalisation) and differentiates every
// block, constant ones included. Here the chain is written out: the image line l = R·m_w + t × R·d_w is
// linear in the line's world coordinates and in t, and its derivatives in the quaternions are small
// closed forms; the residual's derivative in l is two lines. Only the undistortion of the endpoints (when
// the intrinsics are free and the model distorts) still uses a small Jet, through the model's
// ImgFromCam (the implicit-function derivative of cost_functions.h).
//
// Layouts (parameter blocks, in order):
//   kRotationTranslation — rotation (4), translation (3), line (5), intrinsics (kNumParams): exactly
//                          LineReprojectionCost's, what CreateLineReprojectionCost returns;
//   kPose                — pose (7: q_w, q_x, q_y, q_z, t_x, t_y, t_z), line (5), intrinsics; the bundle
//                          adjuster's layout (one block per image, ceres::ProductManifold of
//                          QuaternionManifold and EuclideanManifold<3>).
// With `constant_intrinsics` (non-null) the intrinsics block is dropped from the layout: the intrinsics
// are copied and the endpoints are normalised (undistorted) once, at construction.
//
// Checked against ceres::GradientChecker and against the autodiff functor for every camera model
// (tests/ceres/line_reprojection_cost_test.cc).

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "plucker/ceres/cost_functions.h"

namespace plucker {

enum class PoseLayout { kRotationTranslation, kPose };

constexpr int kPoseBlockSize = 7;  // q_w, q_x, q_y, q_z, t_x, t_y, t_z

// nullptr for an unknown model id. `constant_intrinsics`, if given, must hold the model's parameters.
ceres::CostFunction* CreateAnalyticLineReprojectionCost(int model_id, PoseLayout layout,
                                                        const Eigen::Vector2d& endpoint1,
                                                        const Eigen::Vector2d& endpoint2, double weight = 1.0,
                                                        const LineAnchor& anchor = LineAnchor(),
                                                        const double* constant_intrinsics = nullptr);

namespace internal {

// l = R(q)·m_w + t × R(q)·d_w for (m_w, d_w) = the anchored line in the world frame, with the
// derivatives of l in q (3×4, ambient, exact also off the unit sphere for ceres::UnitQuaternionRotatePoint's
// formula), t (3×3) and the line block x (3×5). Any Jacobian pointer may be null.
void LineImageWithJacobians(const double* q, const double* t, const double* x, const LineAnchor& anchor, double* l,
                            double* dl_dq, double* dl_dt, double* dl_dx);

}  // namespace internal
}  // namespace plucker
