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
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker::cli {

namespace {

struct PipelineOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement;
};

// The output is locked and its policy applied by the caller. Every input — the model, its image maps,
// the reference beside it — is read and checked before any work, and the model, its image maps and
// evaluation.json are written as one unit at the end: a failure at any point leaves no output (or the
// old one, with --overwrite) and never half of one.
int RunPipeline(const std::string& input_dir, const std::string& output, const PipelineOptions& options,
                colmap::ModelFormat format, const char* command) {
  ModelInput input;
  if (!ReadInputOrSay(input_dir, InputChecks::kComputation, format, &input, command)) return 1;
  const std::string reference_dir = ReferenceBeside(input_dir);
  colmap::Reconstruction reference;
  if (!reference_dir.empty()) {
    if (!ReadModelOrSay(reference_dir, &reference, command)) return 1;
    const colmap::Status status = colmap::CheckModelForComputation(reference);
    if (!status.ok()) {
      std::cerr << "plucker " << command << ": " << reference_dir << ": " << status.message() << "\n";
      return 1;
    }
  }
  colmap::Reconstruction& model = input.model;
  if (!TriangulateStep(options.triangulate, &model, command)) return 2;
  if (options.refine && !RefineStep(options.refinement, options.triangulate.quiet, &model, command)) return 1;
  std::vector<colmap::FileContents> extra;
  pipeline::ModelEvaluation evaluation;
  if (!reference_dir.empty()) {
    const colmap::Status status = pipeline::CheckEvaluationInputs(reference, model);
    if (!status.ok()) {
      std::cerr << "plucker " << command << ": cannot evaluate: " << status.message() << "\n";
      return 1;
    }
    evaluation = pipeline::EvaluateModel(reference, model, pipeline::EvaluationFrame::kWorld);
    extra.push_back({"evaluation.json", EvaluationJson(evaluation)});
  }
  if (!WriteModelOrSay(output, model, format, command, input.maps, extra)) return 1;
  if (!reference_dir.empty()) PrintEvaluation(evaluation);
  return 0;
}

struct RunArgs {
  ModelPathOptions paths;
  TriangulateOptions triangulate;
  bool no_refine = false;
  RefineFlags refine;
};

int Run(const RunArgs& args) {
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "run", &lock)) return rc;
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
      "writing OUTPUT/evaluation.json (see evaluate --help). Every input is checked before any work, and\n"
      "the output directory — model, image_maps.txt, evaluation.json — appears as one unit when all is\n"
      "done: a failure leaves no output (or, with --overwrite, the old one). A second plucker writing the\n"
      "same --output meanwhile is refused.");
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
