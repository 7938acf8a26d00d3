#pragma once

// What a bundle adjustment did (BundleAdjuster::Solve, AdjustBundle in bundle_adjuster.h): the problem's
// size, the cost and the RMS reprojection errors before and after, Ceres' own account, and Report(),
// the few lines the CLI prints.
//
// Conventions: costs are Ceres' ½ Σ ρ(|r|²) (with the robust loss if any); RMS errors are without the
// loss, in pixels (points: of the distorted image; lines: perpendicular endpoint distances in the
// pinhole image); counts are of what was added to the problem (unobservable points and lines are only
// listed). On a refusal or a failure `ok` is false and `message` says why; the other fields are then
// those reached so far.

#include <ceres/solver.h>
#include <ceres/types.h>

#include <string>
#include <vector>

#include "plucker/ceres/intrinsics_constraint.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {

struct BundleAdjustmentSummary {
  bool ok = false;      // solved (a usable solution was written back)
  std::string message;  // why not, or Ceres' message
  int num_images = 0;
  int num_cameras = 0;
  int num_points = 0;  // added to the problem
  int num_lines = 0;
  int num_point_observations = 0;
  int num_line_observations = 0;  // segments
  int num_segment_samples = 0;    // their interior samples in the problem (use_segment_samples)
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
  // With some intrinsics freed: how well the data determine each of them (intrinsics_constraint.h).
  IntrinsicsConstraintReport intrinsics;

  std::string Report() const;  // a few lines for the CLI
};

// Copies Ceres' account of a solve run on `num_threads` threads into `summary`: costs, iterations,
// time, the linear solver used, the full report, the termination, and ok / message (ok when Ceres
// says the solution is usable). The counts and RMS errors are left as they are.
void SetSolveResult(const ceres::Solver::Summary& ceres_summary, int num_threads, BundleAdjustmentSummary* summary);

}  // namespace plucker
