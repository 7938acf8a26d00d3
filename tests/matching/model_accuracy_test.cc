#include "plucker/matching/model_accuracy.h"

#include <gtest/gtest.h>

namespace plucker::matching {
namespace {

std::vector<MatchingView> ViewsWithErrors(const std::vector<double>& errors) {
  std::vector<MatchingView> views(errors.size());
  for (size_t k = 0; k < errors.size(); ++k) views[k].point_error_px = errors[k];
  return views;
}

TEST(ModelAccuracyTest, ScaleIsTheMedianErrorOverTheReferenceNeverBelowOne) {
  LineMatchingOptions options;
  options.reference_point_error_px = 0.5;
  // Median of {0.4, 1.5, 1.0, 2.0, 0.9} (an image without points does not count) is 1.0: scale 2.
  ModelAccuracy a = MeasureModelAccuracy(ViewsWithErrors({0.4, 1.5, -1.0, 1.0, 2.0, 0.9}), options);
  EXPECT_DOUBLE_EQ(a.point_error_px, 1.0);
  EXPECT_DOUBLE_EQ(a.gate_scale, 2.0);
  // Cameras better than the reference do not narrow the gates.
  a = MeasureModelAccuracy(ViewsWithErrors({0.1, 0.2, 0.3}), options);
  EXPECT_DOUBLE_EQ(a.point_error_px, 0.2);
  EXPECT_DOUBLE_EQ(a.gate_scale, 1.0);
  // No points anywhere, or the rule off: scale 1.
  EXPECT_DOUBLE_EQ(MeasureModelAccuracy(ViewsWithErrors({-1.0, -1.0}), options).gate_scale, 1.0);
  EXPECT_DOUBLE_EQ(MeasureModelAccuracy(ViewsWithErrors({-1.0}), options).point_error_px, -1.0);
  options.adapt_to_model_accuracy = false;
  EXPECT_DOUBLE_EQ(MeasureModelAccuracy(ViewsWithErrors({3.0}), options).gate_scale, 1.0);
}

TEST(ModelAccuracyTest, OnlyTheGatesBetweenALineAndASegmentScale) {
  const LineMatchingOptions options;
  const LineMatchingOptions scaled = ScaleGates(options, 2.5);
  EXPECT_DOUBLE_EQ(scaled.support_distance_px, 2.5 * options.support_distance_px);
  EXPECT_DOUBLE_EQ(scaled.max_track_reprojection_px, 2.5 * options.max_track_reprojection_px);
  EXPECT_DOUBLE_EQ(scaled.purity_outlier_px, 2.5 * options.purity_outlier_px);
  EXPECT_DOUBLE_EQ(scaled.purity_separation_px, 2.5 * options.purity_separation_px);
  // One image's own segments: the detector's noise, not the cameras'.
  EXPECT_DOUBLE_EQ(scaled.collinear_distance_px, options.collinear_distance_px);
  EXPECT_DOUBLE_EQ(scaled.min_segment_length_px, options.min_segment_length_px);
}

}  // namespace
}  // namespace plucker::matching
