#include "plucker/sim/simulated_scene.h"

#include <algorithm>
#include <cmath>

namespace plucker {

namespace {

constexpr double kPi = 3.14159265358979323846;

// "planes" has two walls (faces 0, 1), "box" four sides and a top (faces 0–4).
int NumFaces(const std::string& scene) { return scene == "planes" ? 2 : 5; }

Eigen::Vector3d PointOnFace(const std::string& scene, int face, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (scene == "planes") {
    const double s = 0.1 + 1.8 * u(*rng), z = 0.1 + 1.8 * u(*rng);
    return face == 0 ? Eigen::Vector3d(0.0, s, z) : Eigen::Vector3d(s, 0.0, z);
  }
  // Box [-1,1]×[-1,1]×[0,1.5].
  const double p = -1.0 + 2.0 * u(*rng), q = u(*rng);
  switch (face) {
    case 0: return {-1.0, p, 1.5 * q};
    case 1: return {1.0, p, 1.5 * q};
    case 2: return {p, -1.0, 1.5 * q};
    case 3: return {p, 1.0, 1.5 * q};
    default: return {p, -1.0 + 2.0 * q, 1.5};
  }
}

int RandomFace(const std::string& scene, std::mt19937_64* rng) {
  return std::uniform_int_distribution<int>(0, NumFaces(scene) - 1)(*rng);
}

// A random segment 0.3–1.2 long on one face.
SimulatedSegment FaceSegment(const std::string& scene, std::mt19937_64* rng) {
  const int face = RandomFace(scene, rng);
  for (;;) {
    const Eigen::Vector3d a = PointOnFace(scene, face, rng);
    const Eigen::Vector3d b = PointOnFace(scene, face, rng);
    const double length = (a - b).norm();
    if (length > 0.3 && length < 1.2) return {a, b};
  }
}

constexpr double kVolumeHalfSize = 2.0;

Eigen::Vector3d VolumePoint(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double x = u(*rng), y = u(*rng), z = u(*rng);
  return kVolumeHalfSize * Eigen::Vector3d(x, y, z);
}

// A segment through a random point of the volume in a random direction, 0.8–2 long.
SimulatedSegment VolumeSegment(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d mid = VolumePoint(rng);
  const double dx = n(*rng), dy = n(*rng), dz = n(*rng);
  const Eigen::Vector3d direction = Eigen::Vector3d(dx, dy, dz).normalized();
  const double half_length = kVolumeHalfSize * (0.2 + 0.3 * u(*rng));
  return {mid - half_length * direction, mid + half_length * direction};
}

std::vector<SimulatedView> ArcOrRingViews(const std::string& scene, int views) {
  const Eigen::Vector3d target = scene == "planes" ? Eigen::Vector3d(0.8, 0.8, 1.0) : Eigen::Vector3d(0, 0, 0.75);
  const double radius = scene == "planes" ? 5.0 : 5.5;
  std::vector<SimulatedView> result;
  for (int i = 0; i < views; ++i) {
    const double t = (i + 0.5) / views;
    const double azimuth = scene == "planes" ? (45.0 + (t - 0.5) * 70.0) * kPi / 180.0 : 2.0 * kPi * t;
    const double elevation = (15.0 + 10.0 * std::sin(1.7 * i)) * kPi / 180.0;
    const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                    std::sin(elevation));
    result.push_back({target + radius * direction, target});
  }
  return result;
}

std::vector<SimulatedView> VolumeRingViews(int views, std::mt19937_64* rng) {
  constexpr double kRingRadius = 8.0;
  constexpr double kRingHeight = 1.0;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<SimulatedView> result;
  for (int i = 0; i < views; ++i) {
    const double angle = 2.0 * kPi * i / views;
    const double height = kRingHeight * u(*rng);
    const double tx = u(*rng), ty = u(*rng), tz = u(*rng);
    result.push_back({Eigen::Vector3d(kRingRadius * std::cos(angle), kRingRadius * std::sin(angle), height),
                      0.1 * kVolumeHalfSize * Eigen::Vector3d(tx, ty, tz)});
  }
  return result;
}

// The box's 12 edges: the lines an SfM user expects to see first.
std::vector<SimulatedSegment> BoxEdges() {
  std::vector<SimulatedSegment> edges;
  const double xs[2] = {-1.0, 1.0}, zs[2] = {0.0, 1.5};
  for (double y : xs)
    for (double z : zs) edges.push_back({{-1.0, y, z}, {1.0, y, z}});
  for (double x : xs)
    for (double z : zs) edges.push_back({{x, -1.0, z}, {x, 1.0, z}});
  for (double x : xs)
    for (double y : xs) edges.push_back({{x, y, 0.0}, {x, y, 1.5}});
  return edges;
}

}  // namespace

std::vector<SimulatedTriangle> SimulatedSceneSurface(const std::string& name) {
  std::vector<SimulatedTriangle> triangles;
  // The rectangle o, o + u, o + u + v, o + v.
  auto rectangle = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    triangles.push_back({o, o + u, o + u + v});
    triangles.push_back({o, o + u + v, o + v});
  };
  if (name == "planes") {
    rectangle({0, 0, 0}, {0, 2, 0}, {0, 0, 2});
    rectangle({0, 0, 0}, {2, 0, 0}, {0, 0, 2});
  } else if (name == "box") {
    rectangle({-1, -1, 0}, {0, 2, 0}, {0, 0, 1.5});
    rectangle({1, -1, 0}, {0, 2, 0}, {0, 0, 1.5});
    rectangle({-1, -1, 0}, {2, 0, 0}, {0, 0, 1.5});
    rectangle({-1, 1, 0}, {2, 0, 0}, {0, 0, 1.5});
    rectangle({-1, -1, 1.5}, {2, 0, 0}, {0, 2, 0});
  }
  return triangles;
}

bool IsSimulatedSceneName(const std::string& name) { return name == "planes" || name == "box" || name == "volume"; }

SimulatedScene MakeSimulatedScene(const std::string& name, int views, int points, int segments, std::mt19937_64* rng) {
  SimulatedScene scene;
  const bool volume = name == "volume";
  scene.width = volume ? 640 : 1024;
  scene.height = volume ? 480 : 768;
  scene.focal = volume ? 500.0 : 900.0;
  // The walls and the box stand for detected segments, which are never tiny; the volume scene is for
  // adjustment tests, where foreshortened observations still constrain a line.
  scene.min_segment_px = volume ? 0.0 : 20.0;
  scene.views = volume ? VolumeRingViews(views, rng) : ArcOrRingViews(name, views);
  for (int p = 0; p < points; ++p) {
    scene.points.push_back(volume ? VolumePoint(rng) : PointOnFace(name, RandomFace(name, rng), rng));
  }
  if (name == "box") {
    scene.segments = BoxEdges();
    scene.segments.resize(std::min<size_t>(scene.segments.size(), segments));
  }
  while (static_cast<int>(scene.segments.size()) < segments) {
    scene.segments.push_back(volume ? VolumeSegment(rng) : FaceSegment(name, rng));
  }
  return scene;
}

}  // namespace plucker
