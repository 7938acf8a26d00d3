#include "plucker/model/overlong_lines.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace plucker {
namespace model {

namespace {

// The diagonal of the box between the 1st and 99th percentile of `xyz` along each axis.
double RobustDiagonal(const std::vector<Eigen::Vector3d>& xyz) {
  if (xyz.size() < 2) return 0.0;
  double squared = 0.0;
  std::vector<double> axis(xyz.size());
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < xyz.size(); ++i) axis[i] = xyz[i][k];
    std::sort(axis.begin(), axis.end());
    const auto at = [&](double q) { return axis[static_cast<size_t>(q * static_cast<double>(axis.size() - 1))]; };
    const double span = at(0.99) - at(0.01);
    squared += span * span;
  }
  return std::sqrt(squared);
}

}  // namespace

double SceneDiagonal(const colmap::Reconstruction& model) {
  std::vector<Eigen::Vector3d> xyz;
  for (const auto& [id, point] : model.points3D) xyz.push_back(point.xyz);
  if (xyz.size() >= 10) return RobustDiagonal(xyz);
  xyz.clear();
  for (const auto& [id, image] : model.images) xyz.push_back(image.ProjectionCenter());
  return RobustDiagonal(xyz);
}

OverlongLinesReport DropOverlongLines(double max_fraction, colmap::Reconstruction* model) {
  OverlongLinesReport report;
  if (!(max_fraction > 0.0)) return report;
  report.scene_diagonal = SceneDiagonal(*model);
  if (!(report.scene_diagonal > 0.0)) return report;
  const double limit = report.limit = max_fraction * report.scene_diagonal;
  for (auto it = model->lines3D.begin(); it != model->lines3D.end();) {
    if ((it->second.p2 - it->second.p1).norm() <= limit) {
      ++it;
      continue;
    }
    for (const colmap::LineTrackElement& e : it->second.track) {
      const auto segment = model->segments2D.find({e.image_id, e.segment_id});
      if (segment != model->segments2D.end() && segment->second.line3D_id == it->first) {
        segment->second.line3D_id = colmap::kInvalidLine3DId;
        ++report.segments_freed;
      }
    }
    ++report.lines_dropped;
    it = model->lines3D.erase(it);
  }
  return report;
}

}  // namespace model
}  // namespace plucker
