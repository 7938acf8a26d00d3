// Residual scales (residual_scale.h) on a simulated model at its true geometry, against the scale the
// noise model predicts (computed here from the Gaussian, independently of the code).
#include "plucker/model/residual_scale.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/observation_filter.h"
#include "support/true_geometry_model.h"

namespace plucker::model {
namespace {

TEST(ResidualScaleTest, IsTheNoiseModelsScaleAndTheFiltersSigma) {
  const colmap::Reconstruction model = testing::TrueGeometryNoisyObservations(0.5);
  const ResidualScales scales = MeasureResidualScales(model);
  ASSERT_GT(scales.points.observations, 1000);
  ASSERT_GT(scales.lines.observations, 300);
  EXPECT_NEAR(scales.points.sigma_px, testing::ExpectedPointScale(0.5), 0.08 * testing::ExpectedPointScale(0.5));
  colmap::Reconstruction filtered = model;
  const ObservationFilterReport filter = FilterObservations({}, &filtered);
  EXPECT_EQ(scales.points.sigma_px, filter.points.sigma_px);
  EXPECT_EQ(scales.lines.sigma_px, filter.lines.sigma_px);
  EXPECT_EQ(RobustResidualScale({}), 0.0);
  EXPECT_DOUBLE_EQ(RobustResidualScale({3.0, 1.0, 2.0}), 1.4826 * 2.0);
}

TEST(ResidualScaleTest, OutliersBarelyMoveIt) {
  colmap::Reconstruction model = testing::TrueGeometryNoisyObservations(0.5);
  const double clean = MeasureResidualScales(model).points.sigma_px;
  // Every fifth point's observations moved 50 px: 20 % outliers move the median to the clean errors'
  // 62.5th percentile, σ √(−2 ln 0.375) = 1.19 × the clean median.
  for (auto& [id, point] : model.points3D) {
    if (id % 5 != 0) continue;
    for (const colmap::TrackElement& e : point.track) {
      model.images.at(e.image_id).points2D[e.point2D_idx].xy += Eigen::Vector2d(50.0, 0.0);
    }
  }
  const double dirty = MeasureResidualScales(model).points.sigma_px;
  EXPECT_GT(dirty, clean);
  EXPECT_LT(dirty, 1.35 * clean);
}

}  // namespace
}  // namespace plucker::model
