// `plucker overlay`: the model drawn over its images (OpenCV plugin).
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/opencv/model_overlay.h"
#endif

namespace plucker::cli {

int RunOverlay(int argc, char** argv) {
  static const char kHelp[] =
      "usage: plucker overlay --model DIR --images DIR --output DIR [--overwrite] [--quiet]\n"
      "\n"
      "For every image of the model found in --images (by its name in the model), writes\n"
      "OUTPUT/<name>.png with the observed segments and keypoints in green and the reprojected 3D lines\n"
      "and points in red. Uses image_maps.txt beside the model when present (import-vgg writes it).\n";
  Arguments args(argc, argv, {"model", "images", "output"}, {"overwrite", "quiet", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok() || !args.Has("model") || !args.Has("images") || !args.Has("output")) {
    std::cerr << "plucker overlay: " << (!args.ok() ? args.error() : "--model, --images and --output are required")
              << "\n" << kHelp;
    return 2;
  }
#ifndef PLUCKER_HAVE_OPENCV
  std::cerr << "plucker overlay: this build has no OpenCV (install libopencv-dev: scripts/setup.sh)\n";
  return 1;
#else
  const std::string model_dir = args.Get("model", ""), images = args.Get("images", ""), output = args.Get("output", "");
  std::string error;
  if (!CheckOutputDirectory(output, model_dir, args.Has("overwrite"), &error) ||
      !CheckOutputDirectory(output, images, true, &error) || !MakeDirectories(output, &error)) {
    std::cerr << "plucker overlay: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction model;
  if (!ReadModelOrSay(model_dir, &model, "overlay")) return 1;
  colmap::ImageMaps maps;
  const colmap::Status status = colmap::ReadImageMaps(model_dir, &maps);
  if (!status.ok()) {
    std::cerr << "plucker overlay: " << status.message() << "\n";
    return 1;
  }
  int written = 0, missing = 0;
  for (const auto& [id, image] : model.images) {
    const std::string path = images + "/" + image.name;
    const cv::Mat original = cv::imread(path, cv::IMREAD_COLOR);
    if (original.empty()) {
      std::cerr << "plucker overlay: cannot read image " << path << " (image " << id << "); skipped\n";
      ++missing;
      continue;
    }
    cv::Mat canvas = original.clone();
    const auto map = maps.find(id);
    const opencv::OverlayStats stats = opencv::DrawModelOverlay(model, id, map == maps.end() ? nullptr : &map->second, &canvas);
    std::vector<uchar> png;
    if (!cv::imencode(".png", canvas, png) ||
        !WriteFileAtomically(output + "/" + image.name + ".png", std::string(png.begin(), png.end()), &error)) {
      std::cerr << "plucker overlay: " << (error.empty() ? "cannot encode " + image.name : error) << "\n";
      return 1;
    }
    ++written;
    if (!args.Has("quiet")) {
      std::cerr << "overlay: " << image.name << ".png (" << stats.segments << " segments, " << stats.lines
                << " lines, " << stats.points << " points)\n";
    }
  }
  if (written == 0) {
    std::cerr << "plucker overlay: no image of the model was found in " << images << "\n";
    return 1;
  }
  return missing == 0 ? 0 : 1;
#endif
}

}  // namespace plucker::cli
