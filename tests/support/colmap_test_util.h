#pragma once

// Shared by the plucker_colmap tests: a small but complete model holding every camera model, and a
// scratch directory per test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {
namespace testing {

// Realistic parameters for each of COLMAP's 11 models on a 640×480 image, distortion included.
inline std::vector<double> ExampleParams(int model_id) {
  switch (model_id) {
    case 0: return {500.25, 320.5, 240.25};
    case 1: return {510.5, 490.25, 321.125, 239.75};
    case 2: return {500.25, 320.5, 240.25, 0.05};
    case 3: return {500.25, 320.5, 240.25, 0.05, -0.01};
    case 4: return {510.5, 490.25, 321.125, 239.75, 0.05, -0.01, 0.001, -0.0005};
    case 5: return {300.5, 301.25, 320.5, 240.25, 0.02, -0.005, 0.001, -0.0002};
    case 6: return {510.5, 490.25, 321.125, 239.75, 0.05, -0.01, 0.001, -0.0005, 0.002, 0.01, -0.002, 0.0005};
    case 7: return {400.5, 401.25, 320.5, 240.25, 0.8};
    case 8: return {300.5, 320.5, 240.25, 0.02};
    case 9: return {300.5, 320.5, 240.25, 0.02, -0.003};
    case 10: return {300.5, 301.25, 320.5, 240.25, 0.02, -0.005, 0.001, -0.0005, 0.0005, -0.0001, 0.001, -0.0007};
    default: return {};
  }
}

// A consistent model: one camera per model id (camera ids 1..11, unordered on purpose), two images per
// camera, points with 2-3 observations, segments and 3D lines with tracks. All doubles are random full
// 53-bit mantissas so that round trips are tested bit-exactly.
inline Reconstruction MakeModelWithEveryCameraModel(unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Reconstruction model;
  for (int model_id = 0; model_id <= 10; ++model_id) {
    Camera camera;
    camera.camera_id = static_cast<camera_t>(100 - 7 * model_id);
    camera.model_id = model_id;
    camera.width = 640;
    camera.height = 480;
    camera.params = ExampleParams(model_id);
    for (double& p : camera.params) p *= 1.0 + 1e-3 * unit(rng);  // full-precision values
    model.cameras[camera.camera_id] = camera;
  }
  image_t next_image_id = 3;
  for (const auto& [camera_id, camera] : model.cameras) {
    for (int k = 0; k < 2; ++k) {
      Image image;
      image.image_id = next_image_id;
      next_image_id += 5;
      image.name = "seq/img_" + std::to_string(image.image_id) + ".jpg";
      image.camera_id = camera_id;
      image.cam_from_world.rotation =
          Eigen::Quaterniond(1.0 + 0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng)).normalized();
      image.cam_from_world.translation = Eigen::Vector3d(unit(rng), unit(rng), 3.0 + unit(rng));
      for (int j = 0; j < 6; ++j) {
        Point2D point;
        point.xy = Eigen::Vector2d(320.0 + 300.0 * unit(rng), 240.0 + 220.0 * unit(rng));
        image.points2D.push_back(point);
      }
      model.images[image.image_id] = image;
    }
  }
  // Points: point p observes keypoint (p % 6) in a few images.
  std::vector<image_t> image_ids;
  for (const auto& [id, image] : model.images) image_ids.push_back(id);
  for (point3D_t p = 0; p < 12; ++p) {
    Point3D point;
    point.point3D_id = 1000 + 13 * p;
    point.xyz = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    point.rgb = {static_cast<uint8_t>(p * 20), static_cast<uint8_t>(255 - p), 7};
    point.error = 0.5 + unit(rng);
    const point2D_t idx = static_cast<point2D_t>(p % 6);
    for (size_t k = p; k < image_ids.size(); k += 5) {
      model.images[image_ids[k]].points2D[idx].point3D_id = point.point3D_id;
      point.track.push_back({image_ids[k], idx});
    }
    if (!point.track.empty()) model.points3D[point.point3D_id] = point;
  }
  // Segments: three per image; segment 0 of every other image in line 1, segment 2 of some in line 2.
  for (const auto& [image_id, image] : model.images) {
    for (segment_t s = 0; s < 3; ++s) {
      LineSegment2D segment;
      segment.image_id = image_id;
      segment.segment_id = 10 * s + 1;
      segment.p1 = Eigen::Vector2d(320.0 + 300.0 * unit(rng), 240.0 + 220.0 * unit(rng));
      segment.p2 = Eigen::Vector2d(320.0 + 300.0 * unit(rng), 240.0 + 220.0 * unit(rng));
      model.segments2D[{image_id, segment.segment_id}] = segment;
    }
  }
  for (line3D_t l = 0; l < 3; ++l) {
    Line3D line;
    line.line3D_id = 5 + 2 * l;
    line.p1 = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    line.p2 = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    line.error = 0.25 + 0.1 * unit(rng);
    for (size_t k = l; k < image_ids.size(); k += 3) {
      const segment_t segment_id = static_cast<segment_t>(10 * (l % 3) + 1);
      model.segments2D[{image_ids[k], segment_id}].line3D_id = line.line3D_id;
      line.track.push_back({image_ids[k], segment_id});
    }
    model.lines3D[line.line3D_id] = line;
  }
  return model;
}

// A fresh empty directory, removed when the object goes out of scope.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "plucker_colmap_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                       std::to_string(::getpid());
    for (char& c : name) c = c == '/' ? '_' : c;  // parameterised tests have '/' in their names
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string path() const { return path_.string(); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

inline void WriteFile(const std::string& path, const std::string& contents) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream << contents;
}

}  // namespace testing
}  // namespace colmap
}  // namespace plucker
