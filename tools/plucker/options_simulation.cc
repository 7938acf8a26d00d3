#include "options_simulation.h"

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "option_checks.h"
#include "plucker/colmap/sensor/camera_models.h"

namespace plucker::cli {

namespace {

std::vector<std::string> CameraModelNames() {
  std::vector<std::string> names;
  for (int id : colmap::CameraModelIds()) names.push_back(colmap::CameraModelIdToName(id));
  return names;
}

}  // namespace

void AddSimulationOptions(CLI::App* app, simulation::SimulationOptions* o) {
  const char* group = "Simulation";
  app->add_option("--scene", o->scene,
                  "planes: two walls (Wu et al. 2015, Sec. 6); box: a box seen from a ring; "
                  "volume: a cube of points and segments (the bundle-adjustment tests' scene)")
      ->type_name("SCENE")
      ->check(OneOf({"planes", "box", "volume"}))
      ->group(group);
  app->add_option("--views", o->views, "images")->type_name("N")->check(IntegerInRange(0, 100000))->group(group);
  app->add_option("--lines", o->lines, "3D lines")->type_name("N")->check(IntegerInRange(0, 10000000))->group(group);
  app->add_option("--points", o->points, "3D points")->type_name("N")->check(IntegerInRange(0, 10000000))->group(group);
  app->add_option("--noise", o->noise_px, "Gaussian noise per observed coordinate, pixels")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--segment-samples", o->segment_samples,
                  "per segment, N points of the line's image between its endpoints, with the same noise "
                  "(lines2D_samples.txt; 0: none)")
      ->type_name("N")
      ->check(IntegerInRange(0, 100))
      ->group(group);
  app->add_option("--pose-noise", o->pose_noise_deg, "rotation noise of the input poses, degrees (0: exact poses)")
      ->type_name("DEG")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--pose-shift", o->pose_noise_frac,
                  "input camera centres moved by 2 x this (the scene is ~2 across; 0: exact)")
      ->type_name("FRAC")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--point-noise", o->point_noise_frac, "input points: Gaussian offsets of RMS 2 x this")
      ->type_name("FRAC")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--camera", o->camera_model, "the COLMAP camera model of every image")
      ->type_name("MODEL")
      ->check(OneOf(CameraModelNames()))
      ->group(group);
  app->add_option("--cameras", o->cameras, "distinct cameras, the images cycling through them (0: one per image)")
      ->type_name("N")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--width", o->width, "image width (0: the scene's default, 1024 or 640 for volume)")
      ->type_name("PX")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--height", o->height, "image height (0: the scene's default, 768 or 480 for volume)")
      ->type_name("PX")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--focal", o->focal, "focal length (0: the scene's default, 900 or 500 for volume)")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  // One flag for both caps: a real model's point and line tracks are both shorter than "every view".
  app->add_option_function<int>(
         "--max-track-length",
         [o](const int& n) {
           o->max_point_track = n;
           o->max_line_track = n;
         },
         "keep each point's and line's observations in the N nearest images that see it (0: all)")
      ->type_name("N")
      ->default_str("0")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--seed", o->seed, "random seed")->type_name("S")->check(UnsignedInteger())->group(group);
}

}  // namespace plucker::cli
