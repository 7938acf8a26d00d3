#pragma once

// Bundle adjustment of a plucker model (plucker/colmap/scene/reconstruction.h): cameras, posed images, 3D
// points with tracks and 3D lines with tracks of 2D segments, refined together by Ceres.
//
// Parameter blocks (all in the world frame of the model):
//  - per image: one pose block, cam_from_world = (q_w, q_x, q_y, q_z, t_x, t_y, t_z) on
//    ceres::ProductManifold<QuaternionManifold, EuclideanManifold<3>> (one block, not two: the Schur
//    elimination then handles a quarter as many camera-pair cells, and its 6-wide blocks hit Ceres'
//    fixed-size kernels);
//  - per camera, unless the intrinsics are constant: its COLMAP model parameters (with constant
//    intrinsics the cost functions hold them instead, and line endpoints are undistorted once);
//  - per point: xyz;
//  - per line: the orthonormal representation (OrthonormalLineManifold) in the line's own anchor frame
//    (LineAnchor: origin at distance `scene scale` from the initial line, scale = the scene scale, the
//    RMS distance of the camera centres from their centroid), so that every line starts at θ = π/4.
// Residuals: the analytic point reprojection cost (point_reprojection_cost.h) per keypoint of a point
// track, the analytic line reprojection cost (line_reprojection_cost.h) per segment of a line track (see
// cost_functions.h for distortion), optionally under a robust loss.
//
// Gauge (when poses are free and no constant structure pins the frame): the seven degrees of freedom
// of a similarity are fixed by holding the first image (lowest id) constant and, for the image whose
// centre is farthest from it, the one translation coordinate that changes most when the scene is scaled
// about the first centre (the largest component of R₂·(C₂ − C₁)), held by that image's pose manifold
// (a 6-wide tangent space with that direction inert; why not a 5-wide one: gauge_pose_manifold.h). This is COLMAP's
// choice (first pose + one coordinate of a second translation) with the second image and coordinate chosen for
// conditioning rather than by order. It does not change the minimum cost, only which member of the family of equivalent
// solutions is returned. GaugeFixing::kNone leaves the gauge to Levenberg–Marquardt's damping.
//
// Before anything is built, the model is checked (CheckModelForAdjustment, bundle_adjustment_checks.h):
// any NaN/Inf in intrinsics, poses, points, lines or in an observation used by a track, and intrinsics
// that are not a usable camera (a focal length of 0, a distortion outside the model's valid range:
// colmap::CheckCameraIntrinsics), are refused with a message naming the element, and nothing is solved.
// Points and lines seen from fewer than two distinct camera centres are not added (they are
// unobservable); they are listed in the summary and left unchanged.
//
// Example:
//   plucker::BundleAdjustmentOptions options;
//   options.loss = plucker::RobustLoss::kCauchy;
//   plucker::OneLineProgress progress(&std::cerr);
//   options.callbacks.push_back(&progress);
//   plucker::BundleAdjustmentSummary summary = plucker::AdjustBundle(options, &model);
//   if (!summary.ok) { std::cerr << summary.message << "\n"; return 1; }
//   std::cout << summary.Report();
//
// Linear solver (options.linear_solver unset = automatic, ChooseLinearSolver in linear_solver_choice.h):
// points and lines are always eliminated first (Schur); ITERATIVE_SCHUR (SCHUR_JACOBI) for long tracks or
// many free camera blocks, DENSE_SCHUR for a small reduced camera matrix, SPARSE_SCHUR otherwise.
//
// This header is the entry point. It includes the pieces a caller uses, one concept each:
//   bundle_adjustment_options.h   BundleAdjustmentOptions, RobustLoss, GaugeFixing, ParseRobustLoss,
//                                 ParseLinearSolver, HoldsAllIntrinsics, ConstantIntrinsics
//   bundle_adjustment_summary.h   BundleAdjustmentSummary and its Report()
//   intrinsics_constraint.h       IntrinsicsConstraintReport (summary.intrinsics: how well the data
//                                 determine each freed intrinsic, the poorly constrained ones flagged)
//   linear_solver_choice.h        LinearSolverStats, ChooseLinearSolver, SetLinearSolver
//   one_line_progress.h           OneLineProgress (console progress callback)
// and the adjuster's own parts, not included here:
//   bundle_adjustment_checks.h    CheckModelForAdjustment (what Build refuses)
//   gauge_pose_manifold.h         PoseManifold, GaugePoseManifold, ChoosePoseGauge
// Whether a refinement would move nothing (the pipeline's policy) is plucker::steps::NoOpRefinementReason
// (plugins/steps/plucker/steps/refinement_policy.h).

#include <ceres/cost_function.h>
#include <ceres/iteration_callback.h>
#include <ceres/ordered_groups.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <ceres/types.h>

#include <Eigen/Core>
#include <array>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/ceres/bundle_adjustment_options.h"
#include "plucker/ceres/bundle_adjustment_summary.h"
#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/linear_solver_choice.h"
#include "plucker/ceres/one_line_progress.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {

class BundleAdjuster {
 public:
  explicit BundleAdjuster(BundleAdjustmentOptions options);
  ~BundleAdjuster();
  BundleAdjuster(const BundleAdjuster&) = delete;
  BundleAdjuster& operator=(const BundleAdjuster&) = delete;

  // Checks the model and builds the problem; the model must outlive the adjuster and not change until
  // Solve() returns. On error nothing is built.
  Status Build(colmap::Reconstruction* reconstruction);
  // The problem (after a successful Build), e.g. to add more residuals before solving. Its parameter
  // blocks are the adjuster's own copies of the model's values (written back by Solve): a point's is
  // point_block(id). It does not own cost functions (Problem::Options::cost_function_ownership is
  // DO_NOT_TAKE_OWNERSHIP): pass a new one through AdoptCostFunction, or keep it alive yourself until
  // the adjuster is destroyed or built again. Loss functions and manifolds it owns.
  ceres::Problem* problem() { return problem_.get(); }
  // Takes ownership of `cost` (deleted with the problem) and returns it, for problem()->AddResidualBlock.
  ceres::CostFunction* AdoptCostFunction(ceres::CostFunction* cost);
  // The parameter block of point `id` (3 doubles, xyz) in problem(), or nullptr if it is not in it.
  double* point_block(colmap::point3D_t id);
  // Solves and writes poses (normalised quaternions), intrinsics, points and lines back into the model;
  // updates each point's and line's error field (mean reprojection error, pixels).
  BundleAdjustmentSummary Solve();
  const BundleAdjustmentSummary& summary() const { return summary_; }

 private:
  // Blocks point into parameters_ (see CopyParameterBlocks: one buffer, ordered by kind and id).
  struct PoseBlock {
    double* pose = nullptr;  // 7: q_w, q_x, q_y, q_z, t_x, t_y, t_z (cam_from_world)
  };
  struct LineBlock {
    double* x = nullptr;  // kOrthonormalLineAmbientSize
    LineAnchor anchor;
  };
  struct Observation {
    ceres::ResidualBlockId id;
    colmap::point3D_t element_id;  // point or line id
  };

  // The observable points and lines (seen from two distinct centres), in id order, and the images and
  // cameras they use.
  struct Selection {
    std::vector<colmap::point3D_t> point_ids;
    std::vector<colmap::line3D_t> line_ids;
    std::set<colmap::image_t> used_images;
    std::set<colmap::camera_t> used_cameras;
  };

  // Build's steps, in the order Build takes them. The order in which blocks and residuals enter the
  // problem is the order of the solve's parameter blocks and residuals (and so of its rounding): point
  // residuals (point by point, each with its pose, xyz and intrinsics blocks), then line by line its
  // block and its residuals; then manifolds and constant blocks; then the gauge.
  void Clear();
  Status Refuse(const std::string& why);  // summary_.message = "refusing to adjust: " + why
  Selection SelectObservable(const std::map<colmap::image_t, Eigen::Vector3d>& centers, double scale);
  Status CopyParameterBlocks(const Selection& selection, double scale, bool intrinsics_in_costs);
  // At the slots of EliminationSlots for `work_items` (elimination_slots.h).
  void CopyPointBlocks(const std::vector<colmap::point3D_t>& ids, int work_items, double** next);
  Status CopyLineBlocks(const std::vector<colmap::line3D_t>& ids, double scale, int work_items, double** next);
  void CopyPoseBlocks(const std::set<colmap::image_t>& ids, double** next);
  void CopyIntrinsicsBlocks(const std::set<colmap::camera_t>& ids, double** next);
  void AddPointResiduals(ceres::LossFunction* loss, bool intrinsics_in_costs);
  void AddLineResiduals(ceres::LossFunction* loss, bool intrinsics_in_costs);
  void AddSampleResiduals(colmap::line3D_t id, const colmap::LineSegment2D& segment, const colmap::Camera& camera,
                          double* pose, const LineBlock& block, double weight, ceres::LossFunction* loss);
  void SetPoseManifolds();
  void SetIntrinsicsManifolds();
  void SetStructureConstant();
  int FixGauge(const std::map<colmap::image_t, Eigen::Vector3d>& centers);  // held coordinates (0 or 1)
  void CountProblem(int gauge_held_coordinates);

  // Solve's steps.
  ceres::Solver::Options SolverOptions() const;
  std::shared_ptr<ceres::ParameterBlockOrdering> EliminationOrdering() const;
  void WriteBack();
  // Raw (no loss) Σ r² of the point and line residuals, and per-element error sums when `write` is set.
  void EvaluateRms(bool write, double* rms_point, double* rms_line);
  // The raw residuals of `observations`, two per observation, in their order (one multithreaded
  // evaluation).
  void RawResiduals(const std::vector<Observation>& observations, std::vector<double>* residuals);
  // How well the freed intrinsics are determined at the solution (intrinsics_constraint.h); empty
  // when every intrinsic is held.
  IntrinsicsConstraintReport AnalyseIntrinsics() const;

  BundleAdjustmentOptions options_;
  colmap::Reconstruction* reconstruction_ = nullptr;
  std::vector<std::unique_ptr<ceres::CostFunction>> cost_functions_;  // before problem_: outlive it
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double> parameters_;                             // every parameter block (allocated once per Build)
  std::vector<std::pair<colmap::point3D_t, double*>> points_;  // xyz, in id order
  std::map<colmap::image_t, PoseBlock> poses_;
  std::map<colmap::line3D_t, LineBlock> lines_;
  std::map<colmap::camera_t, double*> intrinsics_;  // only when some intrinsics are refined
  std::vector<Observation> point_observations_;
  std::vector<Observation> line_observations_;
  std::vector<Observation> sample_observations_;  // interior samples (use_segment_samples): not in the RMS
  LinearSolverStats solver_stats_;
  int num_threads_ = 1;
  bool gauge_free_ = false;  // free poses with GaugeFixing::kNone and nothing constant pinning the frame
  BundleAdjustmentSummary summary_;
};

// Build + Solve. On a Build error, summary.ok is false and summary.message says why.
BundleAdjustmentSummary AdjustBundle(const BundleAdjustmentOptions& options, colmap::Reconstruction* reconstruction);

}  // namespace plucker
