// `plucker convert`: a model directory between the text and binary layouts.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"

namespace plucker::cli {

int RunConvert(int argc, char** argv) {
  static const char kHelp[] =
      "usage: plucker convert --input DIR --output DIR --format txt|bin [--overwrite]\n"
      "\n"
      "Rewrites the model (cameras, images, points3D, lines2D.txt, lines3D.txt) in the chosen COLMAP layout.\n"
      "Values are kept bit-exactly.\n";
  Arguments args(argc, argv, {"input", "output", "format"}, {"overwrite", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  ModelPaths paths;
  if (const int rc = ParseModelPaths(args, "convert", kHelp, &paths, /*format_required=*/true)) return rc;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(paths.input, &model, "convert")) return 1;
  return WriteModelOrSay(paths.output, model, paths.format, "convert") &&
                 CarryImageMaps(paths.input, paths.output, "convert")
             ? 0
             : 1;
}

}  // namespace plucker::cli
