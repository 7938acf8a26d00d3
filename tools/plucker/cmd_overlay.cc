// `plucker overlay`: the model drawn over its images (OpenCV plugin).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_quiet.h"

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/opencv/image_file.h"
#include "plucker/opencv/model_overlay.h"
#include "plucker/opencv/track_overlay.h"
#endif

namespace plucker::cli {

namespace {

struct OverlayArgs {
  std::string model;
  std::string images;
  std::string output;
  bool overwrite = false;
  bool quiet = false;
  long long track = -1;  // --track: one LINE3D_ID, drawn alone (track_overlay.h); −1: the whole model
};

int Overlay(const OverlayArgs& args) {
#ifndef PLUCKER_HAVE_OPENCV
  (void)args;
  std::cerr << "plucker overlay: this build has no OpenCV (install libopencv-dev: scripts/setup.sh)\n";
  return 1;
#else
  const std::string &model_dir = args.model, &images = args.images, &output = args.output;
  std::string error;
  if (!CheckOutputDirectory(output, {model_dir, images}, args.overwrite, &error) || !MakeDirectories(output, &error)) {
    std::cerr << "plucker overlay: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction model;
  if (!ReadModelOrSay(model_dir, &model, "overlay")) return 1;
  colmap::ImageMaps maps;
  const Status status = colmap::ReadImageMaps(model_dir, &maps);
  if (!status.ok()) {
    std::cerr << "plucker overlay: " << status.message() << "\n";
    return 1;
  }
  const colmap::line3D_t track = static_cast<colmap::line3D_t>(args.track);
  if (args.track >= 0) {
    int members = 0;
    for (const auto& [key, segment] : model.segments2D) members += segment.HasLine3D() && segment.line3D_id == track;
    if (members == 0 && !model.lines3D.count(track)) {
      std::cerr << "plucker overlay: --track " << args.track << ": no segment of " << model_dir
                << " has that LINE3D_ID and lines3D has no such line\n";
      return 1;
    }
  }
  int written = 0, missing = 0;
  for (const auto& [id, image] : model.images) {
    const std::string path = images + "/" + image.name;
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    opencv::ImageReadOptions read = opencv::CameraImageReadOptions(camera);
    read.colour = true;
    cv::Mat original;
    if (const Status read_status = opencv::ReadImageFile(path, read, &original); !read_status.ok()) {
      std::cerr << "plucker overlay: skipped " << path << " (image " << id << "): " << read_status.message() << "\n";
      ++missing;
      continue;
    }
    cv::Mat canvas = original.clone();
    const auto map = maps.find(id);
    const colmap::ImageMap* image_map = map == maps.end() ? nullptr : &map->second;
    std::string what;
    if (args.track >= 0) {
      const opencv::TrackOverlayStats stats = opencv::DrawTrackOverlay(model, track, id, image_map, &canvas);
      what = "track " + std::to_string(args.track) + ": " + std::to_string(stats.members) + " members of " +
             std::to_string(stats.segments) + " segments, " + (stats.line_drawn ? "its line drawn" : "no 3D line");
    } else {
      const opencv::OverlayStats stats = opencv::DrawModelOverlay(model, id, image_map, &canvas);
      canvas = opencv::WithOverlayLegend(canvas);  // a band below the image says what each mark is
      what = std::to_string(stats.segments) + " segments, " + std::to_string(stats.tracked_segments) + " in tracks, " +
             std::to_string(stats.lines) + " lines, " + std::to_string(stats.points) + " points";
    }
    std::vector<uchar> png;
    if (!cv::imencode(".png", canvas, png)) {
      std::cerr << "plucker overlay: cannot encode " << image.name << "\n";
      return 1;
    }
    const Status written_status =
        colmap::WriteFilesAtomically({{output + "/" + image.name + ".png", std::string(png.begin(), png.end())}});
    if (!written_status.ok()) {
      std::cerr << "plucker overlay: " << written_status.message() << "\n";
      return 1;
    }
    ++written;
    if (!args.quiet) {
      std::cerr << "overlay: " << image.name << ".png (" << what << ")\n";
    }
  }
  if (written == 0) {
    std::cerr << "plucker overlay: no image of the model was found in " << images << "\n";
    return 1;
  }
  return missing == 0 ? 0 : 1;
#endif
}

}  // namespace

Command AddOverlay(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "overlay", "draw observed and reprojected lines and points over the model's images (PNG)");
  sub->footer(
      "For every image of the model found in --images (by its name in the model), writes\n"
      "OUTPUT/<name>.png with the segments of line tracks in their track's colour (one colour per LINE3D_ID\n"
      "in every image, the id written beside them), the reprojected 3D lines thin in the same colour,\n"
      "segments in no track (as detect-lines writes them) in grey, observed keypoints as green circles and\n"
      "reprojected points as red crosses; a band below the image is the legend. Labels do not overlap (one\n"
      "that fits nowhere free beside its segment is left out). Uses image_maps.txt beside the model when\n"
      "present (import-vgg writes it).\n"
      "--track ID draws one line track alone, to look at one that seems wrong: every segment thin grey, the\n"
      "track's members thick in its colour with their SEGMENT_IDs, and its 3D line (when triangulated)\n"
      "reprojected in every image, also those where the track has no member; no legend band.\n"
      "Needs the OpenCV plugin (plugins/opencv).");
  auto args = std::make_shared<OverlayArgs>();
  sub->add_option("--model", args->model, "the model directory to draw")->required()->type_name("DIR");
  sub->add_option("--images", args->images, "the directory holding the model's images")->required()->type_name("DIR");
  sub->add_option("--output", args->output, "the directory for the PNGs (must be empty or absent unless --overwrite)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--track", args->track,
                  "draw only this line track (LINE3D_ID) and its reprojected line (negative: the whole model)")
      ->type_name("ID");
  sub->add_flag("--overwrite", args->overwrite, "write into a non-empty output directory, replacing its PNGs");
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Overlay(*args); }};
}

}  // namespace plucker::cli
