#pragma once

// How well the data determine each freed intrinsic parameter at a bundle adjustment's solution: the
// report BundleAdjuster::Solve puts in BundleAdjustmentSummary::intrinsics when some intrinsics are free
// (issue 18: "say in the summary when an intrinsic is poorly constrained").
//
// Quantity: the standard deviation of each freed intrinsic from the Gauss–Newton information of the whole
// problem at the solution, with every point and line eliminated (an exact Schur complement per
// structure block, computed as the Gram matrix of the camera-side Jacobian projected off the block's
// own Jacobian, so that it stays positive semi-definite) and every free pose marginalised (a dense
// Schur complement over the poses), so the σ of a focal length includes its coupling with depth and
// translation, that of a distortion parameter its coupling with where the points and lines may move.
// Each kind of residual is weighted by its own measured noise: σ̂² = Σ r̃² / (m − d) over the kind's m
// scalar residuals, d the tangent dimension of its free structure blocks (3 per point, 4 per line: a
// 3-view line's 6 residuals against its 4 degrees of freedom make the plain RMS ~40 % low), r̃ and the
// Jacobians with the solve's robust loss, line weight and length weights applied (Ceres' corrected
// residuals), so an observation the loss discounts adds little information and the user's line weight
// cancels out.
// Covariance = σ̂²-weighted (JᵀJ)⁻¹ restricted to the intrinsics (a pseudo-inverse: a direction the data
// do not see at all gets σ = +inf).
//
// Gauge: the adjuster holds the first pose and one translation coordinate of a second
// (gauge_pose_manifold.h); that coordinate's Jacobian column is zero and is given a unit diagonal here
// (it is decoupled from everything, so this changes no other entry of the inverse). Intrinsics are
// invariant under the similarity the gauge fixes, so their covariance does not depend on which gauge was
// chosen. With GaugeFixing::kNone and free poses the reduced matrix is singular: not analysed.
//
// Units: σ in the parameter's own units (pixels for f, fx, fy, cx, cy; COLMAP's normalised units for
// distortion). corner_shift_px converts it to the image: how far a 1σ change of the parameter alone moves
// the pixel of the ray through the image corner that moves most (the four corners, central differences of
// the camera model), the same yardstick for every parameter and model.
//
// "Poorly constrained" (IntrinsicParameterConstraint::poorly_constrained): corner_shift_px above
// IntrinsicsConstraintOptions::max_corner_shift_px (1 px by default), or σ = +inf. One pixel because the
// keypoint and endpoint noise is ~0.5–1 px: a calibration whose 1σ moves the image by more than that is
// less certain than one observation, and such a parameter's value is as much noise as data. It reads as
// σ_f / f > 1 px / r_corner (~1e-3 for a 1000 px half-diagonal), σ_c > 1 px, σ_k > 1 px / (f r³) at the
// corner's normalised radius r. The strongest correlation with another freed intrinsic of the same camera
// is reported but does not flag on its own: the marginal σ already carries the inflation a correlation
// causes (σ_marginal = σ_conditional / √(1 − ρ²) for a pair), so two correlated parameters that are each
// determined to well under a pixel are determined.
//
// Optimistic or pessimistic? Optimistic in three ways: it is the linearised (Cramér–Rao) spread, which
// is below the true one when the cost is far from quadratic over a 1σ step (a barely determined
// parameter, the case it flags, so it flags late rather than early); it assumes independent noise of
// the measured level and a correct model (a systematic error, e.g. segment endpoints that are not
// projections of the same 3D points, is invisible to it); and cross-camera correlations are dropped from
// what is reported (each camera's σ is exact, only the correlation between cameras is not shown).
// Pessimistic in one: σ̂ includes any remaining outliers the loss did not discount. On simulations its σ
// agrees with the Monte-Carlo spread of the estimate over noise seeds (docs/ceres.md).
//
// Cost: one Jacobian evaluation (as one solver iteration), per-structure-block Schur complements, and a
// dense Cholesky of the reduced camera matrix (6 per free pose + the free intrinsics); above
// kMaxIntrinsicsConstraintColumns columns (~500 images) it is not analysed and `not_analysed` says so.

#include <ceres/problem.h>

#include <map>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {

constexpr int kMaxIntrinsicsConstraintColumns = 3000;

struct IntrinsicsConstraintOptions {
  double max_corner_shift_px = 1.0;  // see "poorly constrained" above
};

// One freed intrinsic parameter of one camera.
struct IntrinsicParameterConstraint {
  std::string name;              // COLMAP's (CameraModelParamsInfo): "f", "cx", "k1", ...
  int index = 0;                 // in Camera::params
  double value = 0.0;            // at the solution
  double sigma = 0.0;            // standard deviation, the parameter's units; +inf: not determined by the data
  double corner_shift_px = 0.0;  // 1σ of it, alone, at the image corner that moves most (pixels)
  std::string partner;           // the camera's other freed intrinsic most correlated with it ("" if none)
  double correlation = 0.0;      // with `partner`, in [−1, 1]
  bool poorly_constrained = false;
  std::string reason;  // why, when poorly constrained
};

struct CameraIntrinsicsConstraint {
  colmap::camera_t camera_id = 0;
  std::string model;                                     // COLMAP's model name
  std::vector<IntrinsicParameterConstraint> parameters;  // the freed ones, in the model's order
};

struct IntrinsicsConstraintReport {
  bool analysed = false;
  std::string not_analysed;     // why not (intrinsics were freed but the analysis could not run)
  double point_sigma_px = 0.0;  // σ̂ per residual coordinate (0 without residuals of that kind)
  double line_sigma_px = 0.0;
  std::vector<CameraIntrinsicsConstraint> cameras;  // cameras with freed intrinsics, by id
  double time_seconds = 0.0;                        // what the analysis took (wall clock)

  int NumPoorlyConstrained() const;
  // One line per poorly constrained parameter (none when all are determined), e.g.
  // "camera 1 (SIMPLE_RADIAL) k = 0.1203 +- 0.21: 1 sigma moves an image corner by 37.2 px (> 1 px);
  // correlated with f (0.93)".
  std::vector<std::string> PoorlyConstrainedLines() const;
};

// What the analysis reads from a built and solved problem (BundleAdjuster fills it). Every residual
// block's parameter blocks are a pose, one structure block (a point or a line) and, with free
// intrinsics, an intrinsics block; constant blocks contribute no columns.
struct IntrinsicsConstraintProblem {
  const ceres::Problem* problem = nullptr;
  std::vector<ceres::ResidualBlockId> point_residuals;
  std::vector<ceres::ResidualBlockId> line_residuals;
  std::vector<double*> poses;
  struct Intrinsics {
    colmap::camera_t camera_id = 0;
    double* block = nullptr;
    std::vector<int> free;  // indices into the camera's params that are free, in increasing order
  };
  std::vector<Intrinsics> intrinsics;
  bool gauge_fixed = true;  // false: free poses without a fixed gauge (not analysed)
};

IntrinsicsConstraintReport AnalyseIntrinsicsConstraint(const IntrinsicsConstraintProblem& problem,
                                                       const colmap::Reconstruction& model,
                                                       const IntrinsicsConstraintOptions& options = {});

// How far a change `delta` of parameter `index` moves the pixel of the ray through the image corner that
// moves most (linearised: central differences of the model at the camera's params).
double CornerShiftPx(const colmap::Camera& camera, int index, double delta);

}  // namespace plucker
