#pragma once

// The geometry of model_simulation.h's scenes, before any camera model or visibility is applied:
// where the cameras are and look, and where the points and segments lie. Internal to the simulator.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

namespace plucker {

struct SimulatedView {
  Eigen::Vector3d center;
  Eigen::Vector3d target;  // the camera looks at it, image up as close to world +z as possible
};

struct SimulatedSegment {
  Eigen::Vector3d a, b;
};

struct SimulatedScene {
  std::vector<SimulatedView> views;
  std::vector<Eigen::Vector3d> points;
  std::vector<SimulatedSegment> segments;
  // The scene's default image size and focal length (pixels).
  int width = 0;
  int height = 0;
  double focal = 0.0;
  // A segment is observed only where its image is at least this long (pixels).
  double min_segment_px = 0.0;
};

// The surfaces the scene's points and segments lie on, as triangles (two per rectangle): "planes" the
// walls x = 0 and y = 0 over [0, 2] × [0, 2]; "box" the four sides and the top of [−1, 1]² × [0, 1.5];
// "volume" none (its features fill a cube). Dense ground truth for the surface evaluation's tests.
struct SimulatedTriangle {
  Eigen::Vector3d a, b, c;
};
std::vector<SimulatedTriangle> SimulatedSceneSurface(const std::string& name);

// True for "planes", "box" and "volume".
bool IsSimulatedSceneName(const std::string& name);

// The scene `name` with `views` cameras, `points` points and `segments` segments, drawn from `rng`.
// Requires IsSimulatedSceneName(name).
SimulatedScene MakeSimulatedScene(const std::string& name, int views, int points, int segments, std::mt19937_64* rng);

}  // namespace plucker
