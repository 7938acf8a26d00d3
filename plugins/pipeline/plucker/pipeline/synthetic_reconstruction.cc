#include "plucker/pipeline/synthetic_reconstruction.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/pipeline/synthetic_camera.h"

namespace plucker {
namespace pipeline {
namespace {

Eigen::Vector3d RandomUnit(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(*rng), n(*rng), n(*rng)).normalized();
}

}  // namespace

colmap::Reconstruction MakeSyntheticReconstruction(const SyntheticSceneOptions& options) {
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, options.sigma_px);
  auto noisy = [&](const Eigen::Vector2d& x) {
    return options.sigma_px > 0.0 ? Eigen::Vector2d(x + Eigen::Vector2d(noise(rng), noise(rng))) : x;
  };
  colmap::Reconstruction model;
  for (int c = 0; c < options.num_cameras; ++c) {
    colmap::Camera camera;
    camera.camera_id = static_cast<colmap::camera_t>(c + 1);
    camera.model_id = options.camera_model_id;
    camera.width = options.width;
    camera.height = options.height;
    camera.params = pipeline::DefaultCameraParams(options.camera_model_id, options.focal * (1.0 + 0.02 * c), options.width, options.height);
    model.cameras[camera.camera_id] = camera;
  }
  std::vector<Eigen::Vector3d> centers;
  for (int i = 0; i < options.num_images; ++i) {
    const double angle = 2.0 * M_PI * i / options.num_images;
    const Eigen::Vector3d center(options.ring_radius * std::cos(angle), options.ring_radius * std::sin(angle),
                                 options.ring_height * unit(rng));
    const Eigen::Vector3d target = 0.1 * options.scene_half_size * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    colmap::Image image;
    image.image_id = static_cast<colmap::image_t>(i + 1);
    image.name = "image" + std::to_string(i + 1) + ".png";
    image.camera_id = static_cast<colmap::camera_t>(i % options.num_cameras + 1);
    image.cam_from_world = pipeline::LookAtPose(center, target);
    model.images[image.image_id] = image;
    centers.push_back(center);
  }
  // Projection if the point is in front and inside the image (with a margin).
  auto project = [&](const colmap::Image& image, const Eigen::Vector3d& world, Eigen::Vector2d* pixel) {
    const Eigen::Vector3d in_cam = image.cam_from_world * world;
    if (in_cam.z() < 0.1) return false;
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    *pixel = camera.ImgFromCam(in_cam);
    return pixel->x() > 1.0 && pixel->y() > 1.0 && pixel->x() < camera.width - 1.0 && pixel->y() < camera.height - 1.0;
  };
  // The images that see `world`, nearest first, at most `max_track`.
  auto visible = [&](const std::vector<Eigen::Vector3d>& points, int max_track) {
    std::vector<std::pair<double, colmap::image_t>> seen;
    for (int i = 0; i < options.num_images; ++i) {
      const colmap::Image& image = model.images.at(static_cast<colmap::image_t>(i + 1));
      bool all = true;
      Eigen::Vector2d pixel;
      for (const Eigen::Vector3d& p : points) all = all && project(image, p, &pixel);
      if (all) seen.push_back({(centers[i] - points[0]).squaredNorm(), image.image_id});
    }
    std::sort(seen.begin(), seen.end());
    if (max_track > 0 && static_cast<int>(seen.size()) > max_track) seen.resize(max_track);
    std::vector<colmap::image_t> ids;
    for (const auto& s : seen) ids.push_back(s.second);
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  const double h = options.scene_half_size;
  colmap::point3D_t next_point = 1;
  for (int p = 0; p < options.num_points; ++p) {
    const Eigen::Vector3d xyz(h * unit(rng), h * unit(rng), h * unit(rng));
    const std::vector<colmap::image_t> ids = visible({xyz}, options.max_point_track);
    if (ids.size() < 2) continue;
    colmap::Point3D point;
    point.point3D_id = next_point++;
    point.xyz = xyz;
    for (const colmap::image_t id : ids) {
      colmap::Image& image = model.images.at(id);
      Eigen::Vector2d pixel;
      project(image, xyz, &pixel);
      colmap::Point2D keypoint;
      keypoint.xy = noisy(pixel);
      keypoint.point3D_id = point.point3D_id;
      point.track.push_back({id, static_cast<colmap::point2D_t>(image.points2D.size())});
      image.points2D.push_back(keypoint);
    }
    model.points3D[point.point3D_id] = point;
  }
  colmap::line3D_t next_line = 1;
  std::map<colmap::image_t, colmap::segment_t> next_segment;
  for (int l = 0; l < options.num_lines; ++l) {
    const Eigen::Vector3d mid(h * unit(rng), h * unit(rng), h * unit(rng));
    const Eigen::Vector3d dir = RandomUnit(&rng);
    const double half_length = h * (0.2 + 0.3 * std::abs(unit(rng)));
    const Eigen::Vector3d a = mid - half_length * dir, b = mid + half_length * dir;
    const std::vector<colmap::image_t> ids = visible({a, b}, options.max_line_track);
    if (ids.size() < 2) continue;
    colmap::Line3D line;
    line.line3D_id = next_line++;
    line.line = PluckerLine::FromPoints(a, b).Normalized();
    line.p1 = a;
    line.p2 = b;
    for (const colmap::image_t id : ids) {
      Eigen::Vector2d pa, pb;
      project(model.images.at(id), a, &pa);
      project(model.images.at(id), b, &pb);
      colmap::LineSegment2D segment;
      segment.image_id = id;
      segment.segment_id = next_segment[id]++;
      segment.p1 = noisy(pa);
      segment.p2 = noisy(pb);
      segment.line3D_id = line.line3D_id;
      model.segments2D[{id, segment.segment_id}] = segment;
      line.track.push_back({id, segment.segment_id});
    }
    model.lines3D[line.line3D_id] = line;
  }
  return model;
}

void PerturbReconstruction(const PerturbationOptions& options, colmap::Reconstruction* model) {
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const double deg = M_PI / 180.0;
  for (auto& [id, image] : model->images) {
    if (options.keep.count(id) > 0) continue;
    const Eigen::Vector3d center = image.ProjectionCenter() + options.center_shift * RandomUnit(&rng);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(options.rotation_deg * deg, RandomUnit(&rng))) * image.cam_from_world.rotation;
    image.cam_from_world.rotation = q.normalized();
    image.cam_from_world.translation = -(q.normalized().toRotationMatrix() * center);
  }
  for (auto& [id, point] : model->points3D) {
    point.xyz += options.point_sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
  }
  for (auto& [id, line] : model->lines3D) {
    const Eigen::Vector3d mid = 0.5 * (line.p1 + line.p2);
    const Eigen::Vector3d u = line.line.UnitDirection();
    Eigen::Vector3d axis = RandomUnit(&rng);
    axis = (axis - axis.dot(u) * u).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(options.line_rotation_deg * deg, axis).toRotationMatrix();
    Eigen::Vector3d shift = RandomUnit(&rng);
    shift = options.line_shift * (shift - shift.dot(u) * u).normalized();
    line.p1 = mid + shift + R * (line.p1 - mid);
    line.p2 = mid + shift + R * (line.p2 - mid);
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
}

}  // namespace pipeline
}  // namespace plucker
