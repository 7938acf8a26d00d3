#include "plucker/evaluation/segment_labels.h"
#include "plucker/base/math_constants.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace plucker {
namespace evaluation {

namespace {

colmap::line3D_t Root(std::map<colmap::line3D_t, colmap::line3D_t>* parent, colmap::line3D_t x) {
  while ((*parent)[x] != x) x = (*parent)[x] = (*parent)[(*parent)[x]];
  return x;
}

}  // namespace

SegmentLabels LabelsFromTruth(const std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::line3D_t>& truth,
                              const std::map<colmap::line3D_t, colmap::Line3D>& lines) {
  SegmentLabels labels;
  for (const auto& [key, id] : truth) labels.label[key] = static_cast<int>(id);
  for (const auto& [id, line] : lines) labels.lines[static_cast<int>(id)] = {line.line};
  return labels;
}

SegmentLabels LabelSegmentsOnReference(const colmap::Reconstruction& reference_segments,
                                       const std::map<colmap::line3D_t, colmap::Line3D>& reference_lines,
                                       const colmap::Reconstruction& detected, const LabelingOptions& options) {
  // Merge tracks that share a segment (same image, same endpoints).
  std::map<colmap::line3D_t, colmap::line3D_t> parent;
  std::map<std::tuple<colmap::image_t, double, double, double, double>, colmap::line3D_t> first_owner;
  for (const auto& [key, s] : reference_segments.segments2D) {
    if (!s.HasLine3D()) continue;
    parent.emplace(s.line3D_id, s.line3D_id);
    const auto owner =
        first_owner.emplace(std::make_tuple(key.first, s.p1.x(), s.p1.y(), s.p2.x(), s.p2.y()), s.line3D_id);
    if (!owner.second) {
      const colmap::line3D_t a = Root(&parent, owner.first->second), b = Root(&parent, s.line3D_id);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::map<colmap::line3D_t, int> label_of_root;
  SegmentLabels labels;
  for (const auto& [id, unused] : parent) {
    const colmap::line3D_t root = Root(&parent, id);
    const auto inserted = label_of_root.emplace(root, static_cast<int>(label_of_root.size()));
    const auto line = reference_lines.find(id);
    if (line != reference_lines.end()) labels.lines[inserted.first->second].push_back(line->second.line);
  }

  struct Reference {
    Eigen::Vector2d p1, direction;
    Eigen::Vector3d line;
    double length;
    int label;
  };
  std::map<colmap::image_t, std::vector<Reference>> by_image;
  for (const auto& [key, s] : reference_segments.segments2D) {
    if (!s.HasLine3D()) continue;
    const double length = (s.p2 - s.p1).norm();
    if (!(length > 0.0)) continue;
    Eigen::Vector3d line = s.p1.homogeneous().cross(s.p2.homogeneous());
    line /= line.head<2>().norm();
    const int label = label_of_root.at(Root(&parent, s.line3D_id));
    by_image[key.first].push_back({s.p1, (s.p2 - s.p1) / length, line, length, label});
    labels.annotated_images[label].insert(key.first);
  }
  const double cos_max = std::cos(options.max_angle_deg * kDegToRad);
  for (const auto& [key, s] : detected.segments2D) {
    const auto refs = by_image.find(key.first);
    if (refs == by_image.end()) continue;
    const double length = (s.p2 - s.p1).norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector2d direction = (s.p2 - s.p1) / length;
    double best = options.max_distance_px;
    int best_label = -1;
    for (const Reference& r : refs->second) {
      if (std::abs(direction.dot(r.direction)) < cos_max) continue;
      // The part of the detected segment over the reference segment (along the reference's axis) must
      // be at least half the shorter of the two and lie within the distance at both of its ends.
      const double t1 = (s.p1 - r.p1).dot(r.direction), t2 = (s.p2 - r.p1).dot(r.direction);
      if (t1 == t2) continue;
      const double lo = std::max(std::min(t1, t2), 0.0), hi = std::min(std::max(t1, t2), r.length);
      if (hi - lo < options.min_overlap * std::min(length, r.length)) continue;
      double d = 0.0;
      for (double t : {lo, hi}) {
        const Eigen::Vector2d p = s.p1 + (t - t1) / (t2 - t1) * (s.p2 - s.p1);
        d = std::max(d, std::abs(r.line.dot(p.homogeneous())));
      }
      if (d > options.max_distance_px) continue;
      if (best_label < 0 || d < best || (d == best && r.label < best_label)) {
        best = d;
        best_label = r.label;
      }
    }
    if (best_label >= 0) labels.label[key] = best_label;
  }
  return labels;
}

}  // namespace evaluation
}  // namespace plucker
