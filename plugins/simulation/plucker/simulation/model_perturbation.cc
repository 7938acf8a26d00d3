#include "plucker/simulation/model_perturbation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace plucker {
namespace simulation {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Eigen::Vector3d RandomUnit(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double x = n(*rng), y = n(*rng), z = n(*rng);
  return Eigen::Vector3d(x, y, z).normalized();
}

// A random unit vector perpendicular to the unit vector `u`.
Eigen::Vector3d RandomPerpendicular(const Eigen::Vector3d& u, std::mt19937_64* rng) {
  const Eigen::Vector3d v = RandomUnit(rng);
  return (v - v.dot(u) * u).normalized();
}

}  // namespace

void AddObservationNoise(double sigma_px, uint64_t seed, colmap::Reconstruction* model) {
  if (!(sigma_px > 0.0)) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_px);
  auto perturb = [&](Eigen::Vector2d* x) {
    const double dx = noise(rng), dy = noise(rng);
    *x += Eigen::Vector2d(dx, dy);
  };
  for (auto& [id, image] : model->images) {
    for (colmap::Point2D& keypoint : image.points2D) perturb(&keypoint.xy);
  }
  for (auto& [key, segment] : model->segments2D) {
    perturb(&segment.p1);
    perturb(&segment.p2);
  }
  // After every endpoint, so that the endpoints' noise does not depend on whether there are samples.
  for (auto& [key, segment] : model->segments2D) {
    for (Eigen::Vector2d& sample : segment.samples) perturb(&sample);
  }
}

void PerturbReconstruction(const PerturbationOptions& options, colmap::Reconstruction* model) {
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  // A zero amount leaves that part bit-exactly as it was (re-normalising would move it by rounding).
  if (options.rotation_deg != 0.0 || options.center_shift != 0.0) {
    for (auto& [id, image] : model->images) {
      if (options.keep.count(id) > 0) continue;
      const Eigen::Vector3d center = image.ProjectionCenter() + options.center_shift * RandomUnit(&rng);
      const Eigen::Quaterniond rotation(Eigen::AngleAxisd(options.rotation_deg * kDegree, RandomUnit(&rng)));
      const Eigen::Quaterniond q = (rotation * image.cam_from_world.rotation).normalized();
      image.cam_from_world.rotation = q;
      image.cam_from_world.translation = -(q.toRotationMatrix() * center);
    }
  }
  if (options.point_sigma != 0.0) {
    for (auto& [id, point] : model->points3D) {
      const double dx = n(rng), dy = n(rng), dz = n(rng);
      point.xyz += options.point_sigma * Eigen::Vector3d(dx, dy, dz);
    }
  }
  if (options.line_rotation_deg != 0.0 || options.line_shift != 0.0) {
    for (auto& [id, line] : model->lines3D) {
      const Eigen::Vector3d mid = 0.5 * (line.p1 + line.p2);
      const Eigen::Vector3d u = line.line.UnitDirection();
      const Eigen::Vector3d axis = RandomPerpendicular(u, &rng);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(options.line_rotation_deg * kDegree, axis).toRotationMatrix();
      const Eigen::Vector3d shift = options.line_shift * RandomPerpendicular(u, &rng);
      line.p1 = mid + shift + R * (line.p1 - mid);
      line.p2 = mid + shift + R * (line.p2 - mid);
      line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    }
  }
}

}  // namespace simulation
}  // namespace plucker
