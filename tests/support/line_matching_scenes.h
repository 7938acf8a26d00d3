#pragma once

// Shared by the line matching tests: a simulated scene with detector-like segments (truth kept aside),
// and the matching views built from it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plucker/matching/matching_view.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/simulation/simulated_detections.h"

namespace plucker {
namespace matching {
namespace testing {

// The exact scene (simulation::SimulateScene) and its detections. Clean detections: no noise, misses, clutter,
// truncation, fragments or twins, so that every true segment is the exact image of its 3D segment.
inline simulation::DetectionSimulationOptions CleanDetections() {
  simulation::DetectionSimulationOptions clean;
  clean.noise_px = 0.0;
  clean.miss_probability = 0.0;
  clean.truncation = 0.0;
  clean.fragment_probability = 0.0;
  clean.clutter_per_image = 0;
  clean.twin_fraction = 0.0;
  return clean;
}

inline simulation::SimulatedDetections SimulateDetections(const simulation::SimulationOptions& scene,
                                                          const simulation::DetectionSimulationOptions& detection) {
  colmap::Reconstruction truth;
  std::string error;
  EXPECT_TRUE(simulation::SimulateScene(scene, &truth, &error)) << error;
  simulation::SimulatedDetections out;
  EXPECT_TRUE(simulation::SimulateLineDetections(truth, detection, &out, &error)) << error;
  return out;
}

inline simulation::SimulationOptions Scene(const std::string& name, int views, int lines,
                                           const std::string& camera = "PINHOLE") {
  simulation::SimulationOptions options;
  options.scene = name;
  options.views = views;
  options.lines = lines;
  options.points = 300;
  options.noise_px = 0.0;
  options.camera_model = camera;
  return options;
}

inline std::vector<MatchingView> Views(const colmap::Reconstruction& model, const LineMatchingOptions& options = {}) {
  std::vector<MatchingView> views;
  std::string error;
  EXPECT_TRUE(BuildMatchingViews(model, nullptr, options, &views, &error)) << error;
  return views;
}

// The index of the segment with this SEGMENT_ID in a view, or −1.
inline int SegmentIndexOf(const MatchingView& view, colmap::segment_t id) {
  for (size_t k = 0; k < view.segments.size(); ++k) {
    if (view.segments[k].segment_id == id) return static_cast<int>(k);
  }
  return -1;
}

// Horizontal lines on the wall y = 0 seen by cameras that move sideways along x, 5 units in front: every
// line is parallel to every baseline, the degenerate case of line triangulation (as forward motion
// along a corridor's lines is). Exact 3D lines with their tracks, for simulation::SimulateLineDetections.
inline colmap::Reconstruction LinesAlongTheMotion(int views) {
  colmap::Reconstruction model;
  colmap::Camera camera;
  camera.camera_id = 1;
  camera.model_id = colmap::CameraModelNameToId("PINHOLE");
  camera.width = 800;
  camera.height = 600;
  camera.params = {700.0, 700.0, 400.0, 300.0};
  model.cameras[1] = camera;
  Eigen::Matrix3d R;  // camera x along world x, y down (−z), z forward (+y)
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  for (int i = 0; i < views; ++i) {
    colmap::Image image;
    image.image_id = static_cast<colmap::image_t>(i + 1);
    image.camera_id = 1;
    image.name = "along_" + std::to_string(i) + ".png";
    image.cam_from_world.rotation = Eigen::Quaterniond(R);
    image.cam_from_world.translation = -R * Eigen::Vector3d(0.3 * i, -5.0, 1.0);
    model.images[image.image_id] = image;
  }
  for (int k = 0; k < 40; ++k) {
    colmap::Line3D line;
    line.line3D_id = static_cast<colmap::line3D_t>(k + 1);
    line.p1 = Eigen::Vector3d(-1.0 + 0.05 * k, 0.0, 0.05 * k);
    line.p2 = line.p1 + Eigen::Vector3d(1.5, 0.0, 0.0);
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    model.lines3D[line.line3D_id] = line;
  }
  // Points on the wall, seen by every image (for co-visibility).
  for (int k = 0; k < 50; ++k) {
    colmap::Point3D point;
    point.point3D_id = static_cast<colmap::point3D_t>(k + 1);
    point.xyz = Eigen::Vector3d(-1.0 + 0.06 * k, 0.0, 0.04 * k);
    for (auto& [id, image] : model.images) {
      const Eigen::Vector2d x = camera.ImgFromCam(image.cam_from_world * point.xyz);
      point.track.push_back({id, static_cast<colmap::point2D_t>(image.points2D.size())});
      image.points2D.push_back({x, point.point3D_id});
    }
    model.points3D[point.point3D_id] = point;
  }
  return model;
}

}  // namespace testing
}  // namespace matching
}  // namespace plucker
