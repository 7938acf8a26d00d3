// `plucker run` (the pipeline on a model directory) and `plucker demo` (the pipeline on a simulated
// scene, the README's first Quick start command).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "evaluation_json.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_refine.h"
#include "options_simulation.h"
#include "options_triangulation.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::cli {

namespace {

struct PipelineOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement;
};

// The output policy has been applied by the caller.
int RunPipeline(const std::string& input, const std::string& output, const PipelineOptions& options,
                colmap::ModelFormat format, const char* command) {
  colmap::Reconstruction model;
  if (!ReadModelOrSay(input, &model, command)) return 1;
  if (!TriangulateStep(options.triangulate, &model, command)) return 2;
  // With poses and intrinsics fixed, refinement only re-solves each point's and line's own problem,
  // which trifocal / ml have just solved: skip it (it cost ~40 % of the run) and say so.
  const bool points_at_optimum = options.triangulate.point_method == "trifocal" || options.triangulate.point_method == "ml";
  const bool lines_at_optimum = options.triangulate.line_method == "ml";
  const std::string no_op =
      options.refine ? NoOpRefinementReason(options.refinement, model, points_at_optimum, lines_at_optimum) : "";
  if (!no_op.empty()) {
    if (!options.triangulate.quiet) std::cerr << "refinement skipped: it would move nothing: " << no_op << "\n";
  } else if (options.refine && !RefineStep(options.refinement, options.triangulate.quiet, &model, command)) {
    return 1;
  }
  if (!WriteModelOrSay(output, model, format, command) || !CarryImageMaps(input, output, command)) return 1;
  const std::string reference_dir = ReferenceBeside(input);
  if (reference_dir.empty()) return 0;
  colmap::Reconstruction reference;
  if (!ReadModelOrSay(reference_dir, &reference, command)) return 1;
  const pipeline::ModelEvaluation evaluation = pipeline::EvaluateModel(reference, model, pipeline::EvaluationFrame::kWorld);
  PrintEvaluation(evaluation);
  const colmap::Status status = colmap::WriteFilesAtomically({{output + "/evaluation.json", EvaluationJson(evaluation)}});
  if (!status.ok()) {
    std::cerr << "plucker " << command << ": " << status.message() << "\n";
    return 1;
  }
  return 0;
}

struct RunArgs {
  ModelPathOptions paths;
  TriangulateOptions triangulate;
  bool no_refine = false;
  RefineFlags refine;
};

int Run(const RunArgs& args) {
  if (const int rc = ApplyOutputPolicy(args.paths, "run")) return rc;
  PipelineOptions options;
  options.triangulate = args.triangulate;
  options.refine = !args.no_refine;
  options.refinement = ToBundleAdjustmentOptions(args.refine);
  return RunPipeline(args.paths.input, args.paths.output, options, args.paths.Format(), "run");
}

struct DemoArgs {
  ModelPathOptions paths;  // --output (optional), --format, --overwrite
  pipeline::SimulationOptions simulation;
  bool quiet = false;
};

int Demo(const DemoArgs& args) {
  const pipeline::SimulationOptions& simulation = args.simulation;
  std::string dir = args.paths.output;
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
  int rc = SimulateInto(dir, simulation, args.paths.Format(), args.paths.overwrite, "demo");
  if (rc == 0) {
    PipelineOptions options;
    options.triangulate.quiet = args.quiet;
    options.refinement.constant_poses = simulation.pose_noise_deg == 0.0;  // perturbed poses get refined
    options.refinement.constant_intrinsics = true;
    rc = RunPipeline(dir + "/input", dir + "/output", options, args.paths.Format(), "demo");
  }
  if (temporary) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return rc;
}

}  // namespace

Command AddRun(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "run", "the pipeline: triangulate, refine, then evaluate against a reference beside the input");
  sub->footer(
      "The pipeline: triangulate every point and line track (as triangulate does), refine them jointly\n"
      "(as refine does; --no-refine skips it), then, when --input has a `reference` model beside it (as\n"
      "`plucker simulate` and `plucker import-vgg` write), evaluate against it, printing the summary and\n"
      "writing OUTPUT/evaluation.json (see evaluate --help).\n"
      "When poses and intrinsics are fixed, no robust loss is asked for and the points (trifocal or ml,\n"
      "undistorted cameras) and lines (ml) are already at their own reprojection-error minimum, the\n"
      "refinement would move nothing: it is skipped, with a message saying so.");
  auto args = std::make_shared<RunArgs>();
  AddModelPathOptions(sub, &args->paths);
  AddTriangulationOptions(sub, &args->triangulate);
  sub->add_flag("--no-refine", args->no_refine, "skip the refinement: triangulate and evaluate only")
      ->group("Refinement");
  AddRefineOptions(sub, &args->refine);
  AddQuietFlag(sub, &args->triangulate.quiet);
  return {sub, [args] { return Run(*args); }};
}

Command AddDemo(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "demo", "the main job on an embedded default: simulate a scene, run the pipeline, evaluate");
  sub->footer(
      "The main job on an embedded default: simulates a scene (as simulate does, with the options\n"
      "above), runs the pipeline on it (triangulate, refine; poses are refined too when --pose-noise\n"
      "perturbs them) and prints the evaluation against the ground truth. With --output it writes\n"
      "OUTPUT/input, OUTPUT/reference and OUTPUT/output; without, it works in a temporary directory\n"
      "that it removes afterwards.");
  auto args = std::make_shared<DemoArgs>();
  AddModelOutputOptions(sub, &args->paths, /*output_required=*/false,
                        "where to keep OUTPUT/input, /reference and /output (default: a temporary directory, removed)");
  AddSimulationOptions(sub, &args->simulation);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Demo(*args); }};
}

}  // namespace plucker::cli
