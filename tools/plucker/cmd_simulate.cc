// `plucker simulate`: a synthetic scene as DIR/input and DIR/reference model directories.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::cli {

namespace {

const char kHelp[] =
    "usage: plucker simulate --output DIR [--scene planes|box] [--views N] [--lines N] [--points N]\n"
    "                        [--noise PX] [--pose-noise DEG] [--camera MODEL (any COLMAP model)]\n"
    "                        [--seed S] [--format txt|bin] [--overwrite]\n"
    "\n"
    "Writes DIR/input (noisy observations, perturbed points; line tracks to triangulate) and\n"
    "DIR/reference (ground truth) as plucker model directories. Defaults: planes, 8 views, 40 lines,\n"
    "200 points, 0.5 px noise, exact poses, PINHOLE, seed 1, txt.\n";

}  // namespace

bool ParseSimulationOptions(Arguments& args, pipeline::SimulationOptions* o) {
  o->scene = args.Get("scene", o->scene);
  o->views = args.GetInt("views", o->views);
  o->lines = args.GetInt("lines", o->lines);
  o->points = args.GetInt("points", o->points);
  o->noise_px = args.GetDouble("noise", o->noise_px);
  o->pose_noise_deg = args.GetDouble("pose-noise", o->pose_noise_deg);
  o->camera_model = args.Get("camera", o->camera_model);
  o->seed = static_cast<uint64_t>(args.GetInt("seed", static_cast<int>(o->seed)));
  return args.ok();
}

int SimulateInto(const std::string& dir, const pipeline::SimulationOptions& options, colmap::ModelFormat format,
                 bool overwrite, const char* command) {
  std::string error;
  if (!CheckOutputDirectory(dir, "", overwrite, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  colmap::Reconstruction input, reference;
  if (!pipeline::SimulateModels(options, &input, &reference, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 2;
  }
  if (!WriteModelOrSay(dir + "/reference", reference, format, command) ||
      !WriteModelOrSay(dir + "/input", input, format, command)) {
    return 1;
  }
  return 0;
}

int RunSimulate(int argc, char** argv) {
  Arguments args(argc, argv, {"output", "scene", "views", "lines", "points", "noise", "pose-noise", "camera", "seed", "format"},
                 {"overwrite", "quiet", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  pipeline::SimulationOptions options;
  colmap::ModelFormat format;
  if (!ParseSimulationOptions(args, &options) || !args.Has("output") ||
      !colmap::ParseModelFormat(args.Get("format", "txt"), &format)) {
    std::cerr << "plucker simulate: "
              << (!args.ok() ? args.error() : !args.Has("output") ? "--output is required" : "--format must be txt or bin")
              << "\n" << kHelp;
    return 2;
  }
  const int rc = SimulateInto(args.Get("output", ""), options, format, args.Has("overwrite"), "simulate");
  if (rc == 0 && !args.Has("quiet")) std::cerr << "wrote " << args.Get("output", "") << "/{input,reference}\n";
  return rc;
}

}  // namespace plucker::cli
