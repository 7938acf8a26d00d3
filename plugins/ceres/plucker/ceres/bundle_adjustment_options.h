#pragma once

// What a bundle adjustment refines and how (BundleAdjuster, bundle_adjuster.h), and the parsing of the
// option values the command line and the Python bindings take as strings.
//
// Conventions: every flag holds or frees a kind of parameter block; the robust loss scale is in pixels
// (of the distorted image for points, of the pinhole image for lines); tolerances are Ceres' own
// (ceres::Solver::Options). The options are read by BundleAdjuster::Build (what is in the problem and
// what is constant) and by BundleAdjuster::Solve (the solver).

#include <ceres/iteration_callback.h>
#include <ceres/types.h>

#include <optional>
#include <string>
#include <vector>

namespace plucker {

enum class RobustLoss { kNone, kHuber, kCauchy };
enum class GaugeFixing { kNone, kFirstPoseAndBaseline };

// One robust loss: its kind and where it starts to flatten, pixels.
//
// automatic: the CLI's `auto`, decided by steps::Refine (plucker/steps/refine.h) before it solves,
// which then clears the flag: Cauchy flattening at max(scale_px, 2 σ̂), σ̂ the kind's robust residual
// scale on the model (plucker/model/residual_scale.h), when the refinement moves cameras; the plain
// loss when it holds them (constant poses and every intrinsic held: each point and line is then its own
// problem, and a wrong observation can only move its own track, so the robust loss would buy nothing
// but a different minimum). A robust loss keeps wrong observations from dragging the cameras, with a
// scale from the model's own residuals so that a noisier model is not treated as all outliers. The
// adjuster itself reads `loss` and `scale_px` as they are.
struct ResidualLoss {
  RobustLoss loss = RobustLoss::kNone;
  double scale_px = 1.0;
  bool automatic = false;
};

// The CLI's `auto`: Cauchy, automatic, floor 1 px.
ResidualLoss AutomaticLoss();

// "none", "huber", "cauchy" (the CLI's values). False for anything else.
bool ParseRobustLoss(const std::string& name, RobustLoss* loss);
// A loss as the CLI and Python write it: "none", "huber[:PX]", "cauchy[:PX]" (PX > 0, default 1) or
// "auto" (Cauchy, automatic, floor 1 px; see ResidualLoss). False with `error` saying what is accepted.
bool ParseResidualLoss(const std::string& text, ResidualLoss* loss, std::string* error);
// The inverse: "auto", "none", or "huber:PX" / "cauchy:PX" with PX written to read back exactly.
std::string ResidualLossSpec(const ResidualLoss& loss);
// "auto" (unset), "sparse_schur", "dense_schur", "iterative_schur" (the CLI's values). False for anything else.
bool ParseLinearSolver(const std::string& name, std::optional<ceres::LinearSolverType>* solver);

struct BundleAdjustmentOptions {
  bool constant_poses = false;
  // Intrinsics, with COLMAP's granularity and defaults (its BundleAdjustmentOptions::refine_focal_length,
  // refine_principal_point, refine_extra_params): the focal length(s) and the extra (distortion)
  // parameters are refined, the principal point is held — it is barely constrained by real data and
  // drifts (14 px on the VGG house, dragging k1 with it). A camera with only some of its parameters
  // refined gets a ceres::SubsetManifold over the others. constant_intrinsics holds them all.
  bool constant_intrinsics = false;
  bool refine_focal_length = true;
  bool refine_principal_point = false;
  bool refine_extra_params = true;
  bool constant_points = false;
  bool constant_lines = false;
  // The robust loss of every residual, unless its kind has its own below (PointLoss, LineLoss).
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale_px = 1.0;   // where the robust loss starts to flatten, in pixels
  bool loss_automatic = false;  // ResidualLoss::automatic for `loss`
  // A kind's own loss: e.g. the plain loss on points, which COLMAP's mapper has filtered, and a robust
  // one on lines, whose tracks from matching hold more wrong members.
  std::optional<ResidualLoss> point_loss;
  std::optional<ResidualLoss> line_loss;
  // Every line residual's cost is multiplied by this (after its robust loss, so the loss scale stays in
  // pixels; ceres::ScaledLoss): the weight of the lines against the points. 1: a segment endpoint's
  // distance counts as much as a keypoint's pixel error. A positive finite number.
  double line_weight = 1.0;
  GaugeFixing gauge = GaugeFixing::kFirstPoseAndBaseline;
  // Scale each segment's residuals by √(length / mean length), so that a segment's squared error
  // counts in proportion to its length.
  bool weight_lines_by_length = false;
  // With some intrinsics free, each segment's interior samples (LineSegment2D::samples) add residuals
  // of the same kind as its endpoints (distances in the image to the image of the line, cost_functions.h;
  // two samples per residual block, an odd one alone at weight 1/√2), under the line loss and weight.
  // Why: they show the curvature that distortion gives a line's image, which two endpoints cannot. In a
  // simulation (12 views, 200 lines, SIMPLE_RADIAL k = −0.05, poses held, intrinsics free, 0.5 px) they
  // halved k's RMS error where the endpoints determine it least (docs/ceres.md, "Line residuals in the
  // image"). With every intrinsic held they are not used (they would only count the endpoints' evidence
  // again). They do not enter the reported line RMS, which stays the endpoints'.
  bool use_segment_samples = true;
  // Unset: ChooseLinearSolver (linear_solver_choice.h). SPARSE_SCHUR, DENSE_SCHUR or ITERATIVE_SCHUR
  // (with the SCHUR_JACOBI preconditioner); points and lines are eliminated first in each case.
  std::optional<ceres::LinearSolverType> linear_solver;
  int num_threads = 0;  // 0: the machine's cores (ThreadCount, plucker/base/parallel_for.h)
  int max_iterations = 100;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  // Read by steps::Refine, not by the adjuster: with the poses and some intrinsic free and both points
  // and lines in the model, solve with the points alone first, re-fit the lines to the cameras that
  // gives (cameras held), then solve the joint problem from there (plucker/steps/refine.h says why).
  bool points_first = true;
  // Read by steps::Refine, not by the adjuster: when the cameras move (poses or an intrinsic free), the
  // lines whose views leave them uncertain by more than this fraction of their depth per pixel of noise
  // (plucker/triangulation/line_conditioning.h) stay out of the cameras' solve and are re-fitted to its
  // cameras afterwards. 0 keeps every line in.
  double max_line_sigma = 0.01;
  // After a successful solve with some intrinsic free, estimate how well the data determine each freed
  // intrinsic (BundleAdjustmentSummary::intrinsics, intrinsics_constraint.h). steps::Refine turns it off
  // for its points-first pass, whose cameras are not the result.
  bool analyse_intrinsics = true;
  // Called after every iteration (not owned), e.g. OneLineProgress (one_line_progress.h).
  std::vector<ceres::IterationCallback*> callbacks;
  // Ceres' own log (glog warnings and errors, e.g. a dump of every residual block that fails to
  // evaluate: thousands of lines on a bad model) is silenced during Solve unless this is set; with it,
  // Ceres also logs every iteration (stderr). Fatal errors always show.
  bool verbose = false;
};

// `loss`, `loss_scale_px` and `loss_automatic` as one ResidualLoss, and set from one.
ResidualLoss SharedLoss(const BundleAdjustmentOptions& options);
void SetSharedLoss(const ResidualLoss& loss, BundleAdjustmentOptions* options);
// The loss a kind of residual gets: its own when set, else SharedLoss.
ResidualLoss PointLoss(const BundleAdjustmentOptions& options);
ResidualLoss LineLoss(const BundleAdjustmentOptions& options);
// Whether a kind's automatic loss is the plain loss under `options` (the cameras are held; ResidualLoss).
bool AutomaticLossIsPlain(const BundleAdjustmentOptions& options);

// True when no intrinsic parameter is refined: constant_intrinsics, or none of refine_focal_length,
// refine_principal_point, refine_extra_params. The cost functions then hold the intrinsics (no block).
bool HoldsAllIntrinsics(const BundleAdjustmentOptions& options);

// The parameter indices of COLMAP camera model `model_id` that stay constant under the options, in
// increasing order (the model's layout: focal lengths first, then the principal point, then the extra
// parameters). All of them under constant_intrinsics.
std::vector<int> ConstantIntrinsics(int model_id, const BundleAdjustmentOptions& options);

}  // namespace plucker
