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

void AddSimulationOptions(CLI::App* app, pipeline::SimulationOptions* o) {
  const char* group = "Simulation";
  app->add_option("--scene", o->scene,
                  "planes: two walls (Wu et al. 2015, Sec. 6); box: a box seen from a ring; "
                  "volume: a cube of points and segments (the bundle-adjustment tests' scene)")
      ->type_name("SCENE")
      ->check(OneOf({"planes", "box", "volume"}))
      ->group(group);
  app->add_option("--views", o->views, "images")->type_name("N")->check(IntegerAtLeast(0))->group(group);
  app->add_option("--lines", o->lines, "3D lines")->type_name("N")->check(IntegerAtLeast(0))->group(group);
  app->add_option("--points", o->points, "3D points")->type_name("N")->check(IntegerAtLeast(0))->group(group);
  app->add_option("--noise", o->noise_px, "Gaussian noise per observed coordinate, pixels")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--pose-noise", o->pose_noise_deg, "rotation noise of the input poses, degrees (0: exact poses)")
      ->type_name("DEG")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--camera", o->camera_model, "the COLMAP camera model of every image")
      ->type_name("MODEL")
      ->check(OneOf(CameraModelNames()))
      ->group(group);
  app->add_option("--seed", o->seed, "random seed")->type_name("S")->check(UnsignedInteger())->group(group);
}

}  // namespace plucker::cli
