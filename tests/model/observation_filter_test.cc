// Filtering between passes (observation_filter.h) on a simulated model at its true geometry: the scale
// it measures is the one the noise model predicts (computed here from the Gaussian, independently of
// the code), the observations moved far off are taken out, and almost no clean one is.
#include "plucker/model/observation_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "plucker/colmap/scene/reconstruction.h"
#include "support/true_geometry_model.h"

namespace plucker::model {
namespace {

constexpr double kNoisePx = 0.5;

// 1.4826 × the median of the larger of two independent half-normal distances ((2Φ(x/σ) − 1)² = 1/2,
// solved by bisection); the points' is testing::ExpectedPointScale.
double ExpectedSegmentScale(double sigma) {
  double lo = 0.0, hi = 5.0;
  for (int k = 0; k < 100; ++k) {
    const double x = 0.5 * (lo + hi);
    (std::pow(std::erf(x / std::sqrt(2.0)), 2) < 0.5 ? lo : hi) = x;
  }
  return 1.4826 * sigma * lo;
}

TEST(ObservationFilterTest, ScaleIsTheNoiseModelsAndCleanObservationsStay) {
  colmap::Reconstruction model = testing::TrueGeometryNoisyObservations(kNoisePx);
  const colmap::Reconstruction before = model;
  const ObservationFilterReport report = FilterObservations({}, &model);
  ASSERT_GT(report.points.observations, 1000);
  ASSERT_GT(report.lines.observations, 300);
  EXPECT_NEAR(report.points.sigma_px, testing::ExpectedPointScale(kNoisePx),
              0.08 * testing::ExpectedPointScale(kNoisePx));
  EXPECT_NEAR(report.lines.sigma_px, ExpectedSegmentScale(kNoisePx), 0.1 * ExpectedSegmentScale(kNoisePx));
  EXPECT_DOUBLE_EQ(report.points.threshold_px, std::max(1.0, 3.0 * report.points.sigma_px));
  // At 3 × the scale (≈ 5 σ) a clean observation is out with a probability below 1e-5.
  EXPECT_EQ(report.points.observations_removed, 0);
  EXPECT_EQ(report.lines.observations_removed, 0);
  EXPECT_EQ(model, before);
}

TEST(ObservationFilterTest, FarObservationsLeaveAndShortTracksGo) {
  colmap::Reconstruction model = testing::TrueGeometryNoisyObservations(kNoisePx);
  // Every 20th point's first observation and every 10th line's first segment moved 15 px (a segment
  // across itself).
  std::set<std::pair<colmap::image_t, colmap::point2D_t>> moved_points;
  for (auto& [id, point] : model.points3D) {
    if (id % 20 != 0) continue;
    const colmap::TrackElement e = point.track.front();
    model.images.at(e.image_id).points2D[e.point2D_idx].xy += Eigen::Vector2d(15.0, 0.0);
    moved_points.insert({e.image_id, e.point2D_idx});
  }
  int moved_segments = 0;
  for (auto& [id, line] : model.lines3D) {
    if (id % 10 != 0) continue;
    colmap::LineSegment2D& s = model.segments2D.at({line.track.front().image_id, line.track.front().segment_id});
    const Eigen::Vector2d along = (s.p2 - s.p1).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());  // across the segment: the distance it changes
    s.p1 += 15.0 * across;
    s.p2 += 15.0 * across;
    ++moved_segments;
  }
  // A point seen twice, one of them moved: the track falls below two images and the point goes.
  const size_t points_before = model.points3D.size();
  const ObservationFilterReport report = FilterObservations({}, &model);
  EXPECT_EQ(report.points.observations_removed, static_cast<int>(moved_points.size()));
  EXPECT_EQ(report.lines.observations_removed, moved_segments);
  EXPECT_EQ(points_before - model.points3D.size(), static_cast<size_t>(report.points.tracks_removed));
  for (const auto& [image_id, idx] : moved_points) {
    EXPECT_FALSE(model.images.at(image_id).points2D[idx].HasPoint3D()) << image_id << " " << idx;
  }
  // The model still holds together: every track refers back, nothing dangles.
  const Status valid = colmap::ValidateReconstruction(model);
  EXPECT_TRUE(valid.ok()) << valid.message();
}

}  // namespace
}  // namespace plucker::model
