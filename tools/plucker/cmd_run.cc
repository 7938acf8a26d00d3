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
#include "options_line_detection.h"
#include "options_line_matching.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_refine.h"
#include "options_simulation.h"
#include "options_triangulation.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/pipeline/model_simulation.h"

#ifdef PLUCKER_HAVE_MAPPING
#include "plucker/colmap/io/image_maps.h"
#include "plucker/mapping/map_lines.h"
#endif

namespace plucker::cli {

namespace {

struct PipelineOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement;
  // A model without line tracks gets a line map first: detected in `images` when given, else matched
  // from its own segments (lines2D.txt) when it has some.
  std::string images;
  LineDetectionFlags detection;
  pipeline::LineMatchingOptions matching;
};

bool HasLineTracks(const colmap::Reconstruction& model) {
  for (const auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D()) return true;
  }
  return false;
}

#ifdef PLUCKER_HAVE_MAPPING
// map-lines' work inside run, on inputs already read and checked. 0, or the exit code with the message
// printed.
int BuildMap(const std::string& input, const PipelineOptions& options, const colmap::ImageMaps& maps,
             colmap::Reconstruction* model, colmap::LineDescriptors* descriptors, bool* have_descriptors,
             colmap::LineMatches* matches, const char* command) {
  const bool quiet = options.triangulate.quiet;
  Progress progress(quiet);
  std::string shown;
  auto stage = [&](const std::string& name, int done, int total) {
    if (name != shown) progress.Done();
    shown = name;
    progress.Update(name, done, total);
  };
  mapping::LineMapOptions map;
  map.matching = options.matching;
  map.matching.min_segment_length_px = options.detection.min_length;
  map.triangulation = options.triangulate.line_options;
  map.num_threads = options.refinement.num_threads;
  if (!options.images.empty()) {
    mapping::MapLinesOptions map_lines;
    map_lines.detection = ToLineDetectionOptions(options.detection);
    map_lines.detection.num_threads = map.num_threads;
    map_lines.map = map;
    mapping::MapLinesReport report;
    const colmap::Status status = mapping::MapLines(model, options.images, maps, map_lines, descriptors, &report, stage);
    progress.Done();
    for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
    if (!status.ok()) {
      std::cerr << "plucker " << command << ": " << status.message() << "\n";
      return 1;
    }
    if (!quiet) std::cerr << report.Summary();
    *have_descriptors = true;
    *matches = report.map.matching.matches;
    return 0;
  }
  mapping::LineMapReport report;
  const bool built = mapping::BuildLineMap(model, *have_descriptors ? descriptors : nullptr, map, &report, stage);
  progress.Done();
  for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
  if (!built) {
    std::cerr << "plucker " << command << ": " << input << ": " << report.message << "\n";
    return 1;
  }
  if (!quiet) std::cerr << report.Summary();
  *matches = report.matching.matches;
  return 0;
}
#endif

// The output is locked and its policy applied by the caller. Every input — the model, its image maps,
// the descriptors of its segments, the images folder, the reference beside it — is read and checked
// before any work, and the model, its image maps, lines2D_descriptors.bin, line_matches.txt and
// evaluation.json are written as one unit at the end: a failure at any point leaves no output (or the
// old one, with --overwrite) and never half of one.
int RunPipeline(const std::string& input_dir, const std::string& output, const PipelineOptions& options_in,
                colmap::ModelFormat format, const char* command) {
  PipelineOptions options = options_in;
  ModelInput input;
  if (!ReadInputOrSay(input_dir, InputChecks::kComputation, format, &input, command)) return 1;
  colmap::Reconstruction& model = input.model;
  const bool tracks = HasLineTracks(model);
  if (tracks && !options.images.empty() && !options.triangulate.quiet) {
    std::cerr << command << ": the input has line tracks: they are triangulated, --images is not used\n";
  }
  const bool map_lines = !tracks && (!options.images.empty() || !model.segments2D.empty());
  colmap::LineDescriptors descriptors;
  bool have_descriptors = false;
  if (map_lines && options.images.empty() &&
      !ReadLineDescriptorsOrSay(input_dir, model, &descriptors, &have_descriptors, command)) {
    return 1;
  }
  if (map_lines && !options.images.empty() && !CheckImagesDirectoryOrSay(options.images, command)) return 1;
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

  bool mapped = false;
  colmap::LineMatches matches;
  if (map_lines) {
#ifdef PLUCKER_HAVE_MAPPING
    if (const int rc = BuildMap(input_dir, options, input.maps, &model, &descriptors, &have_descriptors, &matches,
                                command)) {
      return rc;
    }
    mapped = true;
    options.triangulate.lines = false;  // the map's lines are triangulated and refined already
#else
    std::cerr << "plucker " << command << ": the input has no line tracks, and this build cannot map lines (it has "
              << "no OpenCV or no Ceres: scripts/setup.sh); continuing with the points\n";
#endif
  }
  if (!TriangulateStep(options.triangulate, &model, command)) return 2;
  // With poses and intrinsics fixed, refinement only re-solves each point's and line's own problem,
  // which trifocal / ml have just solved: skip it (it cost ~40 % of the run) and say so. A line map's
  // lines were refined under a robust loss: the plain-loss refinement can still move them.
  const bool points_at_optimum = options.triangulate.point_method == "trifocal" || options.triangulate.point_method == "ml";
  const bool lines_at_optimum = !mapped && options.triangulate.line_method == "ml";
  const std::string no_op =
      options.refine ? NoOpRefinementReason(options.refinement, model, points_at_optimum, lines_at_optimum) : "";
  if (!no_op.empty()) {
    if (!options.triangulate.quiet) std::cerr << "refinement skipped: it would move nothing: " << no_op << "\n";
  } else if (options.refine && !RefineStep(options.refinement, options.triangulate.quiet, &model, command)) {
    return 1;
  }

  std::vector<colmap::FileContents> extra;
  if (mapped) extra.push_back({colmap::kLineMatchesFileName, colmap::LineMatchesText(matches)});
  pipeline::ModelEvaluation evaluation;
  if (!reference_dir.empty()) {
    const colmap::Status status = pipeline::CheckEvaluationInputs(reference, model);
    if (!status.ok()) {
      std::cerr << "plucker " << command << ": cannot evaluate: " << status.message() << "\n";
      return 1;
    }
    // A mapped model's LINE3D_IDs are its own: its lines are paired with the reference's by geometry.
    pipeline::EvaluationOptions evaluation_options;
    evaluation_options.matching = mapped ? pipeline::LineMatching::kGeometric : pipeline::LineMatching::kIds;
    std::string error;
    if (!pipeline::EvaluateModel(reference, model, evaluation_options, &evaluation, &error)) {
      std::cerr << "plucker " << command << ": " << error << "\n";
      return 1;
    }
    extra.push_back({"evaluation.json", EvaluationJson(evaluation)});
  }
  if (!WriteModelOrSay(output, model, format, command, input.maps, extra, have_descriptors ? &descriptors : nullptr)) {
    return 1;
  }
  if (!reference_dir.empty()) PrintEvaluation(evaluation);
  return 0;
}

struct RunArgs {
  ModelPathOptions paths;
  TriangulateOptions triangulate;
  bool no_refine = false;
  RefineFlags refine;
  std::string images;
  LineDetectionFlags detection;
  pipeline::LineMatchingOptions matching;
};

int Run(const RunArgs& args) {
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "run", &lock)) return rc;
  PipelineOptions options;
  options.triangulate = args.triangulate;
  options.refine = !args.no_refine;
  options.refinement = ToBundleAdjustmentOptions(args.refine);
  options.images = args.images;
  options.detection = args.detection;
  options.matching = args.matching;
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
  // The lock on DIR is held for the whole demo: DIR/input, DIR/reference, then DIR/output.
  colmap::DirectoryLock lock;
  if (!LockOutputOrSay(dir, &lock, "demo")) return 1;
  int rc = SimulateInto(dir, simulation, args.paths.Format(), args.paths.overwrite, "demo", &lock);
  if (rc == 0) {
    PipelineOptions options;
    options.triangulate.quiet = args.quiet;
    options.refinement.constant_poses = simulation.pose_noise_deg == 0.0;  // perturbed poses get refined
    options.refinement.constant_intrinsics = true;
    rc = RunPipeline(dir + "/input", dir + "/output", options, args.paths.Format(), "demo");
  }
  if (temporary) {
    // The directory was ours alone (mkdtemp): remove it and its lock file, leaving nothing in /tmp.
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    lock.Release();
    std::filesystem::remove(colmap::LockFilePath(dir), ec);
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
      "refinement would move nothing: it is skipped, with a message saying so.\n"
      "A model without line tracks (e.g. COLMAP's sparse/0) first gets a line map, as map-lines builds it:\n"
      "detected in --images when given, else matched from its own segments (lines2D.txt, e.g. from\n"
      "detect-lines) when it has some; its lines are then refined with the points (line ids differ from\n"
      "the reference's, so the evaluation pairs lines by geometry).\n"
      "Every input is checked before any work, and the output directory (model, image_maps.txt,\n"
      "lines2D_descriptors.bin, line_matches.txt, evaluation.json) appears as one unit when all is done:\n"
      "a failure leaves no output (or, with --overwrite, the old one). A second plucker writing the same\n"
      "--output meanwhile is refused.");
  auto args = std::make_shared<RunArgs>();
  AddModelPathOptions(sub, &args->paths);
  AddTriangulationOptions(sub, &args->triangulate);
  sub->add_flag("--no-refine", args->no_refine, "skip the refinement: triangulate and evaluate only")
      ->group("Refinement");
  AddRefineOptions(sub, &args->refine);
  sub->add_option("--images", args->images,
                  "the model's images: when the input has no line tracks, map lines first (as map-lines does)")
      ->type_name("DIR")
      ->group("Line map");
  AddLineDetectionOptions(sub, &args->detection, /*with_threads=*/false);
  AddLineMatchingOptions(sub, &args->matching, /*with_min_length=*/false);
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
