#include "plucker/sim/trajectory_scene.h"
#include "plucker/sim/random_draws.h"

#include <algorithm>
#include <cmath>

#include "plucker/base/math_constants.h"
#include "plucker/sim/synthetic_camera.h"

namespace plucker {

namespace {

constexpr double kFocal = 400.0;
constexpr double kWidth = 640.0;
constexpr double kHeight = 480.0;

bool Visible(const TrajectoryScene& scene, const Eigen::Vector3d& x) {
  for (const SimCamera& camera : scene.cameras) {
    const Eigen::Vector3d image = camera.P * x.homogeneous();
    if (!(image.z() > 0.5)) return false;  // P = K[R | t] with K(2,2) = 1: the depth
    const Eigen::Vector2d pixel = image.hnormalized();
    if (pixel.x() < 1.0 || pixel.x() > camera.width - 1.0 || pixel.y() < 1.0 || pixel.y() > camera.height - 1.0) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* ToString(TrajectoryKind kind) {
  switch (kind) {
    case TrajectoryKind::kSideways: return "sideways";
    case TrajectoryKind::kForward: return "forward";
    case TrajectoryKind::kAlongOpticalAxis: return "along the optical axis";
  }
  return "unknown";
}

TrajectoryScene MakeTrajectoryScene(TrajectoryKind kind, int num_views, int num_lines, int num_coplanar,
                                    uint64_t seed) {
  TrajectoryScene scene;
  scene.path_direction = kind == TrajectoryKind::kSideways ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Vector3d look = Eigen::Vector3d::UnitY();
  if (kind == TrajectoryKind::kForward) {
    const double yaw = 20.0 * kPi / 180.0;
    const double pitch = 10.0 * kPi / 180.0;
    look = Eigen::Vector3d(-std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch), -std::sin(pitch));
  }
  for (int i = 0; i < num_views; ++i) {
    const double t = num_views > 1 ? -1.0 + 2.0 * i / (num_views - 1) : 0.0;
    const Eigen::Vector3d center = scene.path_point + t * scene.path_direction;
    scene.cameras.push_back({LookAtCamera(center, center + look, kFocal, kWidth, kHeight), kWidth, kHeight});
  }

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> ahead(4.0, 12.0);
  std::uniform_real_distribution<double> length(1.0, 3.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  // A point in front of the cameras, in the direction they look.
  auto random_point = [&] {
    const Eigen::Vector3d side = look.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = side.cross(look).normalized();
    const double depth = ahead(rng);
    const double along_up = unit(rng), along_side = unit(rng);  // in this order: random_draws.h
    return Eigen::Vector3d(depth * look + 0.6 * depth * along_side * side + 0.45 * depth * along_up * up);
  };
  for (int k = 0; k < num_lines; ++k) {
    const bool coplanar = k < num_coplanar;
    for (int attempt = 0; attempt < 100000; ++attempt) {
      const Eigen::Vector3d mid = random_point();
      Eigen::Vector3d direction;
      if (!coplanar) {
        direction = DrawVector3(normal, rng).normalized();
      } else if (k % 2 == 0) {
        direction = scene.path_direction;  // parallel to the path
      } else {
        // Towards a point of the path (ahead of, beside or behind the cameras): the line meets it.
        const Eigen::Vector3d on_path = scene.path_point + 8.0 * unit(rng) * scene.path_direction;
        direction = (mid - on_path).normalized();
      }
      const double half = 0.5 * length(rng);
      const Segment3D segment{mid - half * direction, mid + half * direction};
      if (Visible(scene, segment.start) && Visible(scene, segment.end)) {
        scene.segments.push_back(segment);
        scene.coplanar.push_back(coplanar);
        break;
      }
    }
  }
  return scene;
}

std::vector<LineObservation> ObserveTrajectorySegment(const TrajectoryScene& scene, const Segment3D& segment,
                                                      double sigma, std::mt19937_64* rng) {
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);
  std::vector<LineObservation> views;
  for (const SimCamera& camera : scene.cameras) {
    LineObservation view;
    view.P = camera.P;
    view.width = camera.width;
    view.height = camera.height;
    for (const Eigen::Vector3d& x : {segment.start, segment.end}) {
      Eigen::Vector2d pixel = (camera.P * x.homogeneous()).hnormalized();
      if (sigma > 0.0) pixel += DrawVector2(noise, *rng);
      view.points.push_back(pixel);
    }
    views.push_back(view);
  }
  return views;
}

double PlaneAngleSpread(const TrajectoryScene& scene, const PluckerLine& line) {
  std::vector<Eigen::Vector3d> normals;
  for (const SimCamera& camera : scene.cameras) {
    const Eigen::Vector3d center = -camera.P.leftCols<3>().inverse() * camera.P.col(3);
    // The plane through the line and the centre has normal c × d − m (the moment about c, negated).
    normals.push_back((center.cross(line.direction()) - line.moment()).normalized());
  }
  double best = 0.0;
  for (size_t i = 0; i < normals.size(); ++i) {
    for (size_t j = i + 1; j < normals.size(); ++j) best = std::max(best, normals[i].cross(normals[j]).norm());
  }
  return std::asin(std::min(1.0, best));
}

}  // namespace plucker
