#include "options_refine.h"

#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "option_checks.h"
#include "plucker/steps/refine.h"

namespace plucker::cli {

namespace {

const char kAuto[] = "auto";
const char kSparseSchur[] = "sparse_schur";
const char kDenseSchur[] = "dense_schur";
const char kIterativeSchur[] = "iterative_schur";

}  // namespace

void AddRefineOptions(CLI::App* app, RefineFlags* flags) {
  const char* group = "Refinement";
  app->add_flag("--refine-poses", flags->refine_poses,
                "refine the poses too (the gauge is fixed by the first image and one coordinate of the farthest)")
      ->group(group);
  app->add_flag("--refine-intrinsics", flags->refine_intrinsics,
                "refine the intrinsics as COLMAP does by default: focal length and distortion, principal point held")
      ->group(group);
  app->add_flag("--refine-focal", flags->refine_focal, "refine the focal length(s)")->group(group);
  app->add_flag("--refine-principal-point", flags->refine_principal_point,
                "refine the principal point (barely constrained by real data: it drifts)")
      ->group(group);
  app->add_flag("--refine-extra-params", flags->refine_extra_params, "refine the distortion (extra) parameters")
      ->group(group);
  app->add_flag("--verbose", flags->verbose, "let Ceres' own log through (every iteration, warnings)")->group(group);
  const CLI::Validator loss_spec(
      [](std::string& text) {
        ResidualLoss loss;
        std::string error;
        return ParseResidualLoss(text, &loss, &error) ? std::string() : error;
      },
      "auto|none|huber[:PX]|cauchy[:PX]");
  app->add_option(
         "--loss", flags->loss,
         "robust loss on the reprojection errors; PX: where it flattens (default 1 px); auto (default): Cauchy "
         "flattening at max(1 px, twice each kind's residual scale, 1.4826 x median, measured before the solve)")
      ->type_name("LOSS")
      ->check(loss_spec)
      ->group(group);
  app->add_option("--point-loss", flags->point_loss,
                  "the points' own robust loss (default: --loss); PX: where it flattens (default 1 px)")
      ->type_name("LOSS")
      ->check(loss_spec)
      ->group(group);
  app->add_option("--line-loss", flags->line_loss,
                  "the lines' own robust loss (default: --loss); PX: where it flattens (default 1 px)")
      ->type_name("LOSS")
      ->check(loss_spec)
      ->group(group);
  app->add_flag("--filter-outliers", flags->filter_outliers,
                "solve, take out the observations above max(1 px, K sigma) of their kind (sigma from the median "
                "residual), solve again (COLMAP's filtering between passes, with a measured threshold)")
      ->group(group);
  app->add_option("--filter-sigmas", flags->filter_sigmas, "--filter-outliers' K")
      ->type_name("K")
      ->check(FiniteInRange(0.0, 1000.0))
      ->group(group);
  app->add_flag("--no-points-first", flags->no_points_first,
                "solve the joint problem from the input directly; by default, with poses and an intrinsic free and "
                "both points and lines, the points are solved first and the lines re-fitted to those cameras")
      ->group(group);
  app->add_option("--max-line-sigma", flags->max_line_sigma,
                  "when the cameras move, lines whose views leave them uncertain by more than this fraction of "
                  "their depth per pixel of noise stay out of the cameras' solve and are re-fitted to its cameras "
                  "(0: every line in)")
      ->type_name("FRACTION")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--line-weight", flags->line_weight,
                  "every line residual's cost times this, against the points' (after its loss)")
      ->type_name("W")
      ->check(FinitePositive())
      ->group(group);
  app->add_option("--solver", flags->solver,
                  "Ceres linear solver; auto: dense_schur for up to 200 free camera blocks, iterative_schur for "
                  "very long tracks or over 2000 blocks, else sparse_schur (default auto)")
      ->type_name("SOLVER")
      ->check(OneOf({kAuto, kSparseSchur, kDenseSchur, kIterativeSchur}))
      ->group(group);
  app->add_option("--threads", flags->threads, "Ceres threads (0, the default: all cores)")
      ->type_name("N")
      ->check(IntegerInRange(0, kMaxThreads))
      ->group(group);
}

std::optional<model::ObservationFilterOptions> ToObservationFilter(const RefineFlags& flags) {
  if (!flags.filter_outliers) return std::nullopt;
  model::ObservationFilterOptions filter;
  filter.sigma_multiple = flags.filter_sigmas;
  return filter;
}

BundleAdjustmentOptions ToBundleAdjustmentOptions(const RefineFlags& flags) {
  // The step's defaults (steps::DefaultRefineOptions, also Python's), each flag freeing what it names.
  BundleAdjustmentOptions options = steps::DefaultRefineOptions();
  if (flags.refine_poses) options.constant_poses = false;
  if (flags.refine_intrinsics || flags.refine_focal) options.refine_focal_length = true;
  if (flags.refine_principal_point) options.refine_principal_point = true;
  if (flags.refine_intrinsics || flags.refine_extra_params) options.refine_extra_params = true;
  options.verbose = flags.verbose;
  std::string error;
  ResidualLoss shared;
  ParseResidualLoss(flags.loss, &shared, &error);  // checked at parse time
  SetSharedLoss(shared, &options);
  for (const auto& [text, kind] :
       {std::pair{&flags.point_loss, &options.point_loss}, std::pair{&flags.line_loss, &options.line_loss}}) {
    if (text->empty()) continue;
    ResidualLoss loss;
    ParseResidualLoss(*text, &loss, &error);  // checked at parse time
    *kind = loss;
  }
  options.line_weight = flags.line_weight;
  options.points_first = !flags.no_points_first;
  options.max_line_sigma = flags.max_line_sigma;
  ParseLinearSolver(flags.solver, &options.linear_solver);  // checked at parse time
  options.num_threads = flags.threads;
  return options;
}

}  // namespace plucker::cli
