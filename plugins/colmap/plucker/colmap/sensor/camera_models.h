#pragma once

// The 11 camera models of COLMAP 3.8, with COLMAP's ids, names, parameter orders and formulas, so that
// a model written by COLMAP projects here exactly as it does in COLMAP.
//
// Conventions (COLMAP's):
//  - Camera frame: x right, y down, z forward (the viewing direction). A point in the camera frame is
//    (u, v, w); the normalised image plane is w = 1.
//  - Pixel coordinates have their origin at the upper-left corner of the image: the centre of the first
//    pixel is (0.5, 0.5) and the principal point of a centred camera is (width / 2, height / 2).
//  - ImgFromCam<T> maps (u, v, w) to pixels (x, y). It is templated on the scalar so that it can be
//    differentiated with ceres::Jet; it uses unqualified sqrt/atan/tan/... so that Jets find theirs.
//  - CamFromImg maps pixels back to the normalised plane (u, v, 1). Models with a polynomial
//    distortion invert it by Newton iteration (as COLMAP does); FOV has a closed-form inverse.
//
// Adding a model: write its struct below and add it to PLUCKER_COLMAP_CAMERA_MODELS. Nothing else.
//
// Known COLMAP quirks reproduced on purpose (so that projections agree with COLMAP's):
//  - FOV's projection with omega² < 1e-4 uses, for the distortion, the same second-order series as
//    COLMAP's undistortion (it should have the opposite sign), and near the principal point
//    (radius² < 1e-4, normalised) second-order series in the radius (~1e-9 relative off the closed form).
//    ImgFromCam reproduces these formulas; CamFromImg starts from COLMAP's undistortion and refines it
//    to the exact inverse of ImgFromCam, so that unproject∘project round-trips to ~1e-13 px, where
//    COLMAP's own pair disagrees by up to ~1e-8 px near the principal point (and by ~omega² for tiny
//    omega). At the series boundary ImgFromCam jumps by ~1e-8 px; pixels inside that gap have no exact
//    preimage and come back within the jump.

#include <Eigen/Core>
#include <Eigen/LU>  // Matrix2d::inverse
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace plucker {
namespace colmap {

namespace internal {

// Parameter layouts: one focal length (f, cx, cy, extra...) or two (fx, fy, cx, cy, extra...).
template <int kNumFocal, typename T>
void NormalizedToPixel(const T* params, const T& u, const T& v, T* x, T* y) {
  if constexpr (kNumFocal == 1) {
    *x = params[0] * u + params[1];
    *y = params[0] * v + params[2];
  } else {
    *x = params[0] * u + params[2];
    *y = params[1] * v + params[3];
  }
}

template <int kNumFocal>
void PixelToNormalized(const double* params, double x, double y, double* u, double* v) {
  if constexpr (kNumFocal == 1) {
    *u = (x - params[1]) / params[0];
    *v = (y - params[2]) / params[0];
  } else {
    *u = (x - params[2]) / params[0];
    *v = (y - params[3]) / params[1];
  }
}

// Solves p + Distortion(p) = p0 for p by Newton's method, starting at p0. The Jacobian comes from
// central differences like COLMAP's, but we iterate to convergence at double precision, so the result
// inverts ImgFromCam to ~1e-13 px. COLMAP 3.8 stops once a step's squared norm is below 1e-10
// (normalised units), which leaves its own unprojection up to ~1e-8 px from the exact inverse (measured
// on the test cameras); ours and COLMAP's therefore agree to ~1e-8 px, not better.
template <typename Model>
void IterativeUndistortion(const double* extra_params, double* u, double* v) {
  constexpr int kMaxIterations = 100;
  constexpr double kRelativeStep = 1e-6;
  constexpr double kMinStepSquaredNorm = 1e-32;
  const Eigen::Vector2d target(*u, *v);
  Eigen::Vector2d p = target;
  auto distortion = [extra_params](const Eigen::Vector2d& q) {
    Eigen::Vector2d d;
    Model::Distortion(extra_params, q(0), q(1), &d(0), &d(1));
    return d;
  };
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    Eigen::Matrix2d jacobian = Eigen::Matrix2d::Identity();
    for (int k = 0; k < 2; ++k) {
      const double h = std::max(std::numeric_limits<double>::epsilon(), std::abs(kRelativeStep * p(k)));
      Eigen::Vector2d forward = p;
      Eigen::Vector2d backward = p;
      forward(k) += h;
      backward(k) -= h;
      jacobian.col(k) += (distortion(forward) - distortion(backward)) / (2.0 * h);
    }
    const Eigen::Vector2d residual = p + distortion(p) - target;
    const Eigen::Vector2d step = jacobian.inverse() * residual;
    p -= step;
    if (!(step.squaredNorm() >= kMinStepSquaredNorm)) break;  // also stops on NaN
  }
  *u = p(0);
  *v = p(1);
}

// Models of the form pixel = K · (p + Distortion(p)), p = (u/w, v/w): everything but FOV and
// THIN_PRISM_FISHEYE. Derived supplies Distortion<T>(extra, u, v, du, dv).
template <typename Derived, int kFocal>
struct DistortedCameraModel {
  static constexpr int kNumFocal = kFocal;
  static constexpr int kExtraOffset = kFocal + 2;

  template <typename T>
  static void ImgFromCam(const T* params, const T& u, const T& v, const T& w, T* x, T* y) {
    const T un = u / w;
    const T vn = v / w;
    T du, dv;
    Derived::Distortion(params + kExtraOffset, un, vn, &du, &dv);
    NormalizedToPixel<kFocal>(params, T(un + du), T(vn + dv), x, y);
  }

  static void CamFromImg(const double* params, double x, double y, double* u, double* v, double* w) {
    PixelToNormalized<kFocal>(params, x, y, u, v);
    *w = 1.0;
    IterativeUndistortion<Derived>(params + kExtraOffset, u, v);
  }
};

// Models without distortion.
template <int kFocal>
struct PinholeFamilyModel {
  static constexpr int kNumFocal = kFocal;
  template <typename T>
  static void ImgFromCam(const T* params, const T& u, const T& v, const T& w, T* x, T* y) {
    NormalizedToPixel<kFocal>(params, T(u / w), T(v / w), x, y);
  }
  static void CamFromImg(const double* params, double x, double y, double* u, double* v, double* w) {
    PixelToNormalized<kFocal>(params, x, y, u, v);
    *w = 1.0;
  }
};

// The equidistant fisheye mapping shared by the *_FISHEYE models: the radius r = |p| becomes the
// polynomial θ·(1 + k1 θ² + k2 θ⁴ + ...) of the incidence angle θ = atan(r). `poly` is that polynomial
// in θ² minus its constant term.
template <typename T, typename Poly>
void FisheyeDistortion(const T& u, const T& v, Poly poly, T* du, T* dv) {
  using std::atan;
  using std::sqrt;
  const T r = sqrt(u * u + v * v);
  if (r > T(std::numeric_limits<double>::epsilon())) {
    const T theta = atan(r);
    const T theta_d = theta * (T(1) + poly(T(theta * theta)));
    *du = u * theta_d / r - u;
    *dv = v * theta_d / r - v;
  } else {
    *du = T(0);
    *dv = T(0);
  }
}

}  // namespace internal

// Parameters: f, cx, cy.
struct SimplePinholeCameraModel : internal::PinholeFamilyModel<1> {
  static constexpr int kModelId = 0;
  static constexpr const char* kModelName = "SIMPLE_PINHOLE";
  static constexpr int kNumParams = 3;
  static constexpr const char* kParamsInfo = "f, cx, cy";
};

// Parameters: fx, fy, cx, cy.
struct PinholeCameraModel : internal::PinholeFamilyModel<2> {
  static constexpr int kModelId = 1;
  static constexpr const char* kModelName = "PINHOLE";
  static constexpr int kNumParams = 4;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy";
};

// One radial coefficient: p' = p (1 + k r²).
struct SimpleRadialCameraModel : internal::DistortedCameraModel<SimpleRadialCameraModel, 1> {
  static constexpr int kModelId = 2;
  static constexpr const char* kModelName = "SIMPLE_RADIAL";
  static constexpr int kNumParams = 4;
  static constexpr const char* kParamsInfo = "f, cx, cy, k";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    const T radial = extra[0] * (u * u + v * v);
    *du = u * radial;
    *dv = v * radial;
  }
};

// Two radial coefficients: p' = p (1 + k1 r² + k2 r⁴).
struct RadialCameraModel : internal::DistortedCameraModel<RadialCameraModel, 1> {
  static constexpr int kModelId = 3;
  static constexpr const char* kModelName = "RADIAL";
  static constexpr int kNumParams = 5;
  static constexpr const char* kParamsInfo = "f, cx, cy, k1, k2";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    const T r2 = u * u + v * v;
    const T radial = extra[0] * r2 + extra[1] * r2 * r2;
    *du = u * radial;
    *dv = v * radial;
  }
};

// OpenCV's radial (k1, k2) plus tangential (p1, p2) distortion.
struct OpenCVCameraModel : internal::DistortedCameraModel<OpenCVCameraModel, 2> {
  static constexpr int kModelId = 4;
  static constexpr const char* kModelName = "OPENCV";
  static constexpr int kNumParams = 8;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy, k1, k2, p1, p2";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    const T& k1 = extra[0];
    const T& k2 = extra[1];
    const T& p1 = extra[2];
    const T& p2 = extra[3];
    const T uu = u * u;
    const T uv = u * v;
    const T vv = v * v;
    const T r2 = uu + vv;
    const T radial = k1 * r2 + k2 * r2 * r2;
    *du = u * radial + T(2) * p1 * uv + p2 * (r2 + T(2) * uu);
    *dv = v * radial + T(2) * p2 * uv + p1 * (r2 + T(2) * vv);
  }
};

// OpenCV's fisheye (equidistant) model: θ_d = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸).
struct OpenCVFisheyeCameraModel : internal::DistortedCameraModel<OpenCVFisheyeCameraModel, 2> {
  static constexpr int kModelId = 5;
  static constexpr const char* kModelName = "OPENCV_FISHEYE";
  static constexpr int kNumParams = 8;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy, k1, k2, k3, k4";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    internal::FisheyeDistortion(
        u, v,
        [extra](const T& t2) {
          const T t4 = t2 * t2;
          return extra[0] * t2 + extra[1] * t4 + extra[2] * t4 * t2 + extra[3] * t4 * t4;
        },
        du, dv);
  }
};

// OpenCV's full rational model: radial (1 + k1 r² + k2 r⁴ + k3 r⁶) / (1 + k4 r² + k5 r⁴ + k6 r⁶) plus
// tangential p1, p2. Parameter order as COLMAP: k1, k2, p1, p2, k3, k4, k5, k6.
struct FullOpenCVCameraModel : internal::DistortedCameraModel<FullOpenCVCameraModel, 2> {
  static constexpr int kModelId = 6;
  static constexpr const char* kModelName = "FULL_OPENCV";
  static constexpr int kNumParams = 12;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, k5, k6";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    const T& k1 = extra[0];
    const T& k2 = extra[1];
    const T& p1 = extra[2];
    const T& p2 = extra[3];
    const T& k3 = extra[4];
    const T& k4 = extra[5];
    const T& k5 = extra[6];
    const T& k6 = extra[7];
    const T uu = u * u;
    const T uv = u * v;
    const T vv = v * v;
    const T r2 = uu + vv;
    const T r4 = r2 * r2;
    const T r6 = r4 * r2;
    const T radial = (T(1) + k1 * r2 + k2 * r4 + k3 * r6) / (T(1) + k4 * r2 + k5 * r4 + k6 * r6);
    *du = u * radial + T(2) * p1 * uv + p2 * (r2 + T(2) * uu) - u;
    *dv = v * radial + T(2) * p2 * uv + p1 * (r2 + T(2) * vv) - v;
  }
};

// Devernay & Faugeras' field-of-view model (Project Tango): r_d = atan(2 r tan(ω/2)) / ω.
struct FOVCameraModel {
  static constexpr int kModelId = 7;
  static constexpr const char* kModelName = "FOV";
  static constexpr int kNumParams = 5;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy, omega";
  static constexpr int kNumFocal = 2;

  template <typename T>
  static void ImgFromCam(const T* params, const T& u, const T& v, const T& w, T* x, T* y) {
    T xd, yd;
    Distortion(params + 4, T(u / w), T(v / w), &xd, &yd);
    internal::NormalizedToPixel<2>(params, xd, yd, x, y);
  }

  // COLMAP's closed-form undistortion, refined by Newton's method on the radius until it inverts
  // Distortion exactly. The refinement matters only where COLMAP uses series (see the header), whose
  // undistortion and distortion disagree by up to ~1e-8 px; elsewhere it changes nothing measurable.
  static void CamFromImg(const double* params, double x, double y, double* u, double* v, double* w) {
    double ud, vd;
    internal::PixelToNormalized<2>(params, x, y, &ud, &vd);
    Undistortion(params + 4, ud, vd, u, v);
    RefineUndistortion(params + 4, ud, vd, u, v);
    *w = 1.0;
  }

  // Returns the distorted point itself (not an offset), as COLMAP's FOV model does.
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* ud, T* vd) {
    using std::atan;
    using std::sqrt;
    using std::tan;
    const T& omega = extra[0];
    const T kEpsilon = T(1e-4);  // COLMAP's switch to series expansions.
    const T radius2 = u * u + v * v;
    const T omega2 = omega * omega;
    T factor;
    if (omega2 < kEpsilon) {
      factor = (omega2 * radius2) / T(3) - omega2 / T(12) + T(1);  // COLMAP's series (see header).
    } else if (radius2 < kEpsilon) {
      // atan(2 r tan(ω/2)) / (r ω) to second order in r.
      const T tan_half = tan(omega / T(2));
      factor = (T(-2) * tan_half * (T(4) * radius2 * tan_half * tan_half - T(3))) / (T(3) * omega);
    } else {
      const T radius = sqrt(radius2);
      factor = atan(radius * T(2) * tan(omega / T(2))) / (radius * omega);
    }
    *ud = u * factor;
    *vd = v * factor;
  }

  // The model is radial, p_d = p · factor(|p|): solve |p_d|(r) = |target| for r in one dimension.
  static void RefineUndistortion(const double* extra, double ud, double vd, double* u, double* v) {
    const double target = std::hypot(ud, vd);
    if (target == 0.0) return;
    auto distorted_radius = [extra](double r) {
      double xd, yd;
      Distortion(extra, r, 0.0, &xd, &yd);
      return xd;
    };
    double r = std::hypot(*u, *v);
    for (int iteration = 0; iteration < 50; ++iteration) {
      const double h = std::max(1e-7 * r, 1e-12);
      const double slope = (distorted_radius(r + h) - distorted_radius(r - h)) / (2.0 * h);
      const double step = (distorted_radius(r) - target) / slope;
      r -= step;
      if (!(std::abs(step) > 1e-17 * r)) break;  // also stops on NaN
    }
    *u = ud * (r / target);
    *v = vd * (r / target);
  }

  static void Undistortion(const double* extra, double ud, double vd, double* u, double* v) {
    const double omega = extra[0];
    const double kEpsilon = 1e-4;
    const double radius2 = ud * ud + vd * vd;
    const double omega2 = omega * omega;
    double factor;
    if (omega2 < kEpsilon) {
      factor = (omega2 * radius2) / 3.0 - omega2 / 12.0 + 1.0;
    } else if (radius2 < kEpsilon) {
      // tan(r ω) / (2 r tan(ω/2)) to second order in r.
      factor = (omega * (omega * omega * radius2 + 3.0)) / (6.0 * std::tan(omega / 2.0));
    } else {
      const double radius = std::sqrt(radius2);
      factor = std::tan(radius * omega) / (radius * 2.0 * std::tan(omega / 2.0));
    }
    *u = ud * factor;
    *v = vd * factor;
  }
};

// Equidistant fisheye with one coefficient: θ_d = θ (1 + k θ²).
struct SimpleRadialFisheyeCameraModel : internal::DistortedCameraModel<SimpleRadialFisheyeCameraModel, 1> {
  static constexpr int kModelId = 8;
  static constexpr const char* kModelName = "SIMPLE_RADIAL_FISHEYE";
  static constexpr int kNumParams = 4;
  static constexpr const char* kParamsInfo = "f, cx, cy, k";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    internal::FisheyeDistortion(
        u, v, [extra](const T& t2) { return extra[0] * t2; }, du, dv);
  }
};

// Equidistant fisheye with two coefficients: θ_d = θ (1 + k1 θ² + k2 θ⁴).
struct RadialFisheyeCameraModel : internal::DistortedCameraModel<RadialFisheyeCameraModel, 1> {
  static constexpr int kModelId = 9;
  static constexpr const char* kModelName = "RADIAL_FISHEYE";
  static constexpr int kNumParams = 5;
  static constexpr const char* kParamsInfo = "f, cx, cy, k1, k2";
  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    internal::FisheyeDistortion(
        u, v, [extra](const T& t2) { return extra[0] * t2 + extra[1] * t2 * t2; }, du, dv);
  }
};

// Equidistant fisheye followed by OpenCV-like radial/tangential and thin-prism (sx1, sy1) distortion of
// the angle-scaled point p_θ = θ p / r (θ = atan r).
struct ThinPrismFisheyeCameraModel {
  static constexpr int kModelId = 10;
  static constexpr const char* kModelName = "THIN_PRISM_FISHEYE";
  static constexpr int kNumParams = 12;
  static constexpr const char* kParamsInfo = "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, sx1, sy1";
  static constexpr int kNumFocal = 2;

  template <typename T>
  static void ImgFromCam(const T* params, const T& u, const T& v, const T& w, T* x, T* y) {
    using std::atan;
    using std::sqrt;
    const T un = u / w;
    const T vn = v / w;
    const T r = sqrt(un * un + vn * vn);
    T ut = un;
    T vt = vn;
    if (r > T(std::numeric_limits<double>::epsilon())) {
      const T theta = atan(r);
      ut = theta * un / r;
      vt = theta * vn / r;
    }
    T du, dv;
    Distortion(params + 4, ut, vt, &du, &dv);
    internal::NormalizedToPixel<2>(params, T(ut + du), T(vt + dv), x, y);
  }

  static void CamFromImg(const double* params, double x, double y, double* u, double* v, double* w) {
    internal::PixelToNormalized<2>(params, x, y, u, v);
    *w = 1.0;
    internal::IterativeUndistortion<ThinPrismFisheyeCameraModel>(params + 4, u, v);
    // Back from the angle-scaled point (|p_θ| = θ) to the normalised plane (|p| = tan θ).
    const double theta = std::sqrt(*u * *u + *v * *v);
    const double theta_cos_theta = theta * std::cos(theta);
    if (theta_cos_theta > std::numeric_limits<double>::epsilon()) {
      const double scale = std::sin(theta) / theta_cos_theta;
      *u *= scale;
      *v *= scale;
    }
  }

  template <typename T>
  static void Distortion(const T* extra, const T& u, const T& v, T* du, T* dv) {
    const T& k1 = extra[0];
    const T& k2 = extra[1];
    const T& p1 = extra[2];
    const T& p2 = extra[3];
    const T& k3 = extra[4];
    const T& k4 = extra[5];
    const T& sx1 = extra[6];
    const T& sy1 = extra[7];
    const T uu = u * u;
    const T uv = u * v;
    const T vv = v * v;
    const T r2 = uu + vv;
    const T r4 = r2 * r2;
    const T r6 = r4 * r2;
    const T r8 = r4 * r4;
    const T radial = k1 * r2 + k2 * r4 + k3 * r6 + k4 * r8;
    *du = u * radial + T(2) * p1 * uv + p2 * (r2 + T(2) * uu) + sx1 * r2;
    *dv = v * radial + T(2) * p2 * uv + p1 * (r2 + T(2) * vv) + sy1 * r2;
  }
};

// The one list of models. X(Model) is expanded once per model, in id order.
#define PLUCKER_COLMAP_CAMERA_MODELS(X) \
  X(SimplePinholeCameraModel)           \
  X(PinholeCameraModel)                 \
  X(SimpleRadialCameraModel)            \
  X(RadialCameraModel)                  \
  X(OpenCVCameraModel)                  \
  X(OpenCVFisheyeCameraModel)           \
  X(FullOpenCVCameraModel)              \
  X(FOVCameraModel)                     \
  X(SimpleRadialFisheyeCameraModel)     \
  X(RadialFisheyeCameraModel)           \
  X(ThinPrismFisheyeCameraModel)

constexpr int kInvalidCameraModelId = -1;

// Run-time dispatch over the list. Unknown ids/names give kInvalidCameraModelId, 0 params, "" names.
bool CameraModelExists(int model_id);
int CameraModelNameToId(const std::string& name);
std::string CameraModelIdToName(int model_id);
int CameraModelNumParams(int model_id);
// 1 for the models with one focal length (f, cx, cy, ...), 2 for (fx, fy, cx, cy, ...); 0 if unknown.
int CameraModelNumFocalParams(int model_id);
std::string CameraModelParamsInfo(int model_id);
std::vector<int> CameraModelIds();  // all known ids, ascending

// Pixel coordinates of the camera-frame point `point_in_cam` (w > 0 in front of the camera).
// Requires a known model id and params.size() == CameraModelNumParams(model_id).
Eigen::Vector2d CameraModelImgFromCam(int model_id, const std::vector<double>& params,
                                      const Eigen::Vector3d& point_in_cam);
// The point (u, v, 1) on the normalised plane that projects to pixel `image_point`.
Eigen::Vector3d CameraModelCamFromImg(int model_id, const std::vector<double>& params,
                                      const Eigen::Vector2d& image_point);

}  // namespace colmap
}  // namespace plucker
