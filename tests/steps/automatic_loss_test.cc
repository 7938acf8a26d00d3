// The automatic loss (`--loss auto`, steps::ResolveLossScales): the plain loss with the cameras held,
// else Cauchy at max(1 px, 2 σ̂) of each kind on a simulated model at its true geometry; and the loss
// specs the CLI and Python share.
#include "plucker/steps/refine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/residual_scale.h"
#include "support/true_geometry_model.h"

namespace plucker::steps {
namespace {

TEST(AutomaticLossTest, PlainWithCamerasHeldCauchyAtTwiceTheScaleOtherwise) {
  const colmap::Reconstruction model = testing::TrueGeometryNoisyObservations(0.5);
  const model::ResidualScales scales = model::MeasureResidualScales(model);
  BundleAdjustmentOptions options;
  options.loss = RobustLoss::kCauchy;
  options.loss_automatic = true;
  options.constant_poses = true;
  options.constant_intrinsics = true;
  LossScaleReport report;
  BundleAdjustmentOptions held = ResolveLossScales(options, model, &report);
  EXPECT_FALSE(report.measured);
  EXPECT_EQ(PointLoss(held).loss, RobustLoss::kNone);
  EXPECT_EQ(LineLoss(held).loss, RobustLoss::kNone);
  EXPECT_FALSE(PointLoss(held).automatic);

  options.constant_poses = false;
  BundleAdjustmentOptions moving = ResolveLossScales(options, model, &report);
  EXPECT_TRUE(report.measured);
  // 2 σ̂ ≈ 1.75 px at 0.5 px noise: above the 1 px floor.
  ASSERT_GT(2.0 * scales.points.sigma_px, 1.0);
  EXPECT_EQ(PointLoss(moving).loss, RobustLoss::kCauchy);
  EXPECT_EQ(PointLoss(moving).scale_px, 2.0 * scales.points.sigma_px);
  EXPECT_EQ(LineLoss(moving).scale_px, std::max(1.0, 2.0 * scales.lines.sigma_px));
  EXPECT_FALSE(PointLoss(moving).automatic);

  // At 0.1 px noise the floor holds.
  const colmap::Reconstruction quiet = testing::TrueGeometryNoisyObservations(0.1);
  BundleAdjustmentOptions floor = ResolveLossScales(options, quiet, &report);
  EXPECT_EQ(PointLoss(floor).scale_px, 1.0);
  EXPECT_EQ(LineLoss(floor).scale_px, 1.0);

  // A kind's own, explicit loss is left as given.
  options.line_loss = ResidualLoss{RobustLoss::kHuber, 3.0, false};
  BundleAdjustmentOptions own = ResolveLossScales(options, model, &report);
  EXPECT_EQ(LineLoss(own).loss, RobustLoss::kHuber);
  EXPECT_EQ(LineLoss(own).scale_px, 3.0);
}

TEST(AutomaticLossTest, SpecsReadBack) {
  for (const std::string spec : {"auto", "none", "huber:2", "cauchy:0.5"}) {
    ResidualLoss loss;
    std::string error;
    ASSERT_TRUE(ParseResidualLoss(spec, &loss, &error)) << error;
    EXPECT_EQ(ResidualLossSpec(loss), spec);
  }
  ResidualLoss loss;
  std::string error;
  EXPECT_FALSE(ParseResidualLoss("auto:2", &loss, &error));
  EXPECT_NE(error.find("auto, none, huber[:PX] or cauchy[:PX]"), std::string::npos);
  EXPECT_FALSE(ParseResidualLoss("cauchy:-1", &loss, &error));
}

}  // namespace
}  // namespace plucker::steps
