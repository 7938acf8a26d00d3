#pragma once

// How the bundle adjuster's linear solver and preconditioner are chosen when
// BundleAdjustmentOptions::linear_solver is unset ("--solver auto"), from the size and shape of the
// problem. Points and lines are always eliminated first (Schur); the choice is among the three Schur
// solvers. The rule, measured in docs/ceres.md ("Choosing the linear solver"):
//  - ITERATIVE_SCHUR + SCHUR_JACOBI when tracks are long: forming the reduced camera matrix costs
//    Σ (track length)² block products, an implicit Schur product Σ track length, so when the
//    observation-weighted mean track length exceeds kIterativeMeanTrack the conjugate gradients win;
//    also when there are more than kIterativeCameraBlocks free camera blocks (the factorisation no longer
//    fits comfortably);
//  - DENSE_SCHUR when the reduced camera matrix is small (≤ kDenseCameraBlocks free blocks) — a dense
//    Cholesky of at most a few hundred rows, and none of the sparse structure's bookkeeping;
//  - SPARSE_SCHUR otherwise.

#include <ceres/solver.h>
#include <ceres/types.h>

namespace plucker {

// What the automatic linear solver choice looks at (counted by BundleAdjuster::Build).
struct LinearSolverStats {
  int free_camera_blocks = 0;   // non-constant pose and intrinsics blocks (the reduced system's blocks)
  double observations = 0.0;    // residual blocks on eliminated (point / line) blocks
  double squared_tracks = 0.0;  // Σ over points and lines of (track length)²
};
constexpr int kDenseCameraBlocks = 200;
constexpr int kIterativeCameraBlocks = 2000;
constexpr double kIterativeMeanTrack = 100.0;
ceres::LinearSolverType ChooseLinearSolver(const LinearSolverStats& stats);

// Sets solver->linear_solver_type to `type` and, for ITERATIVE_SCHUR, the SCHUR_JACOBI preconditioner
// (the other fields, including the elimination ordering, are left as they are).
void SetLinearSolver(ceres::LinearSolverType type, ceres::Solver::Options* solver);

}  // namespace plucker
