// `plucker refine`: the Ceres bundle adjuster on a model directory.
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_refine.h"

namespace plucker::cli {

namespace {

struct RefineArgs {
  ModelPathOptions paths;
  RefineFlags refine;
  bool quiet = false;
};

int Refine(const RefineArgs& args) {
  if (const int rc = ApplyOutputPolicy(args.paths, "refine")) return rc;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(args.paths.input, &model, "refine")) return 1;
  if (!RefineStep(ToBundleAdjustmentOptions(args.refine), args.quiet, &model, "refine")) return 1;
  return WriteModelOrSay(args.paths.output, model, args.paths.Format(), "refine") &&
                 CarryImageMaps(args.paths.input, args.paths.output, "refine")
             ? 0
             : 1;
}

}  // namespace

Command AddRefine(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "refine", "bundle adjustment of points, lines (and optionally poses, intrinsics) with Ceres");
  sub->footer(
      "Refines the model's 3D points and lines (and, if asked, poses and intrinsics) jointly by\n"
      "minimising point and line reprojection errors (plugins/ceres/plucker/ceres/bundle_adjuster.h).\n"
      "With free poses the gauge is fixed by the first image and one coordinate of the farthest one.\n"
      "Input values that are NaN/Inf are refused before anything runs; points and lines seen from\n"
      "fewer than two distinct centres are reported and left as they are.");
  auto args = std::make_shared<RefineArgs>();
  AddModelPathOptions(sub, &args->paths);
  AddRefineOptions(sub, &args->refine);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Refine(*args); }};
}

}  // namespace plucker::cli
