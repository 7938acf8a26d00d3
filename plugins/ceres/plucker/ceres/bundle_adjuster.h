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
// track, the analytic line reprojection cost (line_reprojection_cost.h) per segment of a line track (see cost_functions.h for
// distortion), optionally under a robust loss.
//
// Gauge (when poses are free and no constant structure pins the frame): the seven degrees of freedom
// of a similarity are fixed by holding the first image (lowest id) constant and, for the image whose
// centre is farthest from it, the one translation coordinate that changes most when the scene is scaled
// about the first centre (the largest component of R₂·(C₂ − C₁)), held by that image's pose manifold
// (a 6-wide tangent space with that direction inert; why not a 5-wide one: bundle_adjuster.cc). This is COLMAP's choice (first pose +
// one coordinate of a second translation) with the second image and coordinate chosen for conditioning
// rather than by order. It does not change the minimum cost, only which member of the family of
// equivalent solutions is returned. GaugeFixing::kNone leaves the gauge to Levenberg–Marquardt's damping.
//
// Before anything is built, the model is checked: any NaN/Inf in intrinsics, poses, points, lines or in
// an observation used by a track, and intrinsics that are not a usable camera (a focal length of 0, a
// distortion outside the model's valid range: colmap::CheckCameraIntrinsics), are refused with a message
// naming the element, and nothing is solved. Points and
// lines seen from fewer than two distinct camera centres are not added (they are unobservable); they are
// listed in the summary and left unchanged.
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
// Linear solver (options.linear_solver unset = automatic, ChooseLinearSolver below): points and lines are
// always eliminated first (Schur). The rule, measured in docs/ceres.md ("Choosing the linear solver"):
//  - ITERATIVE_SCHUR + SCHUR_JACOBI when tracks are long: forming the reduced camera matrix costs
//    Σ (track length)² block products, an implicit Schur product Σ track length, so when the
//    observation-weighted mean track length exceeds kIterativeMeanTrack the conjugate gradients win;
//    also when there are more than kIterativeCameraBlocks free camera blocks (the factorisation no longer
//    fits comfortably);
//  - DENSE_SCHUR when the reduced camera matrix is small (≤ kDenseCameraBlocks free blocks) — a dense
//    Cholesky of at most a few hundred rows, and none of the sparse structure's bookkeeping;
//  - SPARSE_SCHUR otherwise.
//
// Whether a refinement would move nothing (the pipeline's policy) is plucker::steps::NoOpRefinementReason
// (plugins/steps/plucker/steps/refinement_policy.h).

#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/types.h>

#include <array>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plucker/ceres/cost_functions.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/base/status.h"

namespace plucker {

enum class RobustLoss { kNone, kHuber, kCauchy };
enum class GaugeFixing { kNone, kFirstPoseAndBaseline };

// "none", "huber", "cauchy" (the CLI's values). False for anything else.
bool ParseRobustLoss(const std::string& name, RobustLoss* loss);
// "auto" (unset), "sparse_schur", "dense_schur", "iterative_schur" (the CLI's values). False for anything else.
bool ParseLinearSolver(const std::string& name, std::optional<ceres::LinearSolverType>* solver);

// What the automatic linear solver choice looks at (counted by BundleAdjuster::Build).
struct LinearSolverStats {
  int free_camera_blocks = 0;     // non-constant pose and intrinsics blocks (the reduced system's blocks)
  double observations = 0.0;      // residual blocks on eliminated (point / line) blocks
  double squared_tracks = 0.0;    // Σ over points and lines of (track length)²
};
constexpr int kDenseCameraBlocks = 200;
constexpr int kIterativeCameraBlocks = 2000;
constexpr double kIterativeMeanTrack = 100.0;
ceres::LinearSolverType ChooseLinearSolver(const LinearSolverStats& stats);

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
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale_px = 1.0;  // where the robust loss starts to flatten, in pixels
  GaugeFixing gauge = GaugeFixing::kFirstPoseAndBaseline;
  // Scale each segment's residuals by √(length / mean length), so that a segment's squared error
  // counts in proportion to its length.
  bool weight_lines_by_length = false;
  // Unset: ChooseLinearSolver (above). SPARSE_SCHUR, DENSE_SCHUR or ITERATIVE_SCHUR (with the
  // SCHUR_JACOBI preconditioner); points and lines are eliminated first in each case.
  std::optional<ceres::LinearSolverType> linear_solver;
  int num_threads = 0;  // 0: the machine's cores (ThreadCount, plucker/base/parallel_for.h)
  int max_iterations = 100;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  // Called after every iteration (not owned), e.g. OneLineProgress.
  std::vector<ceres::IterationCallback*> callbacks;
  // Ceres' own log (glog warnings and errors, e.g. a dump of every residual block that fails to
  // evaluate: thousands of lines on a bad model) is silenced during Solve unless this is set; with it,
  // Ceres also logs every iteration (stderr). Fatal errors always show.
  bool verbose = false;
};

// True when no intrinsic parameter is refined: constant_intrinsics, or none of refine_focal_length,
// refine_principal_point, refine_extra_params. The cost functions then hold the intrinsics (no block).
bool HoldsAllIntrinsics(const BundleAdjustmentOptions& options);

struct BundleAdjustmentSummary {
  bool ok = false;      // solved (a usable solution was written back)
  std::string message;  // why not, or Ceres' message
  int num_images = 0;
  int num_cameras = 0;
  int num_points = 0;  // added to the problem
  int num_lines = 0;
  int num_point_observations = 0;
  int num_line_observations = 0;  // segments
  int num_residuals = 0;          // scalar residuals
  int num_free_parameters = 0;    // tangent-space dimension of the non-constant blocks, gauge removed
  std::vector<colmap::point3D_t> unobservable_points;
  std::vector<colmap::line3D_t> unobservable_lines;
  // Ceres' cost ½ Σ ρ(|r|²) (with the robust loss if any).
  double initial_cost = 0.0;
  double final_cost = 0.0;
  // Without the loss: points, √(mean |r|²) over observations (the RMS 2D error); lines, √(mean r²) over
  // segment endpoints (the RMS perpendicular distance). Pixels.
  double initial_rms_point_px = 0.0;
  double final_rms_point_px = 0.0;
  double initial_rms_line_px = 0.0;
  double final_rms_line_px = 0.0;
  int iterations = 0;
  double time_seconds = 0.0;  // Ceres' total time
  std::string linear_solver;  // the one used, e.g. "SPARSE_SCHUR"
  std::string ceres_report;   // Ceres' FullReport (times per phase, problem structure)
  int num_threads = 0;
  ceres::TerminationType termination = ceres::FAILURE;
  std::string termination_reason;

  std::string Report() const;  // a few lines for the CLI
};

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
  // point_block(id).
  ceres::Problem* problem() { return problem_.get(); }
  // The parameter block of point `id` (3 doubles, xyz) in problem(), or nullptr if it is not in it.
  double* point_block(colmap::point3D_t id);
  // Solves and writes poses (normalised quaternions), intrinsics, points and lines back into the model;
  // updates each point's and line's error field (mean reprojection error, pixels).
  BundleAdjustmentSummary Solve();
  const BundleAdjustmentSummary& summary() const { return summary_; }

 private:
  // Blocks point into parameters_ (see Build: one buffer, ordered by kind and id).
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

  // Raw (no loss) Σ r² of the point and line residuals, and per-element error sums when `write` is set.
  void EvaluateRms(bool write, double* rms_point, double* rms_line);

  BundleAdjustmentOptions options_;
  colmap::Reconstruction* reconstruction_ = nullptr;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double> parameters_;  // every parameter block (allocated once per Build)
  std::vector<std::pair<colmap::point3D_t, double*>> points_;  // xyz, in id order
  std::map<colmap::image_t, PoseBlock> poses_;
  std::map<colmap::line3D_t, LineBlock> lines_;
  std::map<colmap::camera_t, double*> intrinsics_;  // only when some intrinsics are refined
  std::vector<Observation> point_observations_;
  std::vector<Observation> line_observations_;
  LinearSolverStats solver_stats_;
  int num_threads_ = 1;
  BundleAdjustmentSummary summary_;
};

// Build + Solve. On a Build error, summary.ok is false and summary.message says why.
BundleAdjustmentSummary AdjustBundle(const BundleAdjustmentOptions& options, colmap::Reconstruction* reconstruction);

// A one-line progress display: rewrites one line of `out` (with '\r') after every iteration, e.g.
//   iter  12  cost 1.234567e+03  rms 0.9812 px  |Δcost|/cost 3.2e-05  tr 1.0e+04  2.3 s
// `num_residuals` (scalar residuals) turns the cost into an RMS. Call Finish() for the final newline.
class OneLineProgress : public ceres::IterationCallback {
 public:
  explicit OneLineProgress(std::ostream* out, int num_residuals = 0) : out_(out), num_residuals_(num_residuals) {}
  void set_num_residuals(int num_residuals) { num_residuals_ = num_residuals; }
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override;
  void Finish();

 private:
  std::ostream* out_;
  int num_residuals_;
  bool written_ = false;
};

}  // namespace plucker
