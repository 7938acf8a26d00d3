#pragma once

// The bundle-adjustment options shared by `refine` and `run`: --refine-poses, --refine-intrinsics (COLMAP's
// default: focal length and extra parameters, principal point held), --refine-focal,
// --refine-principal-point, --refine-extra-params, --loss auto|none|huber[:PX]|cauchy[:PX] (default auto), --point-loss
// and
// --line-loss (each kind's own, default --loss), --line-weight W, --filter-outliers [--filter-sigmas K],
// --solver
// auto|sparse_schur|dense_schur|iterative_schur, --threads N, --verbose (Ceres' own
// log). Points and lines are always refined. Values are checked at parse time, so the conversion cannot fail.
#include <string>

#include <optional>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/model/observation_filter.h"

namespace CLI {
class App;
}

namespace plucker::cli {

struct RefineFlags {
  bool refine_poses = false;
  bool refine_intrinsics = false;
  bool refine_focal = false;
  bool refine_principal_point = false;
  bool refine_extra_params = false;
  bool verbose = false;
  std::string loss = "auto";  // ParseResidualLoss (bundle_adjustment_options.h)
  std::string point_loss;     // empty: --loss
  std::string line_loss;      // empty: --loss
  double line_weight = 1.0;
  bool filter_outliers = false;  // two passes with filtering between them (model/observation_filter.h)
  double filter_sigmas = 3.0;
  bool no_points_first = false;  // BundleAdjustmentOptions::points_first off (steps/refine.h)
  double max_line_sigma = BundleAdjustmentOptions().max_line_sigma;  // steps/refine.h, HoldOutApplies
  std::string solver = "auto";  // ChooseLinearSolver (plucker/ceres/linear_solver_choice.h)
  int threads = 0;              // 0: the machine's cores
};

void AddRefineOptions(CLI::App* app, RefineFlags* flags);
BundleAdjustmentOptions ToBundleAdjustmentOptions(const RefineFlags& flags);
// The filter between passes, or nullopt for one pass (--filter-outliers not given).
std::optional<model::ObservationFilterOptions> ToObservationFilter(const RefineFlags& flags);

}  // namespace plucker::cli
