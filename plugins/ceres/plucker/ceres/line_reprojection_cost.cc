#include "plucker/ceres/line_reprojection_cost.h"

#include "plucker/ceres/rotation_jacobians.h"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <array>
#include <cmath>

namespace plucker {
namespace internal {
namespace {

using Matrix3 = Eigen::Matrix3d;
using RowMatrix34 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;
using RowMatrix35 = Eigen::Matrix<double, 3, 5, Eigen::RowMajor>;
using RowMatrix33 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Matrix3 Skew(const Eigen::Vector3d& v) { return SkewMatrix(v); }

}  // namespace

void LineImageWithJacobians(const double* q, const double* t, const double* x, const LineAnchor& anchor, double* l_out,
                            double* dl_dq_out, double* dl_dt_out, double* dl_dx_out) {
  // The line block: L = (cos θ · c₀(p) / |p|², sin θ · c₁(p) / |p|²), p = (w, a, b, c) the line's quaternion,
  // c₀, c₁ the first two columns of its (unnormalised) rotation matrix (orthonormal_line_manifold.h).
  const double w = x[0], a = x[1], b = x[2], c = x[3];
  const double n2 = w * w + a * a + b * b + c * c;
  const double inv_n2 = 1.0 / n2;
  const double cos_t = std::cos(x[4]), sin_t = std::sin(x[4]);
  const Eigen::Vector3d c0(w * w + a * a - b * b - c * c, 2.0 * (a * b + w * c), 2.0 * (a * c - w * b));
  const Eigen::Vector3d c1(2.0 * (a * b - w * c), w * w - a * a + b * b - c * c, 2.0 * (b * c + w * a));
  const Eigen::Vector3d m = cos_t * inv_n2 * c0;
  const Eigen::Vector3d d = sin_t * inv_n2 * c1;
  // World frame (LineAnchor): m_w = s·m + o × d, d_w = d. Camera frame: l = R m_w + t × R d_w.
  const Eigen::Vector3d o = anchor.origin;
  const Eigen::Vector3d m_w = anchor.scale * m + o.cross(d);
  const Matrix3 R = RotationOfFormula(q);
  const Eigen::Vector3d t_vec(t[0], t[1], t[2]);
  const Eigen::Vector3d rd = R * d;
  Eigen::Map<Eigen::Vector3d> l(l_out);
  l = R * m_w + t_vec.cross(rd);

  const Matrix3 t_skew = Skew(t_vec);
  if (dl_dq_out != nullptr) {
    Eigen::Map<RowMatrix34> dl_dq(dl_dq_out);
    dl_dq = RotateDerivative(q, m_w) + t_skew * RotateDerivative(q, d);
  }
  if (dl_dt_out != nullptr) {
    Eigen::Map<RowMatrix33> dl_dt(dl_dt_out);
    dl_dt = -Skew(rd);
  }
  if (dl_dx_out != nullptr) {
    // dL/dx: the quaternion part (through c₀, c₁ and 1/|p|²) and the angle.
    Eigen::Matrix<double, 3, 4> dc0, dc1;
    dc0 << 2 * w, 2 * a, -2 * b, -2 * c,  //
        2 * c, 2 * b, 2 * a, 2 * w,       //
        -2 * b, 2 * c, -2 * w, 2 * a;
    dc1 << -2 * c, 2 * b, 2 * a, -2 * w,  //
        2 * w, -2 * a, 2 * b, -2 * c,     //
        2 * a, 2 * w, 2 * c, 2 * b;
    const Eigen::RowVector4d dn2(2 * w, 2 * a, 2 * b, 2 * c);
    Eigen::Matrix<double, 3, 5> dm, dd;
    dm.leftCols<4>() = cos_t * inv_n2 * (dc0 - inv_n2 * c0 * dn2);
    dm.col(4) = -sin_t * inv_n2 * c0;
    dd.leftCols<4>() = sin_t * inv_n2 * (dc1 - inv_n2 * c1 * dn2);
    dd.col(4) = cos_t * inv_n2 * c1;
    // dl/dm = s·R, dl/dd = R·[o]× + [t]×·R.
    Eigen::Map<RowMatrix35> dl_dx(dl_dx_out);
    dl_dx = (anchor.scale * R) * dm + (R * Skew(o) + t_skew * R) * dd;
  }
}

namespace {

// Normalised undistorted coordinates of an observed pixel and (if `d` is given) their derivatives in the
// intrinsics, d[0] = ∂u/∂params, d[1] = ∂v/∂params. The same value and derivative as
// NormalizedFromPixel (cost_functions.h): CamFromImg, then one Newton step on ImgFromCam.
template <typename CameraModel>
void NormalizeEndpoint(const double* params, const Eigen::Vector2d& pixel, double* u, double* v,
                       std::array<std::array<double, CameraModel::kNumParams>, 2>* d) {
  constexpr int kN = CameraModel::kNumParams;
  constexpr int kF = CameraModel::kNumFocal;
  if constexpr (IsPinholeModel<CameraModel>()) {
    const double inv_fx = 1.0 / params[0], inv_fy = 1.0 / params[kF - 1];
    *u = (pixel.x() - params[kF]) * inv_fx;
    *v = (pixel.y() - params[kF + 1]) * inv_fy;
    if (d != nullptr) {
      for (auto& row : *d) row.fill(0.0);
      (*d)[0][0] = -*u * inv_fx;
      (*d)[0][kF] = -inv_fx;
      (*d)[1][kF - 1] = -*v * inv_fy;
      (*d)[1][kF + 1] = -inv_fy;
    }
  } else {
    // Newton's method on ImgFromCam with a 2-wide Jet, from the undistorted pinhole guess, to 1e-12
    // (the final step below then lands at rounding level): ~5 cheap iterations where the model's
    // CamFromImg (central-difference Newton to 1e-16) costs several times more. CamFromImg remains the
    // fallback if this does not converge (far out in a fisheye image, say).
    bool converged = false;
    {
      using Jet2 = ceres::Jet<double, 2>;
      Jet2 params_jet2[kN];
      for (int i = 0; i < kN; ++i) params_jet2[i] = Jet2(params[i]);
      *u = (pixel.x() - params[kF]) / params[0];
      *v = (pixel.y() - params[kF + 1]) / params[kF - 1];
      for (int iteration = 0; iteration < 8 && !converged; ++iteration) {
        Jet2 x, y;
        CameraModel::ImgFromCam(params_jet2, Jet2(*u, 0), Jet2(*v, 1), Jet2(1.0), &x, &y);
        const double det = x.v(0) * y.v(1) - x.v(1) * y.v(0);
        const double rx = x.a - pixel.x(), ry = y.a - pixel.y();
        const double du = (y.v(1) * rx - x.v(1) * ry) / det;
        const double dv = (x.v(0) * ry - y.v(0) * rx) / det;
        if (!std::isfinite(du) || !std::isfinite(dv)) break;
        *u -= du;
        *v -= dv;
        converged = du * du + dv * dv < 1e-24;
      }
    }
    double w0;
    if (!converged) CameraModel::CamFromImg(params, pixel.x(), pixel.y(), u, v, &w0);
    // ImgFromCam at (u, v) with derivatives in (u, v) and the intrinsics.
    using Jet = ceres::Jet<double, 2 + kN>;
    Jet params_jet[kN];
    for (int i = 0; i < kN; ++i) params_jet[i] = Jet(params[i], 2 + i);
    Jet x, y;
    CameraModel::ImgFromCam(params_jet, Jet(*u, 0), Jet(*v, 1), Jet(1.0), &x, &y);
    Eigen::Matrix2d J;
    J << x.v(0), x.v(1), y.v(0), y.v(1);
    const Eigen::Matrix2d J_inv = J.inverse();
    const double rx = x.a - pixel.x(), ry = y.a - pixel.y();
    *u -= J_inv(0, 0) * rx + J_inv(0, 1) * ry;
    *v -= J_inv(1, 0) * rx + J_inv(1, 1) * ry;
    if (d != nullptr) {
      for (int i = 0; i < kN; ++i) {
        (*d)[0][i] = -(J_inv(0, 0) * x.v(2 + i) + J_inv(0, 1) * y.v(2 + i));
        (*d)[1][i] = -(J_inv(1, 0) * x.v(2 + i) + J_inv(1, 1) * y.v(2 + i));
      }
    }
  }
}

template <typename CameraModel>
class AnalyticLineReprojectionCost final : public ceres::CostFunction {
 public:
  static constexpr int kNumParams = CameraModel::kNumParams;
  static constexpr int kNumFocal = CameraModel::kNumFocal;

  AnalyticLineReprojectionCost(PoseLayout layout, const Eigen::Vector2d& endpoint1, const Eigen::Vector2d& endpoint2,
                               double weight, const LineAnchor& anchor, const double* constant_intrinsics)
      : split_pose_(layout == PoseLayout::kRotationTranslation),
        constant_intrinsics_(constant_intrinsics != nullptr),
        weight_(weight),
        anchor_(anchor),
        endpoints_{endpoint1, endpoint2} {
    set_num_residuals(2);
    std::vector<int32_t>* sizes = mutable_parameter_block_sizes();
    if (split_pose_) {
      sizes->push_back(4);
      sizes->push_back(3);
    } else {
      sizes->push_back(kPoseBlockSize);
    }
    sizes->push_back(kOrthonormalLineAmbientSize);
    if (constant_intrinsics_) {
      fx_ = constant_intrinsics[0];
      fy_ = constant_intrinsics[kNumFocal - 1];
      for (int k = 0; k < 2; ++k) {
        NormalizeEndpoint<CameraModel>(constant_intrinsics, endpoints_[k], &normalized_[k].x(), &normalized_[k].y(),
                                       nullptr);
      }
    } else {
      sizes->push_back(kNumParams);
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int line_block = split_pose_ ? 2 : 1;
    const double* q = parameters[0];
    const double* t = split_pose_ ? parameters[1] : parameters[0] + 4;
    const double* x = parameters[line_block];
    const double* params = constant_intrinsics_ ? nullptr : parameters[line_block + 1];
    double* J_pose = jacobians != nullptr ? jacobians[0] : nullptr;
    double* J_translation = jacobians != nullptr && split_pose_ ? jacobians[1] : nullptr;
    double* J_line = jacobians != nullptr ? jacobians[line_block] : nullptr;
    double* J_params = jacobians != nullptr && !constant_intrinsics_ ? jacobians[line_block + 1] : nullptr;
    const bool want_t = split_pose_ ? J_translation != nullptr : J_pose != nullptr;

    double l[3], dl_dq[12], dl_dt[9], dl_dx[15];
    LineImageWithJacobians(q, t, x, anchor_, l, J_pose != nullptr ? dl_dq : nullptr, want_t ? dl_dt : nullptr,
                           J_line != nullptr ? dl_dx : nullptr);
    const double fx = constant_intrinsics_ ? fx_ : params[0];
    const double fy = constant_intrinsics_ ? fy_ : params[kNumFocal - 1];
    // Reciprocals once: divisions were the largest part of this function's time.
    const double inv_fx = 1.0 / fx, inv_fy = 1.0 / fy;
    // Unit normal in the pinhole pixel image: K⁻ᵀl has the normal (l₀/fx, l₁/fy).
    const double n0 = l[0] * inv_fx, n1 = l[1] * inv_fy;
    const double norm2 = n0 * n0 + n1 * n1;
    if (!(norm2 > 0.0)) return false;  // the line passes through the centre
    const double inv_norm2 = 1.0 / norm2;
    const double scale = weight_ * std::sqrt(inv_norm2);
    const double kx = n0 * inv_fx * inv_norm2, ky = n1 * inv_fy * inv_norm2;

    for (int k = 0; k < 2; ++k) {
      double u, v;
      std::array<std::array<double, kNumParams>, 2> duv{};
      if (constant_intrinsics_) {
        u = normalized_[k].x();
        v = normalized_[k].y();
      } else {
        NormalizeEndpoint<CameraModel>(params, endpoints_[k], &u, &v, J_params != nullptr ? &duv : nullptr);
      }
      double g[3];  // ∂r/∂l
      double* J_params_row = J_params != nullptr ? J_params + k * kNumParams : nullptr;
      if (!IsPinholeModel<CameraModel>() && !constant_intrinsics_) {
        residuals[k] = DistanceInImage(params, k, u, v, duv, l, jacobians != nullptr ? g : nullptr, J_params_row);
      } else {
        const double e = l[0] * u + l[1] * v + l[2];
        residuals[k] = scale * e;
        // ∂r/∂l = scale·(u − e·n0/(fx|n|²), v − e·n1/(fy|n|²), 1).
        g[0] = scale * (u - e * kx);
        g[1] = scale * (v - e * ky);
        g[2] = scale;
        if (J_params_row != nullptr) {
          // Through the endpoint's normalisation, and through the focal lengths in the normal's length:
          // ∂r/∂fx = r·n0²/(fx·|n|²), ∂r/∂fy = r·n1²/(fy·|n|²).
          const double ru = scale * l[0], rv = scale * l[1];
          for (int i = 0; i < kNumParams; ++i) J_params_row[i] = ru * duv[0][i] + rv * duv[1][i];
          J_params_row[0] += residuals[k] * n0 * kx;
          J_params_row[kNumFocal - 1] += residuals[k] * n1 * ky;
        }
      }
      if (jacobians == nullptr) continue;
      if (J_pose != nullptr) {
        double* row = J_pose + k * (split_pose_ ? 4 : kPoseBlockSize);
        for (int i = 0; i < 4; ++i) row[i] = g[0] * dl_dq[i] + g[1] * dl_dq[4 + i] + g[2] * dl_dq[8 + i];
        if (!split_pose_) {
          for (int i = 0; i < 3; ++i) row[4 + i] = g[0] * dl_dt[i] + g[1] * dl_dt[3 + i] + g[2] * dl_dt[6 + i];
        }
      }
      if (J_translation != nullptr) {
        double* row = J_translation + k * 3;
        for (int i = 0; i < 3; ++i) row[i] = g[0] * dl_dt[i] + g[1] * dl_dt[3 + i] + g[2] * dl_dt[6 + i];
      }
      if (J_line != nullptr) {
        double* row = J_line + k * kOrthonormalLineAmbientSize;
        for (int i = 0; i < 5; ++i) row[i] = g[0] * dl_dx[i] + g[1] * dl_dx[5 + i] + g[2] * dl_dx[10 + i];
      }
    }
    return true;
  }

 private:
  // Under distortion with free intrinsics: the weighted distance in the image (DistortedLineDistance,
  // cost_functions.h) of endpoint k, at normalised (u, v) with derivatives `duv` in the intrinsics, and
  // if wanted its derivatives in l (`dr_dl`, 3) and the intrinsics (`dr_dparams`, kNumParams), from one
  // Jet pass.
  double DistanceInImage(const double* params, int k, double u, double v,
                         const std::array<std::array<double, kNumParams>, 2>& duv, const double* l, double* dr_dl,
                         double* dr_dparams) const {
    using Jet = ceres::Jet<double, 3 + kNumParams>;
    Jet l_jet[3], params_jet[kNumParams];
    for (int i = 0; i < 3; ++i) l_jet[i] = Jet(l[i], i);
    for (int i = 0; i < kNumParams; ++i) params_jet[i] = Jet(params[i], 3 + i);
    Jet u_jet(u), v_jet(v);
    if (dr_dparams != nullptr) {
      for (int i = 0; i < kNumParams; ++i) {
        u_jet.v(3 + i) = duv[0][i];
        v_jet.v(3 + i) = duv[1][i];
      }
    }
    const Jet r = DistortedLineDistance<CameraModel>(params_jet, endpoints_[k], u_jet, v_jet, l_jet);
    if (dr_dl != nullptr) {
      for (int i = 0; i < 3; ++i) dr_dl[i] = weight_ * r.v(i);
    }
    if (dr_dparams != nullptr) {
      for (int i = 0; i < kNumParams; ++i) dr_dparams[i] = weight_ * r.v(3 + i);
    }
    return weight_ * r.a;
  }

  bool split_pose_;
  bool constant_intrinsics_;
  double weight_;
  LineAnchor anchor_;
  Eigen::Vector2d endpoints_[2];
  Eigen::Vector2d normalized_[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // constant intrinsics only
  double fx_ = 0.0, fy_ = 0.0;
};

}  // namespace
}  // namespace internal

ceres::CostFunction* CreateAnalyticLineReprojectionCost(int model_id, PoseLayout layout,
                                                        const Eigen::Vector2d& endpoint1,
                                                        const Eigen::Vector2d& endpoint2, double weight,
                                                        const LineAnchor& anchor, const double* constant_intrinsics) {
  switch (model_id) {
#define PLUCKER_ANALYTIC_LINE_CASE(Model)                                                                          \
  case colmap::Model::kModelId:                                                                                    \
    return new internal::AnalyticLineReprojectionCost<colmap::Model>(layout, endpoint1, endpoint2, weight, anchor, \
                                                                     constant_intrinsics);
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_ANALYTIC_LINE_CASE)
#undef PLUCKER_ANALYTIC_LINE_CASE
    default: return nullptr;
  }
}

}  // namespace plucker
