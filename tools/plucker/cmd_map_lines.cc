// `plucker map-lines`: a refined 3D line map from a posed model and its images (plugins/steps, map_lines.h).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_line_detection.h"
#include "options_line_matching.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_triangulation.h"
#include "plucker/colmap/io/line_matches_text.h"

#ifdef PLUCKER_HAVE_OPENCV
#include "plucker/colmap/io/image_maps.h"
#include "plucker/steps/map_lines.h"
#endif

namespace plucker::cli {

namespace {

struct MapLinesArgs {
  ModelPathOptions paths;
  std::string images;
  LineDetectionFlags detection;
  matching::LineMatchingOptions matching;
  double max_segment_error = 1.5;
  double max_line_length = 0.0;
  LineTriangulationOptions triangulation;
  int threads = 0;  // all cores
  bool quiet = false;
};

int MapLines(const MapLinesArgs& args) {
  const char* command = "map-lines";
#ifndef PLUCKER_HAVE_OPENCV
  (void)args;
  std::cerr << "plucker " << command << ": this build has no OpenCV or no Ceres (install libopencv-dev, "
            << "libopencv-contrib-dev and libceres-dev: scripts/setup.sh)\n";
  return 1;
#else
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, command, &lock, {args.images})) return rc;
  // Every input is read and checked before any work: the model, its image maps, the images folder.
  ModelInput input;
  if (!ReadInputOrSay(args.paths.input, InputChecks::kComputation, args.paths.Format(), &input, command)) return 1;
  // The input's descriptors are replaced, but a broken file is refused as match-lines and run refuse it:
  // it says the input is not what it claims to be.
  colmap::LineDescriptors input_descriptors;
  bool have_descriptors = false;
  if (!ReadLineDescriptorsOrSay(args.paths.input, input.model, &input_descriptors, &have_descriptors, command)) {
    return 1;
  }
  if (!CheckImagesDirectoryOrSay(args.images, command)) return 1;
  colmap::Reconstruction& model = input.model;
  const colmap::ImageMaps& maps = input.maps;
  if (!args.quiet && !model.segments2D.empty()) {
    std::cerr << "map-lines: the input's " << model.segments2D.size() << " segments and " << model.lines3D.size()
              << " lines are replaced by the detected and mapped ones\n";
  }
  steps::MapLinesOptions options;
  options.detection = ToLineDetectionOptions(args.detection);
  options.detection.num_threads = args.threads;
  options.map.matching = args.matching;
  options.map.matching.min_segment_length_px = args.detection.min_length;
  options.map.max_segment_error_px = args.max_segment_error;
  options.map.max_line_length_fraction = args.max_line_length;
  options.map.triangulation = args.triangulation;
  options.map.num_threads = args.threads;
  Progress progress(args.quiet);
  std::string shown;
  steps::MapLinesReport report;
  colmap::LineDescriptors descriptors;
  const Status status = steps::MapLines(&model, args.images, maps, options, &descriptors, &report,
                                        [&](const std::string& stage, int done, int total) {
                                          if (stage != shown) progress.Done();  // one line per stage
                                          shown = stage;
                                          progress.Update(stage, done, total);
                                        });
  progress.Done();
  // Warnings (skipped images, ...) print even with --quiet.
  for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
  if (!status.ok()) {
    std::cerr << "plucker " << command << ": " << status.message() << "\n";
    return 1;
  }
  if (!args.quiet) std::cerr << report.Summary();
  // The model, its image maps, the descriptors and line_matches.txt, as one unit.
  if (!WriteModelOrSay(args.paths.output, model, args.paths.Format(), command, maps,
                       {{colmap::kLineMatchesFileName, colmap::LineMatchesText(report.map.matching.matches)}},
                       &descriptors)) {
    return 1;
  }
  if (report.detection.images_skipped > 0) {
    std::cerr << "plucker " << command << ": " << report.detection.images_skipped << " of "
              << report.detection.images.size() << " images were skipped (above); the map was built from the others\n";
    return 1;
  }
  return 0;
#endif
}

}  // namespace

Command AddMapLines(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "map-lines", "a 3D line map from a posed model and its images: detect, match, triangulate, refine");
  sub->footer(
      "Reads the model in --input (cameras, posed images, 3D points; e.g. COLMAP's sparse/0), finds its\n"
      "images in --images by name, and builds a line map: detects segments (as detect-lines does), matches\n"
      "them into tracks across neighbouring images (as match-lines does), triangulates each track (ml),\n"
      "refines the lines with a robust loss (Cauchy, 1 px; cameras, poses and points fixed), drops the\n"
      "segments a refined line misses by more than --max-segment-error and triangulates and refines\n"
      "again. Writes to --output the model with lines2D.txt (every detected segment, LINE3D_ID set for\n"
      "those in the map), lines3D.txt, lines2D_descriptors.bin and line_matches.txt. A progress line per\n"
      "stage and a summary (segments per image, candidate pairs, tracks, lines, RMS) go to stderr.\n"
      "Images that are missing, do not decode or differ in size are named and skipped (exit code 1, the\n"
      "map is built and written from the others). Needs the OpenCV and Ceres plugins.");
  auto args = std::make_shared<MapLinesArgs>();
  AddModelPathOptions(sub, &args->paths, FormatOption::kOptional,
                      "the output model directory (the model with its line map)");
  sub->add_option("--images", args->images, "the directory holding the model's images")->required()->type_name("DIR");
  AddLineDetectionOptions(sub, &args->detection, /*with_threads=*/false);
  AddLineMatchingOptions(sub, &args->matching, /*with_min_length=*/false);
  AddDescriptorMarginOption(sub, &args->matching);
  sub->add_option("--max-line-length", args->max_line_length,
                  "drop lines longer than F x the scene's diagonal (the middle 98 % of the points; extents from "
                  "near end-on views); 0: keep every line")
      ->type_name("F")
      ->check(FiniteAtLeast(0.0))
      ->group("Line map");
  sub->add_option("--max-segment-error", args->max_segment_error,
                  "after refinement, segments farther than this from their line leave it (pixels)")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group("Line map");
  AddLineDegeneracyOption(sub, &args->triangulation);
  sub->add_option("--threads", args->threads,
                  "threads for every stage (0, the default: all cores; results do not depend on it)")
      ->type_name("N")
      ->check(IntegerInRange(0, kMaxThreads));
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return MapLines(*args); }};
}

}  // namespace plucker::cli
