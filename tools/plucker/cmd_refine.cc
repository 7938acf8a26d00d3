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
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "refine", &lock)) return rc;
  ModelInput input;
  if (!ReadInputOrSay(args.paths.input, InputChecks::kComputation, args.paths.Format(), &input, "refine")) return 1;
  // The segments are not changed (the outlier filter only takes observations out of tracks): their
  // descriptors and matches go into the output as they are.
  steps::SegmentCompanions companions;
  if (!ReadSegmentCompanionsOrSay(args.paths.input, input.model, &companions, "refine")) return 1;
  if (!RefineStep(ToBundleAdjustmentOptions(args.refine), ToObservationFilter(args.refine), args.quiet, &input.model,
                  "refine"))
    return 1;
  return WriteModelOrSay(args.paths.output, input.model, args.paths.Format(), "refine", input.maps, companions.files,
                         companions.Descriptors())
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
      "Input values that are NaN/Inf, intrinsics that are not a usable camera (a focal length of 0, a\n"
      "distortion that folds the image over) and coordinates beyond 1e100 are refused, naming the camera\n"
      "or element, before anything runs; points and lines seen from fewer than two distinct centres are\n"
      "reported and left as they are. Intrinsics follow COLMAP: --refine-intrinsics refines the focal\n"
      "length and the distortion (extra) parameters and holds the principal point; --refine-focal,\n"
      "--refine-principal-point and --refine-extra-params choose them one by one; a freed intrinsic the\n"
      "data do not determine (1 sigma, structure and poses marginalised, moves an image corner by more\n"
      "than 1 px) is named on a `poorly constrained:` line (docs/ceres.md). Ceres' own log stays\n"
      "off unless --verbose. The input's image_maps.txt, lines2D_descriptors.bin and line_matches.txt go\n"
      "into --output unchanged (its evaluation.json, which the refinement makes stale, does not).");
  auto args = std::make_shared<RefineArgs>();
  AddModelPathOptions(sub, &args->paths);
  AddRefineOptions(sub, &args->refine);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Refine(*args); }};
}

}  // namespace plucker::cli
