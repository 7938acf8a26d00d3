// `plucker evaluate`: an estimated model against a reference.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"

namespace plucker::cli {

namespace {

const char kHelp[] =
    "usage: plucker evaluate --reference DIR --estimate DIR [--json FILE] [--frame world|normalized]\n"
    "                        [--no-align]\n"
    "\n"
    "Lines matched by LINE3D_ID: d_E, d_o, d_QR, angle (deg) and distance between the infinite lines,\n"
    "endpoint distances; points matched by POINT3D_ID: 3D error; reprojection RMS of the estimate's\n"
    "points and lines. Summaries (count, RMS, median) are printed; --json writes them with the per-line\n"
    "and per-point values. --frame world (default) measures in the world frame as given; normalized\n"
    "first maps both models by the similarity that puts the reference camera centres' centroid at the\n"
    "origin with mean distance 1. The estimate is first aligned to the reference by the similarity that\n"
    "best maps its camera centres onto the reference's (the gauge of refined poses); --no-align skips it.\n";

}  // namespace

int RunEvaluate(int argc, char** argv) {
  Arguments args(argc, argv, {"reference", "estimate", "json", "frame"}, {"no-align", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  const std::string frame_name = args.Get("frame", "world");
  if (!args.ok() || !args.Has("reference") || !args.Has("estimate") ||
      (frame_name != "world" && frame_name != "normalized")) {
    std::cerr << "plucker evaluate: "
              << (!args.ok() ? args.error() : (frame_name != "world" && frame_name != "normalized")
                                                  ? "--frame must be world or normalized"
                                                  : "--reference and --estimate are required")
              << "\n" << kHelp;
    return 2;
  }
  colmap::Reconstruction reference, estimate;
  if (!ReadModelOrSay(args.Get("reference", ""), &reference, "evaluate") ||
      !ReadModelOrSay(args.Get("estimate", ""), &estimate, "evaluate")) {
    return 1;
  }
  const pipeline::ModelEvaluation evaluation = pipeline::EvaluateModel(
      reference, estimate, frame_name == "world" ? pipeline::EvaluationFrame::kWorld : pipeline::EvaluationFrame::kNormalized,
      !args.Has("no-align"));
  PrintEvaluation(evaluation);
  if (args.Has("json")) {
    std::string error;
    if (!WriteFileAtomically(args.Get("json", ""), EvaluationJson(evaluation), &error)) {
      std::cerr << "plucker evaluate: " << error << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace plucker::cli
