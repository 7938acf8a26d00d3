#include "plucker/ceres/linear_solver_choice.h"

namespace plucker {

ceres::LinearSolverType ChooseLinearSolver(const LinearSolverStats& stats) {
  const double mean_track = stats.observations > 0.0 ? stats.squared_tracks / stats.observations : 0.0;
  if (stats.free_camera_blocks > kIterativeCameraBlocks || mean_track > kIterativeMeanTrack)
    return ceres::ITERATIVE_SCHUR;
  if (stats.free_camera_blocks <= kDenseCameraBlocks) return ceres::DENSE_SCHUR;
  return ceres::SPARSE_SCHUR;
}

void SetLinearSolver(ceres::LinearSolverType type, ceres::Solver::Options* solver) {
  solver->linear_solver_type = type;
  if (solver->linear_solver_type == ceres::ITERATIVE_SCHUR) solver->preconditioner_type = ceres::SCHUR_JACOBI;
}

}  // namespace plucker
