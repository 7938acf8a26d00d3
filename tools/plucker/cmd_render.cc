// `plucker render`: a picture of a model's 3D line map (OpenCV plugin).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>

#include "plucker/base/counted.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/opencv/line_map_render.h"
#endif

namespace plucker::cli {

namespace {

struct RenderArgs {
  std::string input;
  std::string output;
  std::string view = "top";
  std::string color = "track-length";
  int width = 1600;
  int height = 1200;
  bool no_points = false;
  bool no_cameras = false;
  bool overwrite = false;
  bool quiet = false;
};

int Render(const RenderArgs& args) {
#ifndef PLUCKER_HAVE_OPENCV
  (void)args;
  std::cerr << "plucker render: this build has no OpenCV (install libopencv-dev: scripts/setup.sh)\n";
  return 1;
#else
  opencv::RenderOptions options;
  if (!opencv::ParseRenderView(args.view, &options)) {
    std::cerr << "plucker render: --view must be top, front, side or camera:IMAGE_ID, got '" << args.view << "'\n";
    return 2;
  }
  opencv::ParseRenderColour(args.color, &options.colour);  // checked at parse time
  options.width = args.width;
  options.height = args.height;
  options.points = !args.no_points;
  options.cameras = !args.no_cameras;
  std::string error;
  if (!CheckOutputFile("--output", args.output, {args.input}, args.overwrite, &error)) {
    std::cerr << "plucker render: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction model;
  if (!ReadModelOrSay(args.input, &model, "render")) return 1;
  cv::Mat picture;
  opencv::RenderStats stats;
  if (!opencv::RenderLineMap(model, options, &picture, &stats, &error)) {
    std::cerr << "plucker render: " << args.input << ": " << error << "\n";
    return 1;
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", picture, png)) {
    std::cerr << "plucker render: cannot encode the picture as PNG\n";
    return 1;
  }
  const Status status = colmap::WriteFilesAtomically({{args.output, std::string(png.begin(), png.end())}});
  if (!status.ok()) {
    std::cerr << "plucker render: " << status.message() << "\n";
    return 1;
  }
  if (!args.quiet) {
    std::cerr << "wrote " << args.output << " (" << picture.cols << " x " << picture.rows
              << "): " << Counted(stats.lines, "line") << ", " << Counted(stats.points, "point") << ", "
              << Counted(stats.cameras, "camera") << "\n";
  }
  return 0;
#endif
}

}  // namespace

Command AddRender(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand("render", "draw a model's 3D line map (and points, cameras) as a PNG");
  sub->footer(
      "Orthographic views along axes taken from the cameras (up: their mean up direction; front: their mean\n"
      "viewing direction): top looks down, front looks as the cameras do, side looks from the right; or\n"
      "camera:IMAGE_ID, the model as that image's camera sees it (lens distortion included). Segments are\n"
      "coloured by track length or by their reprojection error (a colour bar gives the values; lines of\n"
      "unknown error are grey), points are grey dots, cameras small pyramids. The middle 98 % of the\n"
      "geometry is fitted into the picture. Needs the OpenCV plugin (plugins/opencv).");
  auto args = std::make_shared<RenderArgs>();
  sub->add_option("--input", args->input, "the model directory (read, never written)")->required()->type_name("DIR");
  sub->add_option("--output", args->output, "the PNG file to write; must not exist unless --overwrite")
      ->required()
      ->type_name("FILE");
  sub->add_option("--view", args->view, "top, front, side or camera:IMAGE_ID")->type_name("VIEW");
  sub->add_option("--color", args->color, "what the line colours show")
      ->type_name("COLOR")
      ->check(OneOf({"track-length", "error"}));
  sub->add_option("--width", args->width, "picture width in pixels (camera views: their height follows)")
      ->type_name("N")
      ->check(IntegerInRange(64, 16384));
  sub->add_option("--height", args->height, "picture height in pixels (orthographic views)")
      ->type_name("N")
      ->check(IntegerInRange(64, 16384));
  sub->add_flag("--no-points", args->no_points, "leave the 3D points out");
  sub->add_flag("--no-cameras", args->no_cameras, "leave the cameras out");
  sub->add_flag("--overwrite", args->overwrite, "replace an existing output file");
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Render(*args); }};
}

}  // namespace plucker::cli
