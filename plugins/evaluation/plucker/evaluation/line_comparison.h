#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/colmap/scene/line_track.h"

namespace plucker {
namespace evaluation {

// One reference line against one estimated line, measured in an evaluation frame X' = scale·X + shift
// (model_evaluation.h says which): the line metrics of Wu et al. (line_metrics.h) on the infinite
// lines, the angle and distance between them, and how far the segments' endpoints are apart.
struct LineComparison {
  colmap::line3D_t id = 0;  // the reference line's id
  double d_qr = 0.0;
  double d_orth = 0.0;
  double d_euclid = 0.0;
  double angle_deg = 0.0;          // between the infinite lines' directions
  double distance = 0.0;           // between the infinite lines
  double endpoint_distance = 0.0;  // mean over the two endpoints, best pairing
};

LineComparison CompareLines(const colmap::Line3D& reference, const colmap::Line3D& estimate, double scale,
                            const Eigen::Vector3d& shift);

struct Summary {
  int count = 0;
  double rms = 0.0;
  double median = 0.0;
};

// RMS and median of a set of values (count 0 when empty).
Summary Summarize(std::vector<double> values);

}  // namespace evaluation
}  // namespace plucker
