#pragma once

// A small synthetic Oxford VGG set (3 views, 4 line tracks, 6 point tracks) written by plucker's own
// WriteVggDataset, for the VGG tests that need no /work/shared data, and for the fuzzers' seeds.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "plucker/sim/synthetic_camera.h"
#include "plucker/vgg/vgg_dataset.h"

namespace plucker::vgg::testing {

inline VggDataset MakeSyntheticVggSet() {
  VggDataset data;
  data.prefix = "toy";
  const Eigen::Vector3d centers[3] = {{6.0, 0.5, 1.0}, {4.5, 4.0, 1.5}, {0.5, 6.0, 0.8}};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 6; ++i) points.emplace_back(0.3 * i - 0.8, 0.5 - 0.2 * i, 0.1 * (i % 3) - 0.1);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments = {{{-1.0, 0.0, 0.0}, {1.0, 0.2, 0.1}},
                                                                       {{0.0, -1.0, 0.5}, {0.1, 1.0, 0.4}},
                                                                       {{0.2, 0.3, -1.0}, {0.1, 0.2, 1.0}},
                                                                       {{-0.8, 0.8, 0.2}, {0.8, -0.6, -0.3}}};
  for (const Eigen::Vector3d& center : centers) {
    VggView view;
    view.P = LookAtCamera(center, Eigen::Vector3d::Zero(), 500.0, 640.0, 480.0);
    for (const auto& [a, b] : segments) {
      const Eigen::Vector2d xa = (view.P * a.homogeneous()).hnormalized();
      const Eigen::Vector2d xb = (view.P * b.homogeneous()).hnormalized();
      view.segments.emplace_back(xa.x(), xa.y(), xb.x(), xb.y());
    }
    for (const Eigen::Vector3d& x : points) view.corners.push_back((view.P * x.homogeneous()).hnormalized());
    data.views.push_back(view);
  }
  for (int r = 0; r < 4; ++r) data.line_tracks.push_back({r, r, r});
  for (int r = 0; r < 6; ++r) data.point_tracks.push_back({r, r, r});
  data.point_tracks[5][1] = -1;  // seen in two views only
  for (const auto& [a, b] : segments) {
    Eigen::Matrix<double, 6, 1> row;
    row << a, b;
    data.reference_lines.push_back(row);
  }
  data.reference_points = points;
  return data;
}

// A fresh directory holding the synthetic set, removed with the object.
class SyntheticVggDirectory {
 public:
  explicit SyntheticVggDirectory(const std::string& name) {
    path_ =
        (std::filesystem::temp_directory_path() / ("plucker_vgg_" + name + "_" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(path_);
    std::string error;
    ok_ = WriteVggDataset(path_, MakeSyntheticVggSet(), &error);
    error_ = error;
  }
  ~SyntheticVggDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  std::string File(const std::string& relative) const { return path_ + "/" + relative; }

 private:
  std::string path_;
  bool ok_ = false;
  std::string error_;
};

}  // namespace plucker::vgg::testing
