#pragma once

// Cost functors for points and lines, templated for ceres::AutoDiffCostFunction.
//
// Conventions:
//  - Pose: COLMAP's cam_from_world as two parameter blocks, the rotation quaternion (w, x, y, z) (4,
//    use ceres::QuaternionManifold) and the translation (3): X_cam = R(q)·X_world + t. The functors
//    rotate with ceres::UnitQuaternionRotatePoint, so keep q at unit norm (the manifold does).
//  - Intrinsics: one block with the COLMAP model's parameters (plucker/colmap/sensor/camera_models.h), pixels
//    with COLMAP's origin (upper-left image corner, first pixel centre at (0.5, 0.5)).
//  - Lines: one block of 5, the orthonormal representation (orthonormal_line_manifold.h), of the line
//    in a per-line frame given by a LineAnchor (default: the world frame).
//  - Parameter block order of every pose functor: rotation, translation, point or line, intrinsics
//    (COLMAP's order). Residuals are in pixels.
//
// Line residuals under lens distortion: the signed distance, in pixels of the image itself, from each
// observed endpoint to the image of the 3D line, the curve that the camera's distortion makes of the
// straight projected line (DistortedLineDistance below). Why not the distance in the ideal pinhole
// image (undistort the endpoint, measure to the straight line): that distance differs from the image's
// at second order, by an amount that depends on the curve's curvature, so with noise its expected value
// depends on the distortion itself and a solve biases it. In a simulation (12 views, 200 lines,
// SIMPLE_RADIAL k = −0.05, poses held, f, principal point and k free, 0.5 px of noise) k came out
// biased towards 0 by ~σ² (on one scene from the endpoints alone at −0.010 to +0.034 over four seeds,
// for −0.05); measured in the image
// it is unbiased (docs/ceres.md, "Line residuals in the image"). The endpoint's undistortion is
// differentiated exactly with respect to the intrinsics: its normalised coordinates are first found in
// double precision with the model's CamFromImg, then one Newton step on ImgFromCam is taken in the Jet
// type, whose derivative is the implicit-function derivative. For the pinhole models the image is the
// pinhole image and the residual the perpendicular distance to the straight projected line. With the
// intrinsics held (the analytic cost's constant_intrinsics), the endpoints are undistorted once and the
// residual is the ideal-image distance: nothing there can move the distortion.
//
// The heavy instantiations (all models, with Jets) live in cost_functions.cc; use the Create* factories
// unless you need a functor directly.

#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <type_traits>

#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/geometry/plucker_line.h"
#include "plucker/types.h"

namespace plucker {

// The frame a line block is expressed in: X_world = scale·X_line + origin. Lines are parameterised in
// a frame in which their initial estimate is at distance 1 from the origin (θ = π/4), away from the
// rank drops of the orthonormal update at m = 0 and d = 0, and at the scale of the scene.
struct LineAnchor {
  double scale = 1.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

// An anchor for `line_in_world` (finite, d ≠ 0): origin at distance `scale` from the line, so that in the
// anchored frame the line is at distance 1. Choose scale ≈ the scene's size (e.g. the camera spread).
LineAnchor MakeLineAnchor(const PluckerLine& line_in_world, double scale);
// The line in the anchored frame (unit norm) and back.
PluckerLine LineInAnchorFrame(const PluckerLine& line_in_world, const LineAnchor& anchor);
PluckerLine LineInWorldFrame(const PluckerLine& line_in_anchor, const LineAnchor& anchor);

namespace internal {

inline double ScalarValue(double x) { return x; }
template <typename T, int N>
double ScalarValue(const ceres::Jet<T, N>& x) {
  return ScalarValue(x.a);
}

template <typename CameraModel>
constexpr bool IsPinholeModel() {
  return std::is_base_of_v<colmap::internal::PinholeFamilyModel<1>, CameraModel> ||
         std::is_base_of_v<colmap::internal::PinholeFamilyModel<2>, CameraModel>;
}

// By model id: true for the pinhole family (SIMPLE_PINHOLE, PINHOLE), whose pixels need no undistortion.
bool IsUndistortedModel(int model_id);

template <typename CameraModel, typename T>
void FocalLengths(const T* params, T* fx, T* fy) {
  *fx = params[0];
  *fy = CameraModel::kNumFocal == 1 ? params[0] : params[1];
}

// The point of the distorted image of a line nearest an observed pixel, in double precision. l: the line
// in normalised image coordinates (l0·u + l1·v + l2 = 0, (l0, l1) ≠ 0); (u, v): the pixel's normalised
// undistorted coordinates. The curve is ImgFromCam(foot + t·d), foot the point of the line nearest
// (u, v), d = (−l1, l0)/|(l0, l1)|; `t` minimises |ImgFromCam(foot + t·d) − pixel| (Gauss–Newton from
// t = 0, where the distance is already within the curve's second-order deviation), and `normal` is the
// curve's unit normal there, (T_y, −T_x)/|T| for its tangent T (for a pinhole camera: the line's own
// normal (l0, l1)/|(l0, l1)|).
template <typename CameraModel>
void NearestOnDistortedLine(const double* params, const Eigen::Vector2d& pixel, double u, double v, const double* l,
                            double* t, Eigen::Vector2d* normal) {
  using Jet1 = ceres::Jet<double, 1>;
  const double nn = l[0] * l[0] + l[1] * l[1];
  const double s = std::sqrt(nn);
  const double e = l[0] * u + l[1] * v + l[2];
  const double fu = u - e * l[0] / nn, fv = v - e * l[1] / nn;
  const double du = -l[1] / s, dv = l[0] / s;
  Jet1 params_jet[CameraModel::kNumParams];
  for (int i = 0; i < CameraModel::kNumParams; ++i) params_jet[i] = Jet1(params[i]);
  *t = 0.0;
  Eigen::Vector2d tangent(du, dv);
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Jet1 tt(*t, 0);
    Jet1 x, y;
    CameraModel::ImgFromCam(params_jet, Jet1(fu) + tt * du, Jet1(fv) + tt * dv, Jet1(1.0), &x, &y);
    tangent = Eigen::Vector2d(x.v(0), y.v(0));
    const double step = ((x.a - pixel.x()) * tangent.x() + (y.a - pixel.y()) * tangent.y()) / tangent.squaredNorm();
    if (!std::isfinite(step)) break;
    *t -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(*t))) break;
  }
  *normal = Eigen::Vector2d(tangent.y(), -tangent.x()).normalized();
}

// The signed distance, in image pixels, from `pixel` (normalised undistorted coordinates (u, v)) to the
// distorted image of the normalised line l: n·(pixel − ImgFromCam(foot + t·d)) with t and n from
// NearestOnDistortedLine, evaluated there in doubles and held constant in T. Its derivative is exact: at
// the nearest point the distance does not change with t (first order), and n is perpendicular to the
// offset, so n's own change does not enter either. Positive on the side the line's normal (l0, l1) points
// to, as l0·u + l1·v + l2.
template <typename CameraModel, typename T>
T DistortedLineDistance(const T* params, const Eigen::Vector2d& pixel, const T& u, const T& v, const T* l) {
  using std::sqrt;
  double params_value[CameraModel::kNumParams], l_value[3];
  for (int i = 0; i < CameraModel::kNumParams; ++i) params_value[i] = ScalarValue(params[i]);
  for (int i = 0; i < 3; ++i) l_value[i] = ScalarValue(l[i]);
  double t;
  Eigen::Vector2d n;
  NearestOnDistortedLine<CameraModel>(params_value, pixel, ScalarValue(u), ScalarValue(v), l_value, &t, &n);
  const T nn = l[0] * l[0] + l[1] * l[1];
  const T s = sqrt(nn);
  const T e = l[0] * u + l[1] * v + l[2];
  const T curve_u = u - e * l[0] / nn - T(t) * l[1] / s;
  const T curve_v = v - e * l[1] / nn + T(t) * l[0] / s;
  T x, y;
  CameraModel::ImgFromCam(params, curve_u, curve_v, T(1.0), &x, &y);
  return T(n.x()) * (T(pixel.x()) - x) + T(n.y()) * (T(pixel.y()) - y);
}

// Normalised undistorted coordinates (u, v) of the observed pixel, differentiable in the intrinsics
// (see the file comment).
template <typename CameraModel, typename T>
void NormalizedFromPixel(const T* params, const Eigen::Vector2d& pixel, T* u, T* v) {
  if constexpr (IsPinholeModel<CameraModel>()) {
    T fx, fy;
    FocalLengths<CameraModel>(params, &fx, &fy);
    const T& cx = params[CameraModel::kNumFocal];
    const T& cy = params[CameraModel::kNumFocal + 1];
    *u = (T(pixel.x()) - cx) / fx;
    *v = (T(pixel.y()) - cy) / fy;
  } else {
    double params_value[CameraModel::kNumParams];
    for (int i = 0; i < CameraModel::kNumParams; ++i) params_value[i] = ScalarValue(params[i]);
    double u0, v0, w0;
    CameraModel::CamFromImg(params_value, pixel.x(), pixel.y(), &u0, &v0, &w0);
    // ∂ImgFromCam/∂(u, v) at the solution, in doubles.
    using Jet2 = ceres::Jet<double, 2>;
    Jet2 params_jet[CameraModel::kNumParams];
    for (int i = 0; i < CameraModel::kNumParams; ++i) params_jet[i] = Jet2(params_value[i]);
    Jet2 xj, yj;
    CameraModel::ImgFromCam(params_jet, Jet2(u0, 0), Jet2(v0, 1), Jet2(1.0), &xj, &yj);
    Eigen::Matrix2d J;
    J << xj.v(0), xj.v(1), yj.v(0), yj.v(1);
    const Eigen::Matrix2d J_inv = J.inverse();
    // One Newton step in T: value unchanged (to rounding), derivative −J⁻¹·∂ImgFromCam/∂params.
    T x, y;
    CameraModel::ImgFromCam(params, T(u0), T(v0), T(1.0), &x, &y);
    const T rx = x - T(pixel.x());
    const T ry = y - T(pixel.y());
    *u = T(u0) - (J_inv(0, 0) * rx + J_inv(0, 1) * ry);
    *v = T(v0) - (J_inv(1, 0) * rx + J_inv(1, 1) * ry);
  }
}

// The line's moment in the camera frame (the normal of the plane through the centre and the line),
// which is the line's image in normalised coordinates.
template <typename T>
void LineImageInCam(const T* cam_from_world_rotation, const T* cam_from_world_translation, const T* line,
                    const LineAnchor& anchor, T* image_line) {
  T L[6];
  OrthonormalToPlucker(line, L);
  // World frame: d_w = d, m_w = s·m + o × d.
  const T o[3] = {T(anchor.origin.x()), T(anchor.origin.y()), T(anchor.origin.z())};
  T o_cross_d[3];
  ceres::CrossProduct(o, L + 3, o_cross_d);
  const T m_world[3] = {T(anchor.scale) * L[0] + o_cross_d[0], T(anchor.scale) * L[1] + o_cross_d[1],
                        T(anchor.scale) * L[2] + o_cross_d[2]};
  // Camera frame: d_c = R d_w, m_c = R m_w + t × d_c.
  T d_cam[3], m_rot[3], t_cross_d[3];
  ceres::UnitQuaternionRotatePoint(cam_from_world_rotation, L + 3, d_cam);
  ceres::UnitQuaternionRotatePoint(cam_from_world_rotation, m_world, m_rot);
  ceres::CrossProduct(cam_from_world_translation, d_cam, t_cross_d);
  for (int i = 0; i < 3; ++i) image_line[i] = m_rot[i] + t_cross_d[i];
}

}  // namespace internal

// Point reprojection: residual = ImgFromCam(R·X + t) − observed, pixels (2 residuals).
// Blocks: rotation (4), translation (3), point (3, world), intrinsics (CameraModel::kNumParams).
template <typename CameraModel>
class PointReprojectionCost {
 public:
  explicit PointReprojectionCost(const Eigen::Vector2d& observed) : observed_(observed) {}

  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* point, const T* params, T* residuals) const {
    T p[3];
    ceres::UnitQuaternionRotatePoint(rotation, point, p);
    p[0] += translation[0];
    p[1] += translation[1];
    p[2] += translation[2];
    T x, y;
    CameraModel::ImgFromCam(params, p[0], p[1], p[2], &x, &y);
    residuals[0] = x - T(observed_.x());
    residuals[1] = y - T(observed_.y());
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed) {
    return new ceres::AutoDiffCostFunction<PointReprojectionCost, 2, 4, 3, 3, CameraModel::kNumParams>(
        new PointReprojectionCost(observed));
  }

 private:
  Eigen::Vector2d observed_;
};

// Point reprojection with the pose as one block (the bundle adjuster's layout):
// pose = (q_w, q_x, q_y, q_z, t_x, t_y, t_z), cam_from_world, for ceres::ProductManifold<
// QuaternionManifold, EuclideanManifold<3>>. Blocks: pose (7), point (3), intrinsics. Same residual as
// PointReprojectionCost.
template <typename CameraModel>
class PosePointReprojectionCost {
 public:
  explicit PosePointReprojectionCost(const Eigen::Vector2d& observed) : observed_(observed) {}

  template <typename T>
  bool operator()(const T* pose, const T* point, const T* params, T* residuals) const {
    return PointReprojectionCost<CameraModel>(observed_)(pose, pose + 4, point, params, residuals);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed) {
    return new ceres::AutoDiffCostFunction<PosePointReprojectionCost, 2, 7, 3, CameraModel::kNumParams>(
        new PosePointReprojectionCost(observed));
  }

 private:
  Eigen::Vector2d observed_;
};

// The same with constant intrinsics held by the functor (blocks: pose (7), point (3)): narrower Jets when
// the intrinsics are not refined.
template <typename CameraModel>
class FixedIntrinsicsPointReprojectionCost {
 public:
  FixedIntrinsicsPointReprojectionCost(const Eigen::Vector2d& observed, const double* params) : observed_(observed) {
    for (int i = 0; i < CameraModel::kNumParams; ++i) params_[i] = params[i];
  }

  template <typename T>
  bool operator()(const T* pose, const T* point, T* residuals) const {
    T params[CameraModel::kNumParams];
    for (int i = 0; i < CameraModel::kNumParams; ++i) params[i] = T(params_[i]);
    return PointReprojectionCost<CameraModel>(observed_)(pose, pose + 4, point, params, residuals);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed, const double* params) {
    return new ceres::AutoDiffCostFunction<FixedIntrinsicsPointReprojectionCost, 2, 7, 3>(
        new FixedIntrinsicsPointReprojectionCost(observed, params));
  }

 private:
  Eigen::Vector2d observed_;
  double params_[CameraModel::kNumParams];
};

// Line reprojection: the signed distances of the observed segment's two endpoints to the image of the
// line, in image pixels (see the file comment: under distortion the image of the line is a curve), times `weight`
// (2 residuals). The sign follows the image line's orientation; only |r| has a meaning.
// Blocks: rotation (4), translation (3), line (5, orthonormal, in `anchor`'s frame), intrinsics.
template <typename CameraModel>
class LineReprojectionCost {
 public:
  LineReprojectionCost(const Eigen::Vector2d& endpoint1, const Eigen::Vector2d& endpoint2, double weight = 1.0,
                       const LineAnchor& anchor = LineAnchor())
      : endpoint1_(endpoint1), endpoint2_(endpoint2), weight_(weight), anchor_(anchor) {}

  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* line, const T* params, T* residuals) const {
    using std::sqrt;
    T l[3];
    internal::LineImageInCam(rotation, translation, line, anchor_, l);
    T fx, fy;
    internal::FocalLengths<CameraModel>(params, &fx, &fy);
    // Unit normal in the pinhole pixel image: K⁻ᵀl has the normal (l₀/fx, l₁/fy).
    const T nx = l[0] / fx;
    const T ny = l[1] / fy;
    const T normal_norm = sqrt(nx * nx + ny * ny);
    if (!(internal::ScalarValue(normal_norm) > 0.0)) return false;  // the line passes through the centre
    const T scale = T(weight_) / normal_norm;
    const Eigen::Vector2d* endpoints[2] = {&endpoint1_, &endpoint2_};
    for (int k = 0; k < 2; ++k) {
      T u, v;
      internal::NormalizedFromPixel<CameraModel>(params, *endpoints[k], &u, &v);
      if constexpr (internal::IsPinholeModel<CameraModel>()) {
        residuals[k] = scale * (l[0] * u + l[1] * v + l[2]);
      } else {
        residuals[k] = T(weight_) * internal::DistortedLineDistance<CameraModel>(params, *endpoints[k], u, v, l);
      }
    }
    return true;
  }

  // Analytic Jacobians (line_reprojection_cost.h), the same blocks and residuals as this functor.
  static ceres::CostFunction* Create(const Eigen::Vector2d& endpoint1, const Eigen::Vector2d& endpoint2,
                                     double weight = 1.0, const LineAnchor& anchor = LineAnchor());
  // The functor under ceres::AutoDiffCostFunction (the reference the analytic version is tested against).
  static ceres::CostFunction* CreateAutoDiff(const Eigen::Vector2d& endpoint1, const Eigen::Vector2d& endpoint2,
                                             double weight = 1.0, const LineAnchor& anchor = LineAnchor()) {
    return new ceres::AutoDiffCostFunction<LineReprojectionCost, 2, 4, 3, kOrthonormalLineAmbientSize,
                                           CameraModel::kNumParams>(
        new LineReprojectionCost(endpoint1, endpoint2, weight, anchor));
  }

 private:
  Eigen::Vector2d endpoint1_;
  Eigen::Vector2d endpoint2_;
  double weight_;
  LineAnchor anchor_;
};

// Line reprojection for a fixed general projective camera (plucker/geometry/projective_camera.h): the
// signed distance, in the camera's pixels, of one measured point to the image line l = 𝓛·L, where 𝓛 is
// the 3×6 line projection matrix of P in the line block's frame (LineProjectionMatrix(P·T) for
// X = T·X_frame). One residual. Block: line (5, orthonormal). Used by ML triangulation.
class GeneralCameraLineCost {
 public:
  GeneralCameraLineCost(const Matrix36d& line_projection, const Eigen::Vector2d& point, double weight = 1.0)
      : line_projection_(line_projection), point_(point), weight_(weight) {}

  template <typename T>
  bool operator()(const T* line, T* residual) const {
    using std::sqrt;
    T L[6];
    OrthonormalToPlucker(line, L);
    T l[3];
    for (int r = 0; r < 3; ++r) {
      l[r] = T(0);
      for (int c = 0; c < 6; ++c) l[r] += T(line_projection_(r, c)) * L[c];
    }
    const T normal_norm = sqrt(l[0] * l[0] + l[1] * l[1]);
    if (!(internal::ScalarValue(normal_norm) > 0.0)) return false;
    residual[0] = T(weight_) * (l[0] * T(point_.x()) + l[1] * T(point_.y()) + l[2]) / normal_norm;
    return true;
  }

  static ceres::CostFunction* Create(const Matrix36d& line_projection, const Eigen::Vector2d& point,
                                     double weight = 1.0) {
    return new ceres::AutoDiffCostFunction<GeneralCameraLineCost, 1, kOrthonormalLineAmbientSize>(
        new GeneralCameraLineCost(line_projection, point, weight));
  }

 private:
  Matrix36d line_projection_;
  Eigen::Vector2d point_;
  double weight_;
};

// The algebraic line cost of plucker/triangulation/algebraic_line_problem.h, LᵀAL for the unit line L
// of the block (in the track's normalised frame), written as |C·L|² with CᵀC = A (6 residuals), so that
// the Ceres cost ½|r|² is half the algebraic cost. For comparison with the geometric cost.
class AlgebraicLineCost {
 public:
  // A must be symmetric positive semidefinite (negative eigenvalues from rounding are clamped to 0).
  explicit AlgebraicLineCost(const Matrix6d& A);

  template <typename T>
  bool operator()(const T* line, T* residuals) const {
    T L[6];
    OrthonormalToPlucker(line, L);
    for (int r = 0; r < 6; ++r) {
      residuals[r] = T(0);
      for (int c = 0; c < 6; ++c) residuals[r] += T(sqrt_A_(r, c)) * L[c];
    }
    return true;
  }

  static ceres::CostFunction* Create(const Matrix6d& A) {
    return new ceres::AutoDiffCostFunction<AlgebraicLineCost, 6, kOrthonormalLineAmbientSize>(new AlgebraicLineCost(A));
  }

 private:
  Matrix6d sqrt_A_;
};

// Factories by COLMAP model id (all 11 models). nullptr for an unknown id. The caller owns the result
// (or hands it to a ceres::Problem). CreateLineReprojectionCost has analytic Jacobians
// (line_reprojection_cost.h); CreateAutoDiffLineReprojectionCost is the autodiff functor.
ceres::CostFunction* CreatePointReprojectionCost(int model_id, const Eigen::Vector2d& observed);
ceres::CostFunction* CreateLineReprojectionCost(int model_id, const Eigen::Vector2d& endpoint1,
                                                const Eigen::Vector2d& endpoint2, double weight = 1.0,
                                                const LineAnchor& anchor = LineAnchor());
ceres::CostFunction* CreateAutoDiffLineReprojectionCost(int model_id, const Eigen::Vector2d& endpoint1,
                                                        const Eigen::Vector2d& endpoint2, double weight = 1.0,
                                                        const LineAnchor& anchor = LineAnchor());
// The pose-block layout (pose (7), point (3), intrinsics), or (pose, point) with `constant_intrinsics`
// (the model's parameters, copied).
ceres::CostFunction* CreatePosePointReprojectionCost(int model_id, const Eigen::Vector2d& observed,
                                                     const double* constant_intrinsics = nullptr);

}  // namespace plucker
