#include "plucker/ceres/point_reprojection_cost.h"

#include <ceres/jet.h>

#include <array>
#include <vector>

#include "plucker/ceres/rotation_jacobians.h"
#include "plucker/colmap/sensor/camera_models.h"

namespace plucker {
namespace {

template <typename CameraModel>
class AnalyticPointReprojectionCost final : public ceres::CostFunction {
 public:
  static constexpr int kNumParams = CameraModel::kNumParams;

  AnalyticPointReprojectionCost(const Eigen::Vector2d& observed, const double* constant_intrinsics)
      : observed_(observed), constant_intrinsics_(constant_intrinsics != nullptr) {
    set_num_residuals(2);
    std::vector<int32_t>* sizes = mutable_parameter_block_sizes();
    sizes->push_back(7);
    sizes->push_back(3);
    if (constant_intrinsics_) {
      for (int i = 0; i < kNumParams; ++i) params_[i] = constant_intrinsics[i];
    } else {
      sizes->push_back(kNumParams);
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* q = parameters[0];
    const double* t = parameters[0] + 4;
    const Eigen::Vector3d X(parameters[1][0], parameters[1][1], parameters[1][2]);
    const double* params = constant_intrinsics_ ? params_.data() : parameters[2];
    const Eigen::Matrix3d R = internal::RotationOfFormula(q);
    const Eigen::Vector3d p = R * X + Eigen::Vector3d(t[0], t[1], t[2]);
    double* J_pose = jacobians != nullptr ? jacobians[0] : nullptr;
    double* J_point = jacobians != nullptr ? jacobians[1] : nullptr;
    double* J_params = jacobians != nullptr && !constant_intrinsics_ ? jacobians[2] : nullptr;
    if (J_pose == nullptr && J_point == nullptr && J_params == nullptr) {
      double x, y;
      CameraModel::ImgFromCam(params, p.x(), p.y(), p.z(), &x, &y);
      residuals[0] = x - observed_.x();
      residuals[1] = y - observed_.y();
      return true;
    }
    // ImgFromCam with derivatives in the camera-frame point (0–2) and, if wanted, the intrinsics (3…).
    Eigen::Matrix<double, 2, 3, Eigen::RowMajor> dr_dp;
    if (J_params == nullptr) {
      using Jet = ceres::Jet<double, 3>;
      Jet params_jet[kNumParams];
      for (int i = 0; i < kNumParams; ++i) params_jet[i] = Jet(params[i]);
      Jet x, y;
      CameraModel::ImgFromCam(params_jet, Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2), &x, &y);
      residuals[0] = x.a - observed_.x();
      residuals[1] = y.a - observed_.y();
      dr_dp.row(0) = x.v.transpose();
      dr_dp.row(1) = y.v.transpose();
    } else {
      using Jet = ceres::Jet<double, 3 + kNumParams>;
      Jet params_jet[kNumParams];
      for (int i = 0; i < kNumParams; ++i) params_jet[i] = Jet(params[i], 3 + i);
      Jet x, y;
      CameraModel::ImgFromCam(params_jet, Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2), &x, &y);
      residuals[0] = x.a - observed_.x();
      residuals[1] = y.a - observed_.y();
      for (int c = 0; c < 3; ++c) {
        dr_dp(0, c) = x.v(c);
        dr_dp(1, c) = y.v(c);
      }
      for (int i = 0; i < kNumParams; ++i) {
        J_params[i] = x.v(3 + i);
        J_params[kNumParams + i] = y.v(3 + i);
      }
    }
    if (J_pose != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 2, 7, Eigen::RowMajor>> J(J_pose);
      J.leftCols<4>() = dr_dp * internal::RotateDerivative(q, X);
      J.rightCols<3>() = dr_dp;
    }
    if (J_point != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> J(J_point);
      J = dr_dp * R;
    }
    return true;
  }

 private:
  Eigen::Vector2d observed_;
  bool constant_intrinsics_;
  std::array<double, kNumParams> params_{};
};

}  // namespace

ceres::CostFunction* CreateAnalyticPointReprojectionCost(int model_id, const Eigen::Vector2d& observed,
                                                         const double* constant_intrinsics) {
  switch (model_id) {
#define PLUCKER_ANALYTIC_POINT_CASE(Model) \
  case colmap::Model::kModelId: return new AnalyticPointReprojectionCost<colmap::Model>(observed, constant_intrinsics);
    PLUCKER_COLMAP_CAMERA_MODELS(PLUCKER_ANALYTIC_POINT_CASE)
#undef PLUCKER_ANALYTIC_POINT_CASE
    default: return nullptr;
  }
}

}  // namespace plucker
