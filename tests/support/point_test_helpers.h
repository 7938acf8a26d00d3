#pragma once

// Synthetic point tracks and a minimal reader of the VGG multiview data, for the point tests and
// benchmarks only (the full importer lives elsewhere; the core does no I/O).

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plucker/sim/random_draws.h"
#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {
namespace testing {

struct SyntheticTrack {
  std::vector<PointObservation> views;
  Eigen::Vector3d point;
};

// A camera at distance 4–8 from the origin looking at it (f = 600 px, 1000×1000 images, like the
// paper's §7.1), with a little skew, then an arbitrary sign and scale: plucker takes general P.
inline Matrix34d RandomCamera(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Vector3d center;
  do {
    center = DrawVector3(uniform, rng);  // random_draws.h: the same draws with any compiler
  } while (center.norm() < 0.2 || center.norm() > 1.0);
  center = center.normalized() * (6.0 + 2.0 * uniform(rng));
  const Eigen::Vector3d forward = -center.normalized();
  Eigen::Vector3d up = DrawVector3(uniform, rng);
  const Eigen::Vector3d right = forward.cross(up).normalized();
  up = forward.cross(right);
  Eigen::Matrix3d r;
  r.row(0) = right;
  r.row(1) = up;
  r.row(2) = forward;
  Eigen::Matrix3d k;
  k << 600.0, 2.0 * uniform(rng), 500.0, 0.0, 600.0 * (1.0 + 0.05 * uniform(rng)), 500.0, 0.0, 0.0, 1.0;
  Matrix34d p;
  p << k * r, -k * r * center;
  const double scale = std::exp(2.0 * uniform(rng)) * (uniform(rng) < 0.0 ? -1.0 : 1.0);
  return scale * p;
}

// M views of a random point in [−1, 1]³ with Gaussian pixel noise of deviation sigma.
inline SyntheticTrack RandomPointTrack(std::mt19937& rng, int m, double sigma) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  SyntheticTrack track;
  track.point = DrawVector3(uniform, rng);
  for (int k = 0; k < m; ++k) {
    PointObservation view;
    view.P = RandomCamera(rng);
    view.width = 1000.0;
    view.height = 1000.0;
    view.point = (view.P * track.point.homogeneous()).hnormalized() + sigma * DrawVector2(noise, rng);
    view.image_id = k;
    track.views.push_back(view);
  }
  return track;
}

struct VggSet {
  std::vector<Matrix34d> cameras;
  std::vector<std::vector<Eigen::Vector2d>> corners;  // per view
  std::vector<std::vector<int>> tracks;               // per 3D point: corner id per view or −1
  std::vector<Eigen::Vector3d> reference;             // p3d, one per track
  double width = 0.0, height = 0.0;
  double depth_sign = 1.0;  // set by the caller, e.g. from VggDepthSign
  bool ok = false;
};

inline std::string ViewSuffix(int v) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%03d", v);
  return buffer;
}

// dir: e.g. ".../vgg/model_house", name: "house". Views are read until a P file is missing.
inline VggSet ReadVgg(const std::string& dir, const std::string& name, double width, double height) {
  VggSet set;
  set.width = width;
  set.height = height;
  for (int v = 0;; ++v) {
    std::ifstream pf(dir + "/3D/" + name + "." + ViewSuffix(v) + ".P");
    if (!pf) break;
    Matrix34d p;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) pf >> p(i, j);
    set.cameras.push_back(p);
    std::ifstream cf(dir + "/2D/" + name + "." + ViewSuffix(v) + ".corners");
    std::vector<Eigen::Vector2d> corners;
    double x, y;
    while (cf >> x >> y) corners.emplace_back(x, y);
    set.corners.push_back(corners);
  }
  std::ifstream tf(dir + "/2D/" + name + ".nview-corners");
  std::string line;
  while (std::getline(tf, line)) {
    std::istringstream in(line);
    std::vector<int> track;
    std::string token;
    while (in >> token) track.push_back(token == "*" ? -1 : std::stoi(token));
    if (!track.empty()) set.tracks.push_back(track);
  }
  std::ifstream rf(dir + "/3D/" + name + ".p3d");
  double x, y, z;
  while (rf >> x >> y >> z) set.reference.emplace_back(x, y, z);
  set.ok = !set.cameras.empty() && !set.tracks.empty() && set.reference.size() == set.tracks.size();
  return set;
}

// The cheirality convention of the set (see PointObservation::depth_sign): the sign that puts most
// reference points in front of the cameras that see them (VGG's cameras have mirrored image axes: −1).
inline double VggDepthSign(const VggSet& set) {
  long positive = 0, negative = 0;
  for (size_t t = 0; t < set.tracks.size(); ++t) {
    for (size_t v = 0; v < set.tracks[t].size() && v < set.cameras.size(); ++v) {
      if (set.tracks[t][v] < 0) continue;
      const double depth =
          set.cameras[v].leftCols<3>().determinant() * (set.cameras[v] * set.reference[t].homogeneous())(2);
      (depth > 0.0 ? positive : negative) += 1;
    }
  }
  return positive >= negative ? 1.0 : -1.0;
}

inline std::vector<PointObservation> VggTrackViews(const VggSet& set, size_t track) {
  std::vector<PointObservation> views;
  for (size_t v = 0; v < set.tracks[track].size() && v < set.cameras.size(); ++v) {
    const int corner = set.tracks[track][v];
    if (corner < 0) continue;
    PointObservation view;
    view.P = set.cameras[v];
    view.width = set.width;
    view.height = set.height;
    view.point = set.corners[v].at(corner);
    view.image_id = static_cast<int>(v);
    view.depth_sign = set.depth_sign;
    views.push_back(view);
  }
  return views;
}

}  // namespace testing
}  // namespace plucker
