#include "plucker/simulation/simulated_detections.h"
#include "plucker/sim/random_draws.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

namespace plucker {
namespace simulation {

namespace {

struct Detection {
  Eigen::Vector2d p1, p2;
  colmap::line3D_t truth;  // kInvalidLine3DId for clutter
};

bool Observe(const colmap::Camera& camera, const colmap::Image& image, const Eigen::Vector3d& X, Eigen::Vector2d* x) {
  const Eigen::Vector3d in_cam = image.cam_from_world * X;
  if (!(in_cam.z() > 1e-3)) return false;
  *x = camera.ImgFromCam(in_cam);
  return x->allFinite() && x->x() >= 0.0 && x->y() >= 0.0 && x->x() < static_cast<double>(camera.width) &&
         x->y() < static_cast<double>(camera.height);
}

// The parallel twin of a line: offset perpendicular to it and to the viewing direction of the nearest
// camera that has it in front, by the distance that images as `offset_px` in that camera.
colmap::Line3D Twin(const colmap::Reconstruction& reference, const colmap::Line3D& line, double offset_px,
                    colmap::line3D_t id, std::mt19937_64* rng) {
  const Eigen::Vector3d mid = 0.5 * (line.p1 + line.p2);
  Eigen::Vector3d viewing = Eigen::Vector3d::UnitZ();
  double depth = 0.0, focal = 1.0;
  for (const auto& [image_id, image] : reference.images) {
    const double z = (image.cam_from_world * mid).z();
    if (z <= 0.0 || (depth > 0.0 && z >= depth)) continue;
    viewing = (mid - image.ProjectionCenter()).normalized();
    depth = z;
    focal = reference.cameras.at(image.camera_id).CalibrationMatrix()(0, 0);
  }
  const Eigen::Vector3d direction = (line.p2 - line.p1).normalized();
  Eigen::Vector3d offset = direction.cross(viewing);
  if (offset.norm() < 1e-6) offset = direction.unitOrthogonal();
  const double sign = std::bernoulli_distribution(0.5)(*rng) ? 1.0 : -1.0;
  offset = sign * offset.normalized() * offset_px * (depth > 0.0 ? depth / focal : 0.01);
  colmap::Line3D twin;
  twin.line3D_id = id;
  twin.p1 = line.p1 + offset;
  twin.p2 = line.p2 + offset;
  twin.line = PluckerLine::FromPoints(twin.p1, twin.p2).Normalized();
  return twin;
}

}  // namespace

bool SimulateLineDetections(const colmap::Reconstruction& reference, const DetectionSimulationOptions& o,
                            SimulatedDetections* out, std::string* error) {
  if (reference.lines3D.empty()) return *error = "the reference model has no 3D lines to detect", false;
  const auto in_unit = [](double x) { return x >= 0.0 && x <= 1.0; };
  if (!(o.noise_px >= 0.0) || !in_unit(o.miss_probability) || !(o.truncation >= 0.0 && o.truncation < 0.5) ||
      !in_unit(o.fragment_probability) || o.clutter_per_image < 0 || !in_unit(o.twin_fraction) ||
      !(o.twin_offset_px >= 0.0)) {
    return *error =
               "detection simulation: probabilities must be in [0, 1], truncation in [0, 0.5), counts and noise "
               "non-negative",
           false;
  }
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);

  *out = SimulatedDetections();
  out->model.cameras = reference.cameras;
  out->model.images = reference.images;
  out->model.points3D = reference.points3D;
  out->lines = reference.lines3D;
  colmap::line3D_t next_id = reference.lines3D.rbegin()->first + 1;
  // Which images may detect each line: those of its reference track (a model whose tracks were capped
  // to the nearest images, as real tracks are, keeps that); twins share their original's.
  std::map<colmap::line3D_t, std::set<colmap::image_t>> seen_by;
  for (const auto& [id, line] : reference.lines3D) {
    for (const colmap::LineTrackElement& e : line.track) seen_by[id].insert(e.image_id);
    if (uniform(rng) < o.twin_fraction) {
      out->lines[next_id] = Twin(reference, line, o.twin_offset_px, next_id, &rng);
      seen_by[next_id] = seen_by[id];
      ++next_id;
    }
  }
  for (auto& [id, line] : out->lines) line.track.clear();

  std::map<colmap::image_t, std::vector<Detection>> detections;
  for (const auto& [image_id, image] : reference.images) {
    const colmap::Camera& camera = reference.cameras.at(image.camera_id);
    std::vector<Detection>& list = detections[image_id];
    for (const auto& [line_id, line] : out->lines) {
      const std::set<colmap::image_t>& images = seen_by[line_id];
      if (!images.empty() && images.count(image_id) == 0) continue;
      Eigen::Vector2d a, b;
      if (!Observe(camera, image, line.p1, &a) || !Observe(camera, image, line.p2, &b) || (a - b).norm() < 20.0)
        continue;
      if (uniform(rng) < o.miss_probability) continue;
      // Positions along the 3D segment, so that pieces stay on the (possibly distorted) image of the line.
      double s0 = o.truncation * uniform(rng), s1 = 1.0 - o.truncation * uniform(rng);
      std::vector<std::pair<double, double>> pieces = {{s0, s1}};
      if (uniform(rng) < o.fragment_probability) {
        const double gap = (0.05 + 0.15 * uniform(rng)) * (s1 - s0);
        const double cut = s0 + (0.3 + 0.4 * uniform(rng)) * (s1 - s0);
        pieces = {{s0, cut - gap / 2}, {cut + gap / 2, s1}};
      }
      for (const auto& [t0, t1] : pieces) {
        Eigen::Vector2d x0, x1;
        if (!Observe(camera, image, line.p1 + t0 * (line.p2 - line.p1), &x0) ||
            !Observe(camera, image, line.p1 + t1 * (line.p2 - line.p1), &x1)) {
          continue;
        }
        x0 += o.noise_px * DrawVector2(gauss, rng);
        x1 += o.noise_px * DrawVector2(gauss, rng);
        list.push_back({x0, x1, line_id});
      }
    }
    const double w = static_cast<double>(camera.width), h = static_cast<double>(camera.height);
    for (int c = 0; c < o.clutter_per_image; ++c) {
      const Eigen::Vector2d start = DrawVector2(uniform, rng).cwiseProduct(Eigen::Vector2d(w, h));
      const double angle = 3.14159265358979323846 * uniform(rng);
      const double length = 20.0 + 130.0 * uniform(rng);
      Eigen::Vector2d end = start + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      end = end.cwiseMax(Eigen::Vector2d(0.0, 0.0)).cwiseMin(Eigen::Vector2d(w - 1e-3, h - 1e-3));
      list.push_back({start, end, colmap::kInvalidLine3DId});
    }
    // Shuffled ids.
    std::vector<colmap::segment_t> ids(list.size());
    std::iota(ids.begin(), ids.end(), 0);
    std::shuffle(ids.begin(), ids.end(), rng);
    for (size_t k = 0; k < list.size(); ++k) {
      const colmap::segment_t sid = ids[k];
      out->model.segments2D[{image_id, sid}] = {image_id, sid, list[k].p1, list[k].p2, colmap::kInvalidLine3DId, {}};
      if (list[k].truth != colmap::kInvalidLine3DId) {
        out->truth[{image_id, sid}] = list[k].truth;
        out->lines[list[k].truth].track.push_back({image_id, sid});
      }
    }
  }
  for (auto& [id, line] : out->lines) std::sort(line.track.begin(), line.track.end());
  return true;
}

}  // namespace simulation
}  // namespace plucker
