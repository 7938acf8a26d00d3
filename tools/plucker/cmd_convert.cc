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
  colmap::ModelFormat format;
  if (!args.ok() || !args.Has("input") || !args.Has("output") || !args.Has("format") ||
      !colmap::ParseModelFormat(args.Get("format", ""), &format)) {
    std::cerr << "plucker convert: " << (!args.ok() ? args.error() : "--input, --output and --format txt|bin are required")
              << "\n" << kHelp;
    return 2;
  }
  std::string error;
  if (!CheckOutputDirectory(args.Get("output", ""), args.Get("input", ""), args.Has("overwrite"), &error)) {
    std::cerr << "plucker convert: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction model;
  if (!ReadModelOrSay(args.Get("input", ""), &model, "convert")) return 1;
  return WriteModelOrSay(args.Get("output", ""), model, format, "convert") &&
                 CarryImageMaps(args.Get("input", ""), args.Get("output", ""), "convert")
             ? 0
             : 1;
}

}  // namespace plucker::cli
