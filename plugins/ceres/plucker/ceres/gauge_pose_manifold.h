#pragma once

// The bundle adjuster's pose manifold and its gauge fixing (see the gauge in bundle_adjuster.h).
//
// Conventions: a pose block is cam_from_world as 7 doubles (q_w, q_x, q_y, q_z, t_x, t_y, t_z), on
// PoseManifold (tangent 6: the quaternion's 3, then the translation's 3). The gauge — the seven degrees
// of freedom of a similarity that the reprojection errors do not see — is fixed by holding one pose
// constant (the first image, lowest id) and one translation coordinate of a second pose
// (GaugePoseManifold): the image whose centre is farthest from the first one's, and the coordinate of
// R₂·(C₂ − C₁) (the baseline in that camera's frame) that is largest in magnitude, i.e. the one that
// changes most when the scene is scaled about the first centre.
//
// Why the held coordinate is a dead direction of a 6-wide tangent space rather than a
// ProductManifold<QuaternionManifold, SubsetManifold> (tangent 5): one 5-wide block among 6-wide ones
// makes Ceres fall back from its fixed-size Schur kernels (<2, 3, 6>) to dynamic ones, which measured
// ~1.5× slower. The solution is the same: the held direction has zero Jacobian and zero gradient, and
// Levenberg–Marquardt's diagonal damping keeps the normal equations positive definite, so its step is 0
// and the other steps are those of the reduced problem. It is not a Ceres manifold in the strict sense
// (Minus∘Plus drops the held component), which nothing in the solve relies on.

#include <ceres/manifold.h>
#include <ceres/product_manifold.h>

#include <Eigen/Core>
#include <map>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {

using PoseManifold = ceres::ProductManifold<ceres::QuaternionManifold, ceres::EuclideanManifold<3>>;

// PoseManifold with translation coordinate `held` (0, 1, 2: t_x, t_y, t_z) held: its PlusJacobian
// column is zero, Plus ignores its step, Minus returns 0 for it.
class GaugePoseManifold final : public ceres::Manifold {
 public:
  explicit GaugePoseManifold(int held) : held_(3 + held) {}
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;

 private:
  int held_;  // tangent index
  PoseManifold pose_;
};

// Which pose is held and which coordinate of which other pose (see above).
struct PoseGauge {
  colmap::image_t first = 0;   // held constant
  colmap::image_t second = 0;  // gets GaugePoseManifold(held_coordinate)
  int held_coordinate = 0;     // 0, 1, 2
};

// `image_ids`: the images whose poses are in the problem, in increasing order, at least two; `centers`:
// the projection centre of each of them (world frame); `model`: their poses.
PoseGauge ChoosePoseGauge(const std::vector<colmap::image_t>& image_ids,
                          const std::map<colmap::image_t, Eigen::Vector3d>& centers,
                          const colmap::Reconstruction& model);

}  // namespace plucker
