// `plucker detect-lines`: 2D line segments and their LBD descriptors for every image of a model
// (OpenCV plugin, plucker/opencv/model_line_detection.h).
#include <algorithm>
#include <iostream>
#include <memory>
#include <set>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_line_detection.h"
#include "options_model_paths.h"
#include "options_quiet.h"

#ifdef PLUCKER_HAVE_OPENCV
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/opencv/line_detectors.h"
#include "plucker/opencv/model_line_detection.h"
#endif

namespace plucker::cli {

namespace {

struct DetectLinesArgs {
  ModelPathOptions paths;
  std::string images;
  LineDetectionFlags detection;
  bool quiet = false;
};

#ifdef PLUCKER_HAVE_OPENCV
void PrintSummary(const opencv::LineDetectionReport& report, const DetectLinesArgs& args) {
  int fewest = -1, most = 0;
  for (const opencv::ImageDetectionReport& image : report.images) {
    if (!image.skipped.empty()) continue;
    fewest = fewest < 0 ? image.segments : std::min(fewest, image.segments);
    most = std::max(most, image.segments);
  }
  std::fprintf(stderr, "detect-lines: %d images, %zu segments (%.1f per image, %d to %d), %s, %.2f s\n",
               report.images_detected, report.segments,
               report.images_detected > 0 ? static_cast<double>(report.segments) / report.images_detected : 0.0,
               std::max(fewest, 0), most, args.detection.detector.c_str(), report.seconds);
  std::fprintf(stderr, "detect-lines: wrote %s (lines2D.txt with LINE3D_ID -1, %s)\n", args.paths.output.c_str(),
               colmap::kLineDescriptorsFileName);
}
#endif

int DetectLines(const DetectLinesArgs& args) {
#ifndef PLUCKER_HAVE_OPENCV
  (void)args;
  std::cerr << "plucker detect-lines: this build has no OpenCV (install libopencv-dev and libopencv-contrib-dev: "
               "scripts/setup.sh)\n";
  return 1;
#else
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "detect-lines", &lock, {args.images})) return rc;
  // Every input is read and checked before any work: the model, its image maps, the images folder.
  ModelInput input;
  if (!ReadInputOrSay(args.paths.input, InputChecks::kComputation, args.paths.Format(), &input, "detect-lines")) {
    return 1;
  }
  colmap::LineDescriptors input_descriptors;  // replaced; read so that a broken file is refused (as map-lines)
  bool have_descriptors = false;
  if (!ReadLineDescriptorsOrSay(args.paths.input, input.model, &input_descriptors, &have_descriptors, "detect-lines")) {
    return 1;
  }
  if (!CheckImagesDirectoryOrSay(args.images, "detect-lines")) return 1;
  colmap::Reconstruction& model = input.model;
  const colmap::ImageMaps& maps = input.maps;
  if (!args.quiet && (!model.segments2D.empty() || !model.lines3D.empty())) {
    std::set<colmap::line3D_t> tracks;
    for (const auto& [key, segment] : model.segments2D) {
      if (segment.HasLine3D()) tracks.insert(segment.line3D_id);
    }
    std::cerr << "detect-lines: the input's " << model.segments2D.size() << " segments (" << tracks.size()
              << " line tracks, " << model.lines3D.size() << " triangulated) are replaced by the detected ones\n";
  }
  const opencv::LineDetectionOptions options = ToLineDetectionOptions(args.detection);
  opencv::ModelLines lines;
  opencv::LineDetectionReport report;
  Progress progress(args.quiet);
  const Status status =
      opencv::DetectModelLines(model, args.images, maps, options, &lines, &report,
                               [&](int done, int total) { progress.Update("detect-lines images", done, total); });
  progress.Done();
  // Skipped images are warnings: printed even with --quiet.
  for (const opencv::ImageDetectionReport& image : report.images) {
    if (!image.skipped.empty()) std::cerr << "plucker detect-lines: skipped " << image.skipped << "\n";
  }
  if (!status.ok()) {
    std::cerr << "plucker detect-lines: " << status.message() << "\n";
    return 1;
  }
  model.segments2D = std::move(lines.segments2D);
  model.lines3D.clear();
  // The model, its image maps and the descriptors, as one unit.
  if (!WriteModelOrSay(args.paths.output, model, args.paths.Format(), "detect-lines", maps, {}, &lines.descriptors)) {
    return 1;
  }
  if (!args.quiet) PrintSummary(report, args);
  if (report.images_skipped > 0) {
    std::cerr << "plucker detect-lines: " << report.images_skipped << " of " << report.images.size()
              << " images were skipped (above); the model was written without segments for them\n";
    return 1;
  }
  return 0;
#endif
}

}  // namespace

Command AddDetectLines(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "detect-lines", "detect 2D line segments and their LBD descriptors in every image of a model");
  sub->footer(
      "Finds each image of the model in --images by its name (as COLMAP does; any format OpenCV reads),\n"
      "detects line segments in the camera's undistorted pinhole image (image_maps.txt applied), and writes\n"
      "the model to --output with lines2D.txt (raw pixels, LINE3D_ID -1, SEGMENT_ID 0 = the longest) and\n"
      "lines2D_descriptors.bin (one 32-byte LBD descriptor per segment) for match-lines. The input's own\n"
      "segments and 3D lines are replaced. Images that are missing, do not decode or differ in size from\n"
      "their camera are named and skipped (exit code 1, the rest is written). Needs the OpenCV plugin.");
  auto args = std::make_shared<DetectLinesArgs>();
  AddModelPathOptions(sub, &args->paths, FormatOption::kOptional,
                      "the output model directory (the input model with the detected segments)");
  sub->add_option("--images", args->images, "the directory holding the model's images")->required()->type_name("DIR");
  AddLineDetectionOptions(sub, &args->detection, /*with_threads=*/true);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return DetectLines(*args); }};
}

}  // namespace plucker::cli
