// Line matching timings (pipeline/line_matching, MatchModelLines, one thread), on simulated detections
// (noise 0.5 px, misses, truncation, fragments, 40 clutter segments per image, parallel twins):
//   BM_LineMatchingPerPair  the planes scene, 10 views, ~200 segments per image: the time per image
//                           pair (all 45 pairs are neighbours) is the `per_pair` counter;
//   BM_LineMatchingScale/N  N images along a façade (a wall 0.5 units wider per image, cameras 6 units
//                           in front, every image seeing ~170 lines of it, 8 neighbours): the scene
//                           grows with the images, as a real capture does, so `per_image` stays flat
//                           when the cost is linear.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "plucker/matching/match_model_lines.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/simulation/simulated_detections.h"

namespace plucker {
namespace {

simulation::SimulatedDetections Detections(const std::string& scene, int views, int lines, int max_line_track) {
  simulation::SimulationOptions options;
  options.scene = scene;
  options.views = views;
  options.lines = lines;
  options.points = 40 * views;
  options.noise_px = 0.0;
  options.max_line_track = max_line_track;
  colmap::Reconstruction truth;
  std::string error;
  simulation::SimulatedDetections detections;
  if (!simulation::SimulateScene(options, &truth, &error) ||
      !simulation::SimulateLineDetections(truth, simulation::DetectionSimulationOptions(), &detections, &error)) {
    detections = simulation::SimulatedDetections();
  }
  return detections;
}

// A façade: the wall y = 0, x ∈ [−4, L + 4], z ∈ [0, 3] with L = 0.5·views (so that the first and last
// images see as much wall as the others), covered with segments (vertical,
// horizontal and oblique, 0.3–1.2 long, 25 per unit of length) and points; cameras at y = −6 every 0.5
// along x at heights 1.2–1.8, yawed by up to ±12°, each looking at the wall. Tracks are every image that
// sees both endpoints.
colmap::Reconstruction Facade(int views) {
  constexpr double kSpacing = 0.5, kDistance = 6.0, kHeight = 3.0;
  constexpr double kMargin = 4.0;
  const double length = kSpacing * views + 2.0 * kMargin;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  colmap::Reconstruction model;
  colmap::Camera camera;
  camera.camera_id = 1;
  camera.model_id = colmap::CameraModelNameToId("PINHOLE");
  camera.width = 1024;
  camera.height = 768;
  camera.params = {900.0, 900.0, 512.0, 384.0};
  model.cameras[1] = camera;
  for (int i = 0; i < views; ++i) {
    colmap::Image image;
    image.image_id = static_cast<colmap::image_t>(i + 1);
    image.camera_id = 1;
    image.name = "facade_" + std::to_string(i) + ".png";
    const Eigen::Vector3d center(kMargin + kSpacing * (i + 0.5), -kDistance, 1.2 + 0.6 * unit(rng));
    const double yaw = (unit(rng) - 0.5) * 24.0 * 3.14159265358979 / 180.0;
    // Camera axes: x right (along the wall), y down, z forward (towards +y), then yawed about the vertical.
    Eigen::Matrix3d world_from_cam;
    world_from_cam.col(0) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
    world_from_cam.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
    world_from_cam.col(2) = Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    const Eigen::Matrix3d R = world_from_cam.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(R);
    image.cam_from_world.translation = -R * center;
    model.images[image.image_id] = image;
  }
  auto visible = [&](const colmap::Image& image, const Eigen::Vector3d& X, Eigen::Vector2d* x) {
    const Eigen::Vector3d in_cam = image.cam_from_world * X;
    if (in_cam.z() <= 0.1) return false;
    *x = camera.ImgFromCam(in_cam);
    return x->x() >= 0 && x->y() >= 0 && x->x() < 1024 && x->y() < 768;
  };
  colmap::point3D_t next_point = 1;
  for (int p = 0; p < static_cast<int>(40 * length); ++p) {
    const Eigen::Vector3d X(length * unit(rng), 0.0, kHeight * unit(rng));
    colmap::Point3D point;
    point.point3D_id = next_point;
    point.xyz = X;
    for (auto& [id, image] : model.images) {
      Eigen::Vector2d x;
      if (!visible(image, X, &x)) continue;
      point.track.push_back({id, static_cast<colmap::point2D_t>(image.points2D.size())});
      image.points2D.push_back({x, next_point});
    }
    if (point.track.size() >= 2) model.points3D[next_point++] = point;
  }
  colmap::line3D_t next_line = 1;
  for (int l = 0; l < static_cast<int>(25 * length); ++l) {
    const Eigen::Vector3d a(length * unit(rng), 0.0, kHeight * unit(rng));
    const double kind = unit(rng);
    const double angle = kind < 0.4 ? 1.5707963 : kind < 0.7 ? 0.0 : 3.14159265 * unit(rng);
    const Eigen::Vector3d b = a + (0.3 + 0.9 * unit(rng)) * Eigen::Vector3d(std::cos(angle), 0.0, std::sin(angle));
    colmap::Line3D line;
    line.line3D_id = next_line;
    line.p1 = a;
    line.p2 = b;
    line.line = PluckerLine::FromPoints(a, b).Normalized();
    for (const auto& [id, image] : model.images) {
      Eigen::Vector2d xa, xb;
      if (visible(image, a, &xa) && visible(image, b, &xb) && (xa - xb).norm() > 20.0) line.track.push_back({id, 0});
    }
    if (line.track.size() >= 2) model.lines3D[next_line++] = line;
  }
  return model;
}

simulation::SimulatedDetections FacadeDetections(int views) {
  simulation::SimulatedDetections detections;
  std::string error;
  if (!simulation::SimulateLineDetections(Facade(views), simulation::DetectionSimulationOptions(), &detections,
                                          &error)) {
    detections = simulation::SimulatedDetections();
  }
  return detections;
}

void Run(benchmark::State& state, const simulation::SimulatedDetections& detections, int neighbors = 20) {
  if (detections.model.images.empty()) {
    state.SkipWithError("simulation failed");
    return;
  }
  matching::LineMatchingOptions options;
  options.num_neighbors = neighbors;
  matching::LineMatchingReport report;
  for (auto _ : state) {
    colmap::Reconstruction model = detections.model;
    if (!matching::MatchModelLines(&model, nullptr, options, &report)) state.SkipWithError(report.message.c_str());
    benchmark::DoNotOptimize(model);
  }
  const double images = static_cast<double>(detections.model.images.size());
  state.counters["segments_per_image"] = detections.model.segments2D.size() / images;
  state.counters["pairs"] = report.image_pairs;
  state.counters["tracks"] = report.tracks.tracks;
  state.counters["per_pair"] = benchmark::Counter(
      report.image_pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_image"] =
      benchmark::Counter(images, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_LineMatchingPerPair(benchmark::State& state) {
  static const simulation::SimulatedDetections detections = Detections("planes", 10, 170, 0);
  Run(state, detections);
}
BENCHMARK(BM_LineMatchingPerPair)->Unit(benchmark::kMillisecond);

void BM_LineMatchingScale(benchmark::State& state) {
  // 8 neighbours: a count that 10 images can already fill, so that all three sizes match as many pairs
  // per image.
  Run(state, FacadeDetections(static_cast<int>(state.range(0))), 8);
}
BENCHMARK(BM_LineMatchingScale)->Arg(10)->Arg(40)->Arg(160)->Arg(640)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace plucker
