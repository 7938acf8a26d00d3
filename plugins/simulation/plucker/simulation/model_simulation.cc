#include "plucker/simulation/model_simulation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/sim/simulated_scene.h"
#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/synthetic_camera.h"

namespace plucker {
namespace simulation {

namespace {

constexpr double kMinDepth = 0.1;

bool CheckOptions(const SimulationOptions& o, std::string* error) {
  if (!IsSimulatedSceneName(o.scene)) return *error = "unknown --scene '" + o.scene + "' (planes, box, volume)", false;
  if (o.views < 2 || o.views > 100000) return *error = "--views must be in 2…100000", false;
  if (o.lines < 0 || o.points < 0 || o.lines > 1000000 || o.points > 10000000) {
    return *error = "--lines and --points must be in 0…1e6 / 1e7", false;
  }
  if (!(o.noise_px >= 0.0) || !(o.pose_noise_deg >= 0.0) || !(o.pose_noise_frac >= 0.0) ||
      !(o.point_noise_frac >= 0.0)) {
    return *error = "noise levels must be non-negative numbers", false;
  }
  if (!colmap::CameraModelExists(colmap::CameraModelNameToId(o.camera_model))) {
    return *error = "--camera must name a COLMAP camera model (PINHOLE, SIMPLE_RADIAL, OPENCV, ...), got '" +
                    o.camera_model + "'",
           false;
  }
  if (o.cameras < 0 || o.cameras > o.views) return *error = "--cameras must be in 0…views (0: one per image)", false;
  if (o.width < 0 || o.height < 0 || o.width > 100000 || o.height > 100000 || !(o.focal >= 0.0 && o.focal < 1e7)) {
    return *error = "--width, --height and --focal must be positive (0: the scene's default)", false;
  }
  if (o.max_point_track < 0 || o.max_line_track < 0 || o.max_point_track == 1 || o.max_line_track == 1) {
    return *error = "--max-track-length must be 0 (every view) or at least 2", false;
  }
  if (o.segment_samples < 0 || o.segment_samples > 100) {
    return *error = "--segment-samples must be in 0…100", false;
  }
  if (o.min_point_track < 0 || o.min_point_track == 1 ||
      (o.min_point_track > 0 && o.min_point_track > o.max_point_track)) {
    return *error = "--min-track-length must be 0 or in 2…max-track-length", false;
  }
  return true;
}

colmap::Camera MakeCamera(colmap::camera_t id, const std::string& model, int width, int height, double focal) {
  colmap::Camera camera;
  camera.camera_id = id;
  camera.model_id = colmap::CameraModelNameToId(model);
  camera.width = static_cast<uint64_t>(width);
  camera.height = static_cast<uint64_t>(height);
  const double cx = width / 2.0, cy = height / 2.0;
  // The three documented defaults; any other model gets the shared mild-distortion parameters.
  if (model == "PINHOLE") {
    camera.params = {focal, focal, cx, cy};
  } else if (model == "SIMPLE_RADIAL") {
    camera.params = {focal, cx, cy, -0.05};
  } else if (model == "OPENCV") {
    camera.params = {focal, focal, cx, cy, -0.05, 0.01, 0.001, -0.001};
  } else {
    camera.params = DefaultCameraParams(camera.model_id, focal, width, height);
  }
  return camera;
}

// Cameras and images of the scene's views (no observations yet).
void AddViews(const SimulationOptions& o, const SimulatedScene& scene, colmap::Reconstruction* model) {
  const int width = o.width > 0 ? o.width : scene.width;
  const int height = o.height > 0 ? o.height : scene.height;
  const double focal = o.focal > 0.0 ? o.focal : scene.focal;
  const int num_cameras = o.cameras > 0 ? o.cameras : static_cast<int>(scene.views.size());
  for (int c = 0; c < num_cameras; ++c) {
    const colmap::camera_t id = static_cast<colmap::camera_t>(c + 1);
    const double camera_focal = o.cameras > 0 ? focal * (1.0 + 0.02 * c) : focal;
    model->cameras[id] = MakeCamera(id, o.camera_model, width, height, camera_focal);
  }
  for (size_t i = 0; i < scene.views.size(); ++i) {
    colmap::Image image;
    image.image_id = static_cast<colmap::image_t>(i + 1);
    image.camera_id = static_cast<colmap::camera_t>(i % num_cameras + 1);
    char name[32];
    std::snprintf(name, sizeof(name), "sim_%04zu.png", i);
    image.name = name;
    image.cam_from_world = LookAtPose(scene.views[i].center, scene.views[i].target);
    model->images[image.image_id] = image;
  }
}

// Projects a world point into an image; false if it is behind the camera or outside the image.
bool Observe(const colmap::Reconstruction& model, const colmap::Image& image, const Eigen::Vector3d& world,
             Eigen::Vector2d* pixel) {
  const Eigen::Vector3d in_cam = image.cam_from_world * world;
  if (!(in_cam.z() > kMinDepth)) return false;
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  *pixel = camera.ImgFromCam(in_cam);
  return pixel->x() >= 0.0 && pixel->y() >= 0.0 && pixel->x() < camera.width && pixel->y() < camera.height;
}

// The images that see a feature at `anchor`, given by `seen` (image id, distance to the camera centre),
// cut to the `max_track` nearest (0: all), in ascending id order.
template <typename Observation>
void KeepNearest(int max_track, std::vector<std::pair<double, Observation>>* seen) {
  if (max_track > 0 && static_cast<int>(seen->size()) > max_track) {
    std::partial_sort(seen->begin(), seen->begin() + max_track, seen->end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    seen->resize(max_track);
  }
  std::sort(seen->begin(), seen->end(), [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
}

void AddPoints(const SimulationOptions& o, const SimulatedScene& scene, colmap::Reconstruction* model) {
  colmap::point3D_t next_id = 1;
  // Its own stream, so that the track lengths do not shift the scene's other random numbers.
  std::mt19937_64 track_rng(o.seed * 2 + 3);
  std::uniform_int_distribution<int> track_length(o.min_point_track, std::max(o.min_point_track, o.max_point_track));
  for (const Eigen::Vector3d& X : scene.points) {
    std::vector<std::pair<double, std::pair<colmap::image_t, Eigen::Vector2d>>> seen;
    for (const auto& [id, image] : model->images) {
      Eigen::Vector2d x;
      if (Observe(*model, image, X, &x)) seen.push_back({(image.ProjectionCenter() - X).norm(), {id, x}});
    }
    KeepNearest(o.min_point_track > 0 ? track_length(track_rng) : o.max_point_track, &seen);
    if (seen.size() < 2) continue;
    colmap::Point3D point;
    point.point3D_id = next_id++;
    point.xyz = X;
    point.error = 0.0;
    for (const auto& [distance, observation] : seen) {
      colmap::Image& image = model->images.at(observation.first);
      point.track.push_back({image.image_id, static_cast<colmap::point2D_t>(image.points2D.size())});
      image.points2D.push_back({observation.second, point.point3D_id});
    }
    model->points3D[point.point3D_id] = point;
  }
}

void AddLines(const SimulationOptions& o, const SimulatedScene& scene, colmap::Reconstruction* model) {
  colmap::line3D_t next_id = 1;
  std::map<colmap::image_t, colmap::segment_t> next_segment;
  for (const SimulatedSegment& s : scene.segments) {
    std::vector<std::pair<double, std::pair<colmap::image_t, std::pair<Eigen::Vector2d, Eigen::Vector2d>>>> seen;
    for (const auto& [id, image] : model->images) {
      Eigen::Vector2d xa, xb;
      if (Observe(*model, image, s.a, &xa) && Observe(*model, image, s.b, &xb) &&
          (xa - xb).norm() >= scene.min_segment_px) {
        seen.push_back({(image.ProjectionCenter() - 0.5 * (s.a + s.b)).norm(), {id, {xa, xb}}});
      }
    }
    KeepNearest(o.max_line_track, &seen);
    if (seen.size() < 2) continue;
    colmap::Line3D line;
    line.line3D_id = next_id++;
    line.line = PluckerLine::FromPoints(s.a, s.b).Normalized();
    line.p1 = s.a;
    line.p2 = s.b;
    line.error = 0.0;
    for (const auto& [distance, observation] : seen) {
      const colmap::image_t image_id = observation.first;
      const colmap::segment_t segment_id = next_segment[image_id]++;
      colmap::LineSegment2D& segment = model->segments2D[{image_id, segment_id}];
      segment = {image_id, segment_id, observation.second.first, observation.second.second, line.line3D_id, {}};
      for (int j = 1; j <= o.segment_samples; ++j) {
        const double fraction = static_cast<double>(j) / (o.segment_samples + 1);
        Eigen::Vector2d x;
        if (Observe(*model, model->images.at(image_id), s.a + fraction * (s.b - s.a), &x)) segment.samples.push_back(x);
      }
      line.track.push_back({image_id, segment_id});
    }
    model->lines3D[line.line3D_id] = line;
  }
}

}  // namespace

bool SimulateScene(const SimulationOptions& options, colmap::Reconstruction* truth, std::string* error) {
  if (!CheckOptions(options, error)) return false;
  std::mt19937_64 rng(options.seed);
  const SimulatedScene scene = MakeSimulatedScene(options.scene, options.views, options.points, options.lines, &rng);
  *truth = colmap::Reconstruction();
  AddViews(options, scene, truth);
  AddPoints(options, scene, truth);
  AddLines(options, scene, truth);
  return true;
}

bool SimulateNoisyScene(const SimulationOptions& options, colmap::Reconstruction* model, std::string* error) {
  if (!SimulateScene(options, model, error)) return false;
  AddObservationNoise(options.noise_px, options.seed * 2 + 1, model);
  return true;
}

bool SimulateModels(const SimulationOptions& options, colmap::Reconstruction* input, colmap::Reconstruction* reference,
                    std::string* error) {
  if (!SimulateScene(options, reference, error)) return false;
  *input = *reference;
  // Separate streams for the noise and the perturbation, so that one does not shift the other.
  AddObservationNoise(options.noise_px, options.seed * 2 + 1, input);
  PerturbationOptions perturbation;
  perturbation.rotation_deg = options.pose_noise_deg;
  perturbation.center_shift = 2.0 * options.pose_noise_frac;
  perturbation.point_sigma = 2.0 * options.point_noise_frac / std::sqrt(3.0);
  perturbation.seed = options.seed * 2 + 2;
  PerturbReconstruction(perturbation, input);
  input->lines3D.clear();  // the tracks stay as the segments' LINE3D_IDs
  return true;
}

}  // namespace simulation
}  // namespace plucker
