// `plucker refine`: the Ceres bundle adjuster on a model directory.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"

namespace plucker::cli {

int RunRefine(int argc, char** argv) {
  static const char kHelp[] =
      "usage: plucker refine --input DIR --output DIR [--refine-poses] [--refine-intrinsics]\n"
      "                      [--loss none|huber[:PX]|cauchy[:PX]] [--solver sparse_schur|iterative_schur]\n"
      "                      [--threads N] [--format txt|bin] [--overwrite] [--quiet]\n"
      "\n"
      "Refines the model's 3D points and lines (and, if asked, poses and intrinsics) jointly by\n"
      "minimising point and line reprojection errors (plugins/ceres/plucker/ceres/bundle_adjuster.h).\n"
      "With free poses the gauge is fixed by the first image and one coordinate of the farthest one.\n"
      "Input values that are NaN/Inf are refused before anything runs; points and lines seen from\n"
      "fewer than two distinct centres are reported and left as they are. Defaults: no robust loss,\n"
      "sparse_schur (iterative_schur for very large scenes), 2 threads.\n";
  Arguments args(argc, argv, {"input", "output", "loss", "solver", "threads", "format"},
                 {"refine-poses", "refine-intrinsics", "overwrite", "quiet", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  BundleAdjustmentOptions options;
  if (!ParseRefineOptions(args, &options, "refine")) return 2;
  ModelPaths paths;
  if (const int rc = ParseModelPaths(args, "refine", kHelp, &paths)) return rc;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(paths.input, &model, "refine")) return 1;
  if (!RefineStep(options, args.Has("quiet"), &model, "refine")) return 1;
  return WriteModelOrSay(paths.output, model, paths.format, "refine") && CarryImageMaps(paths.input, paths.output, "refine")
             ? 0
             : 1;
}

}  // namespace plucker::cli
