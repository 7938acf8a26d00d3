// `plucker run` (the pipeline on a model directory) and `plucker demo` (the pipeline on a simulated
// scene, the README's first Quick start command).
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::cli {

namespace {

const char kRunHelp[] =
    "usage: plucker run --input DIR --output DIR [--lines METHOD] [--points METHOD] [--no-refine]\n"
    "                   [--refine-poses] [--refine-intrinsics] [--loss none|huber[:PX]|cauchy[:PX]]\n"
    "                   [--solver sparse_schur|iterative_schur] [--threads N] [--format txt|bin]\n"
    "                   [--overwrite] [--quiet]\n"
    "\n"
    "The pipeline: triangulate every point and line track (see triangulate --help), refine them jointly\n"
    "(see refine --help; --no-refine skips it), then, when DIR has a `reference` model beside it (as\n"
    "`plucker simulate` and `plucker import-vgg` write), evaluate against it, printing the summary and\n"
    "writing OUTPUT/evaluation.json.\n";

const char kDemoHelp[] =
    "usage: plucker demo [--output DIR] [--scene planes|box] [--views N] [--lines N] [--points N]\n"
    "                    [--noise PX] [--seed S] [--quiet]\n"
    "\n"
    "The main job on an embedded default: simulates a scene (default: two orthogonal walls, 8 views,\n"
    "40 lines, 200 points, 0.5 px noise), runs the pipeline on it (triangulate, refine; poses are refined\n"
    "too when --pose-noise perturbs them) and prints the evaluation against the\n"
    "ground truth. Without --output it works in a temporary directory that it removes afterwards.\n";

struct PipelineOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement;
};

// The output policy has been applied by the caller.
int RunPipeline(const std::string& input, const std::string& output, const PipelineOptions& options,
                colmap::ModelFormat format, const char* command) {
  std::string error;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(input, &model, command)) return 1;
  if (!TriangulateStep(options.triangulate, &model, command)) return 2;
  if (options.refine && !RefineStep(options.refinement, options.triangulate.quiet, &model, command)) return 1;
  if (!WriteModelOrSay(output, model, format, command) || !CarryImageMaps(input, output, command)) return 1;
  const std::string reference_dir = ReferenceBeside(input);
  if (reference_dir.empty()) return 0;
  colmap::Reconstruction reference;
  if (!ReadModelOrSay(reference_dir, &reference, command)) return 1;
  const pipeline::ModelEvaluation evaluation = pipeline::EvaluateModel(reference, model, pipeline::EvaluationFrame::kWorld);
  PrintEvaluation(evaluation);
  if (!WriteFileAtomically(output + "/evaluation.json", EvaluationJson(evaluation), &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int RunRun(int argc, char** argv) {
  Arguments args(argc, argv, {"input", "output", "lines", "points", "format", "loss", "solver", "threads"},
                 {"overwrite", "quiet", "help", "no-refine", "refine-poses", "refine-intrinsics"});
  if (args.Has("help")) {
    std::cout << kRunHelp;
    return 0;
  }
  ModelPaths paths;
  if (const int rc = ParseModelPaths(args, "run", kRunHelp, &paths)) return rc;
  PipelineOptions options;
  options.triangulate.line_method = args.Get("lines", options.triangulate.line_method);
  options.triangulate.point_method = args.Get("points", options.triangulate.point_method);
  options.triangulate.quiet = args.Has("quiet");
  options.refine = !args.Has("no-refine");
  if (!ParseRefineOptions(args, &options.refinement, "run")) return 2;
  return RunPipeline(paths.input, paths.output, options, paths.format, "run");
}

int RunDemo(int argc, char** argv) {
  Arguments args(argc, argv, {"output", "scene", "views", "lines", "points", "noise", "pose-noise", "camera", "seed"},
                 {"quiet", "help"});
  if (args.Has("help")) {
    std::cout << kDemoHelp;
    return 0;
  }
  pipeline::SimulationOptions simulation;
  if (!ParseSimulationOptions(args, &simulation)) {
    std::cerr << "plucker demo: " << args.error() << "\n" << kDemoHelp;
    return 2;
  }
  std::string dir = args.Get("output", "");
  const bool temporary = dir.empty();
  if (temporary) {
    char pattern[] = "/tmp/plucker-demo-XXXXXX";
    if (!::mkdtemp(pattern)) {
      std::cerr << "plucker demo: cannot create a temporary directory\n";
      return 1;
    }
    dir = pattern;
  }
  std::cout << "demo: " << simulation.scene << " scene, " << simulation.views << " views, " << simulation.lines
            << " lines, " << simulation.points << " points, noise " << simulation.noise_px << " px"
            << (temporary ? "" : " in " + dir) << "\n";
  int rc = SimulateInto(dir, simulation, colmap::ModelFormat::kText, false, "demo");
  if (rc == 0) {
    PipelineOptions options;
    options.triangulate.quiet = args.Has("quiet");
    options.refinement.constant_poses = simulation.pose_noise_deg == 0.0;  // perturbed poses get refined
    options.refinement.constant_intrinsics = true;
    rc = RunPipeline(dir + "/input", dir + "/output", options, colmap::ModelFormat::kText, "demo");
  }
  if (temporary) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return rc;
}

}  // namespace plucker::cli
