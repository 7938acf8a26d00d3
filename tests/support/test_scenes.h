#pragma once

// Random inputs shared by the tests: cameras around a scene, random lines, random observations.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "plucker/geometry/plucker_line.h"
#include "plucker/sim/synthetic_camera.h"
#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker::testing {

inline Eigen::Vector3d RandomUnit(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(*rng), n(*rng), n(*rng)).normalized();
}

inline Vector6d RandomVector6(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d v;
  for (int i = 0; i < 6; ++i) v(i) = n(*rng);
  return v;
}

// A random unit Plücker line passing within `radius` of the origin.
inline PluckerLine RandomLine(std::mt19937_64* rng, double radius = 1.0) {
  std::uniform_real_distribution<double> u(-radius, radius);
  const Eigen::Vector3d p(u(*rng), u(*rng), u(*rng));
  return PluckerLine::FromPointDirection(p, RandomUnit(rng)).Normalized();
}

// `num_views` 640×480 cameras (focal 500 px) at distance 4–8 from the origin, looking near it, and a
// segment of length ~2 through the origin region seen by all of them; `points` noisy points per view.
struct RandomTrack {
  std::vector<LineObservation> views;
  PluckerLine truth;
};

inline RandomTrack MakeRandomTrack(std::mt19937_64* rng, int num_views, double sigma, int points = 2,
                                   const Eigen::Vector3d& world_offset = Eigen::Vector3d::Zero()) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> dist(4.0, 8.0);
  std::normal_distribution<double> noise(0.0, sigma);
  const Eigen::Vector3d a = 0.3 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) - RandomUnit(rng);
  const Eigen::Vector3d b = 0.3 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) + RandomUnit(rng);
  RandomTrack track;
  track.truth = PluckerLine::FromPoints(a + world_offset, b + world_offset).Normalized();
  for (int i = 0; i < num_views; ++i) {
    const Eigen::Vector3d center = dist(*rng) * RandomUnit(rng) + world_offset;
    const Eigen::Vector3d target = 0.2 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) + world_offset;
    LineObservation view;
    view.P = LookAtCamera(center, target, 500.0, 640.0, 480.0, RandomUnit(rng));
    view.width = 640.0;
    view.height = 480.0;
    const Eigen::Vector2d xa = (view.P * (a + world_offset).homogeneous()).hnormalized();
    const Eigen::Vector2d xb = (view.P * (b + world_offset).homogeneous()).hnormalized();
    for (int j = 0; j < points; ++j) {
      const double t = points > 1 ? static_cast<double>(j) / (points - 1) : 0.5;
      Eigen::Vector2d x = (1.0 - t) * xa + t * xb;
      if (sigma > 0.0) x += Eigen::Vector2d(noise(*rng), noise(*rng));
      view.points.push_back(x);
    }
    track.views.push_back(view);
  }
  return track;
}

}  // namespace plucker::testing
