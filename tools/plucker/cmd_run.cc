// `plucker run` (the pipeline on a model directory) and `plucker demo` (the pipeline on a simulated
// scene, the README's first Quick start command).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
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
#include "plucker/simulation/model_simulation.h"

#include "plucker/steps/run.h"

namespace plucker::cli {

namespace {

// The options of a run from those of the command line: the one place they are assembled (map-lines
// builds its own from the same flag groups with ToMapLinesOptions).
struct PipelineOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement = steps::DefaultRefineOptions();
  std::optional<model::ObservationFilterOptions> filter;
  std::string images;
  LineDetectionFlags detection;
  matching::LineMatchingOptions matching;
  bool polarity_with_images = true;          // steps::RunOptions::polarity_with_images
  bool purify_with_images = false;           // steps::RunOptions::purify_with_images
  bool descriptor_test_with_images = false;  // steps::RunOptions::descriptor_test_with_images
};

steps::RunOptions ToRunOptions(const PipelineOptions& options, colmap::ModelFormat format) {
  steps::RunOptions run;
  run.triangulate = options.triangulate;
  run.refine = options.refine;
  run.refinement = options.refinement;
  run.filter = options.filter;
  run.images = options.images;
  run.output_format = format;
  run.map.matching = options.matching;
  run.polarity_with_images = options.polarity_with_images;
  run.purify_with_images = options.purify_with_images;
  run.descriptor_test_with_images = options.descriptor_test_with_images;
  run.map.matching.min_segment_length_px = options.detection.min_length;
  run.map.triangulation = options.triangulate.line_options;
  run.map.num_threads = options.refinement.num_threads;
#ifdef PLUCKER_HAVE_OPENCV
  run.detection = ToLineDetectionOptions(options.detection);
  run.detection.num_threads = run.map.num_threads;
#endif
  return run;
}

// What a run prints after its steps, in their order.
void PrintRun(const steps::RunReport& report, bool quiet, const char* command) {
  if (!quiet) {
    for (const std::string& note : report.notes) std::cerr << command << ": " << note << "\n";
  }
  for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
  if (report.failed == steps::RunReport::Failed::kMapping || report.failed == steps::RunReport::Failed::kInput) return;
  if (report.mapped && !quiet) {
#ifdef PLUCKER_HAVE_OPENCV
    std::cerr << (report.detected ? report.map_lines.Summary() : report.line_map.Summary());
#else
    std::cerr << report.line_map.Summary();
#endif
  }
  if (report.failed == steps::RunReport::Failed::kMethod) return;
  PrintTriangulation(report.triangulation, quiet, command);
  if (!report.refinement_skipped.empty() && !quiet) {
    std::cerr << "refinement skipped: it would move nothing: " << report.refinement_skipped << "\n";
  }
  if (report.refined) PrintRefinement(report.refinement, quiet, command);
}

// What the refinement bought, against the reference: before → after for cameras, lines and points.
void PrintRefinementGain(const evaluation::ModelEvaluation& before, const evaluation::ModelEvaluation& after) {
  std::printf("refinement, before -> after (against the reference)\n");
  if (after.cameras.center.count > 0) {
    std::printf("  cameras  centre RMS %.3e -> %.3e  median rotation %.4f -> %.4f deg\n", before.cameras.center.rms,
                after.cameras.center.rms, before.cameras.rotation_deg.median, after.cameras.rotation_deg.median);
  }
  if (after.orth.count > 0) {
    std::printf("  lines    RMS d_o %.3e -> %.3e  median angle %.4f -> %.4f deg\n", before.orth.rms, after.orth.rms,
                before.angle_deg.median, after.angle_deg.median);
  }
  if (after.point_error.count > 0) {
    std::printf("  points   RMS 3D error %.3e -> %.3e\n", before.point_error.rms, after.point_error.rms);
  }
}

// The output is locked and its policy applied by the caller; steps::Run reads and checks every input
// before any work, and the model, its image maps, lines2D_descriptors.bin, line_matches.txt and
// evaluation.json are written here as one unit: a failure at any point leaves no output (or the old
// one, with --overwrite) and never half of one.
int RunPipeline(const std::string& input_dir, const std::string& output, const PipelineOptions& options,
                colmap::ModelFormat format, const char* command, bool show_refinement_gain = false) {
  const bool quiet = options.triangulate.quiet;
  Progress progress(quiet);
  steps::RunOutput result;
  steps::RunReport report;
  steps::RunOptions run = ToRunOptions(options, format);
  run.evaluate_before_refinement = show_refinement_gain;
  const Status status = steps::Run(input_dir, run, &result, &report, progress.AsStageProgress());
  progress.Done();
  PrintRun(report, quiet, command);
  if (!status.ok()) {
    std::cerr << "plucker " << command << ": " << status.message() << "\n";
    return report.failed == steps::RunReport::Failed::kMethod ? 2 : 1;
  }
  if (!WriteModelOrSay(output, result.model, format, command, result.maps, result.extra_files,
                       result.has_descriptors ? &result.descriptors : nullptr)) {
    return 1;
  }
  if (report.evaluated) PrintEvaluation(report.evaluation);
  if (report.evaluated && report.evaluated_before) PrintRefinementGain(report.evaluation_before, report.evaluation);
#ifdef PLUCKER_HAVE_OPENCV
  // As detect-lines and map-lines: a skipped image is named above, the rest completes, and the exit
  // status says that not everything was used (docs/cli.md, exit codes).
  const opencv::LineDetectionReport& detection = report.map_lines.detection;
  if (report.detected && detection.images_skipped > 0) {
    std::cerr << "plucker " << command << ": " << detection.images_skipped << " of " << detection.images.size()
              << " images were skipped (above); the map was built from the others\n";
    return 1;
  }
#endif
  return 0;
}

struct RunArgs {
  ModelPathOptions paths;
  TriangulateOptions triangulate;
  bool no_refine = false;
  RefineFlags refine;
  std::string images;
  LineDetectionFlags detection;
  matching::LineMatchingOptions matching;
  bool no_polarity = false;
  bool purify = false;
  bool descriptor_margin_given = false;  // --descriptor-margin on the command line: run --images applies it
};

int Run(const RunArgs& args) {
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "run", &lock, {args.images})) return rc;
  PipelineOptions options;
  options.triangulate = args.triangulate;
  options.refine = !args.no_refine;
  options.refinement = ToBundleAdjustmentOptions(args.refine);
  options.filter = ToObservationFilter(args.refine);
  options.images = args.images;
  options.detection = args.detection;
  options.matching = args.matching;
  options.polarity_with_images = !args.no_polarity;
  options.purify_with_images = args.purify;
  options.descriptor_test_with_images = args.purify || args.descriptor_margin_given;
  return RunPipeline(args.paths.input, args.paths.output, options, args.paths.Format(), "run");
}

constexpr double kDemoPoseNoiseDeg = 1.0;
constexpr double kDemoPoseShift = 0.005;  // centres moved by 2 × this in a scene ~2 across: 1 %

struct DemoArgs {
  ModelPathOptions paths;  // --output (optional), --format, --overwrite
  simulation::SimulationOptions simulation;
  bool quiet = false;
};

int Demo(const DemoArgs& args) {
  const simulation::SimulationOptions& simulation = args.simulation;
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
            << " lines, " << simulation.points << " points, noise " << simulation.noise_px << " px, input poses "
            << "rotated by " << simulation.pose_noise_deg << " deg, centres moved by "
            << 2.0 * simulation.pose_noise_frac << (temporary ? "" : " in " + dir) << "\n";
  // The lock on DIR is held for the whole demo: DIR/input, DIR/reference, then DIR/output.
  colmap::DirectoryLock lock;
  if (!LockOutputOrSay(dir, &lock, "demo")) return 1;
  int rc = SimulateInto(dir, simulation, args.paths.Format(), args.paths.overwrite, "demo", &lock);
  if (rc == 0) {
    PipelineOptions options;
    options.triangulate.quiet = args.quiet;
    // Perturbed poses get refined (they are by default), and what that bought is printed.
    const bool perturbed = simulation.pose_noise_deg > 0.0 || simulation.pose_noise_frac > 0.0;
    options.refinement.constant_poses = !perturbed;
    options.refinement.constant_intrinsics = true;
    rc = RunPipeline(dir + "/input", dir + "/output", options, args.paths.Format(), "demo", perturbed);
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
  CLI::Option* margin = AddDescriptorMarginOption(sub, &args->matching);
  sub->add_flag("--no-polarity", args->no_polarity,
                "match the segments detected in --images in either orientation (run matches only segments of "
                "one orientation by default, which gives better cameras; map-lines does not: docs/ceres.md)")
      ->excludes("--polarity")
      ->group("Line matching");
  sub->add_flag("--purify", args->purify,
                "give the segments detected in --images map-lines' purification pass and descriptor test (run "
                "leaves them out, which gives better cameras; map-lines does not: docs/ceres.md)")
      ->group("Line matching");
  AddQuietFlag(sub, &args->triangulate.quiet);
  return {sub, [args, margin] {
            args->descriptor_margin_given = margin->count() > 0;
            return Run(*args);
          }};
}

Command AddDemo(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "demo", "the main job on an embedded default: simulate a scene, run the pipeline, evaluate");
  sub->footer(
      "The main job on an embedded default: simulates a scene (as simulate does, with the options\n"
      "above; by default the input poses are perturbed: --pose-noise 1 --pose-shift 0.005), runs the\n"
      "pipeline on it (triangulate, then refine points, lines and poses; with --pose-noise 0 --pose-shift 0\n"
      "the poses are exact and held) and prints the evaluation against the ground truth and what the\n"
      "refinement bought (cameras, lines, points before -> after). With --output it writes\n"
      "OUTPUT/input, OUTPUT/reference and OUTPUT/output; without, it works in a temporary directory\n"
      "that it removes afterwards.");
  auto args = std::make_shared<DemoArgs>();
  // The demo's scene needs its refinement: poses off by about a degree and a centimetre, as an SfM
  // model's are before bundle adjustment (simulate's defaults are exact poses).
  args->simulation.pose_noise_deg = kDemoPoseNoiseDeg;
  args->simulation.pose_noise_frac = kDemoPoseShift;
  AddModelOutputOptions(sub, &args->paths, /*output_required=*/false,
                        "where to keep OUTPUT/input, /reference and /output (default: a temporary directory, removed)");
  AddSimulationOptions(sub, &args->simulation);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Demo(*args); }};
}

}  // namespace plucker::cli
