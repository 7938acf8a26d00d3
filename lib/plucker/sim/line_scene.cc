#include "plucker/sim/line_scene.h"
#include "plucker/sim/random_draws.h"

#include <cmath>

#include "plucker/geometry/projective_camera.h"
#include "plucker/sim/synthetic_camera.h"

namespace plucker {

LineScene MakeTwoPlaneScene(int num_views) {
  LineScene scene;
  // Plane x = 0 (spanned by y, z) and plane y = 0 (spanned by x, z): two walls meeting along the z axis.
  const Eigen::Vector3d ey = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  for (const Eigen::Vector3d& along : {ey, ex}) {
    // Two near-horizontal, one vertical and one slanted segment on each wall.
    scene.segments.push_back({0.2 * along + 0.3 * ez, 1.8 * along + 0.4 * ez});
    scene.segments.push_back({0.3 * along + 1.5 * ez, 1.7 * along + 1.3 * ez});
    scene.segments.push_back({1.0 * along + 0.1 * ez, 1.1 * along + 1.9 * ez});
    scene.segments.push_back({0.4 * along + 1.9 * ez, 1.6 * along + 0.2 * ez});
  }
  const Eigen::Vector3d target(0.8, 0.8, 1.0);
  const double radius = 6.0;
  for (int i = 0; i < num_views; ++i) {
    // Spread the cameras over a 70° arc in front of both walls (azimuth 10°…80°), at varying heights.
    const double azimuth = (45.0 + ((i + 0.5) / num_views - 0.5) * 70.0) * M_PI / 180.0;
    const double elevation = (10.0 + 15.0 * std::sin(1.7 * i)) * M_PI / 180.0;
    const Eigen::Vector3d center =
        target + radius * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    scene.cameras.push_back({LookAtCamera(center, target, 1000.0, 1024.0, 1024.0), 1024.0, 1024.0});
  }
  return scene;
}

std::vector<LineObservation> ObserveSegment(const LineScene& scene, const Segment3D& segment, int points_per_view,
                                            double sigma, std::mt19937_64* rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<LineObservation> views;
  for (const SimCamera& camera : scene.cameras) {
    LineObservation view;
    view.P = camera.P;
    view.width = camera.width;
    view.height = camera.height;
    const Eigen::Vector2d a = ProjectPoint(camera.P, segment.start);
    const Eigen::Vector2d b = ProjectPoint(camera.P, segment.end);
    for (int j = 0; j < points_per_view; ++j) {
      const double t = points_per_view > 1 ? static_cast<double>(j) / (points_per_view - 1) : 0.5;
      Eigen::Vector2d x = (1.0 - t) * a + t * b;
      if (sigma > 0.0) x += sigma * DrawVector2(noise, *rng);
      view.points.push_back(x);
    }
    views.push_back(view);
  }
  return views;
}

}  // namespace plucker
