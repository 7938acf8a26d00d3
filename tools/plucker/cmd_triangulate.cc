// `plucker triangulate`: every line track of a model, with the chosen method.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"

namespace plucker::cli {

namespace {

const char kHelp[] =
    "usage: plucker triangulate --input DIR --output DIR [--lines ml|opta|lina|lin|opta-enum]\n"
    "                           [--points trifocal|dlt|two-view|ml|trifocal-dense|none]\n"
    "                           [--format txt|bin] [--overwrite] [--quiet]\n"
    "\n"
    "Reads the model in DIR (COLMAP cameras/images/points3D + lines2D.txt/lines3D.txt), triangulates\n"
    "every line track (segments sharing a LINE3D_ID; cameras and poses fixed) and writes the model with\n"
    "lines3D.txt to the output directory. Tracks that cannot be triangulated are reported and skipped.\n"
    "Points are re-triangulated from their tracks (failures are reported and removed). Defaults: ml\n"
    "(maximum likelihood from the optimal algebraic line OPTa) and trifocal (the optimal correction of\n"
    "Kanatani et al.).\n";

}  // namespace

int RunTriangulate(int argc, char** argv) {
  Arguments args(argc, argv, {"input", "output", "lines", "points", "format"}, {"overwrite", "quiet", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  ModelPaths paths;
  if (const int rc = ParseModelPaths(args, "triangulate", kHelp, &paths)) return rc;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(paths.input, &model, "triangulate")) return 1;
  TriangulateOptions options;
  options.line_method = args.Get("lines", options.line_method);
  options.point_method = args.Get("points", options.point_method);
  options.quiet = args.Has("quiet");
  if (!TriangulateStep(options, &model, "triangulate")) return 2;
  return WriteModelOrSay(paths.output, model, paths.format, "triangulate") &&
                 CarryImageMaps(paths.input, paths.output, "triangulate")
             ? 0
             : 1;
}

}  // namespace plucker::cli
