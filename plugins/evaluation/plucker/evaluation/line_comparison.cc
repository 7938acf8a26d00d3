#include "plucker/evaluation/line_comparison.h"

#include <algorithm>
#include <cmath>

#include "plucker/base/math_constants.h"
#include "plucker/metrics/line_metrics.h"

namespace plucker {
namespace evaluation {

LineComparison CompareLines(const colmap::Line3D& reference, const colmap::Line3D& estimate, double scale,
                            const Eigen::Vector3d& shift) {
  const PluckerLine a = TransformLine(reference.line, scale, shift);
  const PluckerLine b = TransformLine(estimate.line, scale, shift);
  LineComparison c;
  c.id = reference.line3D_id;
  c.d_qr = QuasiRiemannianLineDistance(a, b);
  c.d_orth = OrthogonalLineDistance(a, b);
  c.d_euclid = EuclideanLineDistance(a, b);
  c.angle_deg = LineAngle(a, b) * kRadToDeg;
  c.distance = LineDistance(a, b);
  const Eigen::Vector3d r1 = scale * reference.p1 + shift, r2 = scale * reference.p2 + shift;
  const Eigen::Vector3d e1 = scale * estimate.p1 + shift, e2 = scale * estimate.p2 + shift;
  c.endpoint_distance = 0.5 * std::min((r1 - e1).norm() + (r2 - e2).norm(), (r1 - e2).norm() + (r2 - e1).norm());
  return c;
}

Summary Summarize(std::vector<double> values) {
  Summary summary;
  summary.count = static_cast<int>(values.size());
  if (values.empty()) return summary;
  double sum_sq = 0.0;
  for (double v : values) sum_sq += v * v;
  summary.rms = std::sqrt(sum_sq / values.size());
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  summary.median = values[mid];
  if (values.size() % 2 == 0) {
    summary.median = 0.5 * (summary.median + *std::max_element(values.begin(), values.begin() + mid));
  }
  return summary;
}

}  // namespace evaluation
}  // namespace plucker
