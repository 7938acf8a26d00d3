#include "plucker/matching/model_accuracy.h"

#include <algorithm>

#include "plucker/base/upper_median.h"

namespace plucker {
namespace matching {

ModelAccuracy MeasureModelAccuracy(const std::vector<MatchingView>& views, const LineMatchingOptions& options) {
  ModelAccuracy accuracy;
  std::vector<double> errors;
  for (const MatchingView& view : views) {
    if (view.point_error_px >= 0.0) errors.push_back(view.point_error_px);
  }
  if (errors.empty()) return accuracy;
  accuracy.point_error_px = UpperMedian(std::move(errors));
  if (options.adapt_to_model_accuracy && options.reference_point_error_px > 0.0)
    accuracy.gate_scale = std::max(1.0, accuracy.point_error_px / options.reference_point_error_px);
  return accuracy;
}

LineMatchingOptions ScaleGates(const LineMatchingOptions& options, double scale) {
  LineMatchingOptions scaled = options;
  scaled.support_distance_px *= scale;
  scaled.max_track_reprojection_px *= scale;
  scaled.purity_outlier_px *= scale;
  scaled.purity_far_outlier_px *= scale;
  scaled.purity_separation_px *= scale;
  return scaled;
}

}  // namespace matching
}  // namespace plucker
