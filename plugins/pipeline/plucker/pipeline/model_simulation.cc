#include "plucker/pipeline/model_simulation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/pipeline/synthetic_camera.h"

namespace plucker {
namespace pipeline {

namespace {

constexpr double kWidth = 1024.0;
constexpr double kHeight = 768.0;
constexpr double kFocal = 900.0;
constexpr double kPi = 3.14159265358979323846;

struct SceneSegment {
  Eigen::Vector3d a, b;
};

// The scene's surfaces: "planes" has two walls (faces 0, 1), "box" four sides and a top (faces 0–4).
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

Eigen::Vector3d SurfacePoint(const std::string& scene, std::mt19937_64* rng) {
  return PointOnFace(scene, RandomFace(scene, rng), rng);
}

// A random segment 0.3–1.2 long on one face.
SceneSegment SurfaceSegment(const std::string& scene, std::mt19937_64* rng) {
  const int face = RandomFace(scene, rng);
  for (;;) {
    const Eigen::Vector3d a = PointOnFace(scene, face, rng);
    const Eigen::Vector3d b = PointOnFace(scene, face, rng);
    const double length = (a - b).norm();
    if (length > 0.3 && length < 1.2) return {a, b};
  }
}

std::vector<SceneSegment> SceneSegments(const SimulationOptions& o, std::mt19937_64* rng) {
  std::vector<SceneSegment> segments;
  if (o.scene == "box") {
    // The 12 edges first (the lines an SfM user expects), then segments on the faces.
    const double xs[2] = {-1.0, 1.0}, zs[2] = {0.0, 1.5};
    for (double y : xs) for (double z : zs) segments.push_back({{-1.0, y, z}, {1.0, y, z}});
    for (double x : xs) for (double z : zs) segments.push_back({{x, -1.0, z}, {x, 1.0, z}});
    for (double x : xs) for (double y : xs) segments.push_back({{x, y, 0.0}, {x, y, 1.5}});
    segments.resize(std::min<size_t>(segments.size(), o.lines));
  }
  while (static_cast<int>(segments.size()) < o.lines) segments.push_back(SurfaceSegment(o.scene, rng));
  return segments;
}

colmap::Camera MakeCamera(colmap::camera_t id, const std::string& model) {
  colmap::Camera camera;
  camera.camera_id = id;
  camera.model_id = colmap::CameraModelNameToId(model);
  camera.width = static_cast<uint64_t>(kWidth);
  camera.height = static_cast<uint64_t>(kHeight);
  const double cx = kWidth / 2, cy = kHeight / 2;
  // The three documented defaults; any other model gets the shared mild-distortion parameters.
  if (model == "PINHOLE") {
    camera.params = {kFocal, kFocal, cx, cy};
  } else if (model == "SIMPLE_RADIAL") {
    camera.params = {kFocal, cx, cy, -0.05};
  } else if (model == "OPENCV") {
    camera.params = {kFocal, kFocal, cx, cy, -0.05, 0.01, 0.001, -0.001};
  } else {
    camera.params = DefaultCameraParams(camera.model_id, kFocal, kWidth, kHeight);
  }
  return camera;
}

bool InImage(const Eigen::Vector2d& x) { return x.x() >= 0 && x.y() >= 0 && x.x() < kWidth && x.y() < kHeight; }

Eigen::Quaterniond SmallRotation(double max_deg, std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(*rng), n(*rng), n(*rng)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(max_deg * kPi / 180.0, axis));
}

}  // namespace

bool SimulateModels(const SimulationOptions& o, colmap::Reconstruction* input, colmap::Reconstruction* reference,
                    std::string* error) {
  if (o.scene != "planes" && o.scene != "box") return *error = "unknown --scene '" + o.scene + "' (planes, box)", false;
  if (o.views < 2 || o.views > 1000) return *error = "--views must be in 2…1000", false;
  if (o.lines < 0 || o.points < 0 || o.lines > 1000000 || o.points > 10000000) return *error = "--lines and --points must be in 0…1e6 / 1e7", false;
  if (!(o.noise_px >= 0.0) || !(o.pose_noise_deg >= 0.0) || !(o.pose_noise_frac >= 0.0) || !(o.point_noise_frac >= 0.0)) {
    return *error = "noise levels must be non-negative numbers", false;
  }
  if (!colmap::CameraModelExists(colmap::CameraModelNameToId(o.camera_model))) {
    return *error = "--camera must name a COLMAP camera model (PINHOLE, SIMPLE_RADIAL, OPENCV, ...), got '" +
                    o.camera_model + "'", false;
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  *reference = colmap::Reconstruction();
  *input = colmap::Reconstruction();

  const Eigen::Vector3d target = o.scene == "planes" ? Eigen::Vector3d(0.8, 0.8, 1.0) : Eigen::Vector3d(0, 0, 0.75);
  for (int i = 0; i < o.views; ++i) {
    const double t = (i + 0.5) / o.views;
    const double azimuth = o.scene == "planes" ? (45.0 + (t - 0.5) * 70.0) * kPi / 180.0 : 2.0 * kPi * t;
    const double elevation = (15.0 + 10.0 * std::sin(1.7 * i)) * kPi / 180.0;
    const double radius = o.scene == "planes" ? 5.0 : 5.5;
    const Eigen::Vector3d center = target + radius * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                                                     std::cos(elevation) * std::sin(azimuth),
                                                                     std::sin(elevation));
    const colmap::camera_t id = static_cast<colmap::camera_t>(i + 1);
    reference->cameras[id] = MakeCamera(id, o.camera_model);
    colmap::Image image;
    image.image_id = id;
    image.camera_id = id;
    char name[32];
    std::snprintf(name, sizeof(name), "sim_%04d.png", i);
    image.name = name;
    image.cam_from_world = LookAtPose(center, target);
    reference->images[id] = image;
  }
  *input = *reference;
  if (o.pose_noise_deg > 0.0 || o.pose_noise_frac > 0.0) {
    for (auto& [id, image] : input->images) {
      const Eigen::Vector3d c = image.ProjectionCenter() + 2.0 * o.pose_noise_frac *
                                Eigen::Vector3d(noise(rng), noise(rng), noise(rng)).normalized();
      const Eigen::Quaterniond q = (SmallRotation(o.pose_noise_deg, &rng) * image.cam_from_world.rotation).normalized();
      image.cam_from_world.rotation = q;
      image.cam_from_world.translation = -(q.toRotationMatrix() * c);
    }
  }

  auto observe = [&](const colmap::Image& image, const Eigen::Vector3d& X, Eigen::Vector2d* x) {
    const Eigen::Vector3d in_cam = image.cam_from_world * X;
    if (!(in_cam.z() > 0.1)) return false;
    *x = reference->cameras.at(image.camera_id).ImgFromCam(in_cam);
    return InImage(*x);
  };

  // Points.
  colmap::point3D_t next_point = 1;
  for (int p = 0; p < o.points; ++p) {
    const Eigen::Vector3d X = SurfacePoint(o.scene, &rng);
    colmap::Point3D ref_point, in_point;
    std::vector<std::pair<colmap::image_t, Eigen::Vector2d>> seen;
    for (const auto& [id, image] : reference->images) {
      Eigen::Vector2d x;
      if (observe(image, X, &x)) seen.push_back({id, x});
    }
    if (seen.size() < 2) continue;
    const colmap::point3D_t pid = next_point++;
    ref_point.point3D_id = in_point.point3D_id = pid;
    ref_point.xyz = X;
    ref_point.error = 0.0;
    in_point.xyz = X + 2.0 * o.point_noise_frac * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) / std::sqrt(3.0);
    for (const auto& [id, x] : seen) {
      const colmap::point2D_t idx = static_cast<colmap::point2D_t>(reference->images[id].points2D.size());
      reference->images[id].points2D.push_back({x, pid});
      input->images[id].points2D.push_back({x + o.noise_px * Eigen::Vector2d(noise(rng), noise(rng)), pid});
      ref_point.track.push_back({id, idx});
    }
    in_point.track = ref_point.track;
    reference->points3D[pid] = ref_point;
    input->points3D[pid] = in_point;
  }

  // Lines.
  colmap::line3D_t next_line = 1;
  std::map<colmap::image_t, colmap::segment_t> next_segment;
  for (const SceneSegment& s : SceneSegments(o, &rng)) {
    std::vector<std::tuple<colmap::image_t, Eigen::Vector2d, Eigen::Vector2d>> seen;
    for (const auto& [id, image] : reference->images) {
      Eigen::Vector2d xa, xb;
      if (observe(image, s.a, &xa) && observe(image, s.b, &xb) && (xa - xb).norm() > 20.0) seen.push_back({id, xa, xb});
    }
    if (seen.size() < 2) continue;
    const colmap::line3D_t lid = next_line++;
    colmap::Line3D line;
    line.line3D_id = lid;
    line.line = PluckerLine::FromPoints(s.a, s.b).Normalized();
    line.p1 = s.a;
    line.p2 = s.b;
    for (const auto& [id, xa, xb] : seen) {
      const colmap::segment_t sid = next_segment[id]++;
      reference->segments2D[{id, sid}] = {id, sid, xa, xb, lid};
      const Eigen::Vector2d na = xa + o.noise_px * Eigen::Vector2d(noise(rng), noise(rng));
      const Eigen::Vector2d nb = xb + o.noise_px * Eigen::Vector2d(noise(rng), noise(rng));
      input->segments2D[{id, sid}] = {id, sid, na, nb, lid};
      line.track.push_back({id, sid});
    }
    reference->lines3D[lid] = line;
  }
  return true;
}

}  // namespace pipeline
}  // namespace plucker
