// The pipeline's refinement policy (refinement_policy.h): when NoOpRefinementReason says a refinement
// would move nothing, a solve indeed moves nothing; and what makes it say otherwise.
#include "plucker/steps/refinement_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_point_triangulation.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::steps {
namespace {

using colmap::Reconstruction;

// What `plucker run` relies on to skip refinement: after trifocal points and ml lines, a solve with poses
// and intrinsics fixed moves nothing (within its own tolerance).
TEST(RefinementPolicyTest, RefinementAfterOptimalTriangulationIsANoOp) {
  simulation::SimulationOptions options;
  options.views = 10;
  options.lines = 40;
  options.points = 200;
  options.noise_px = 0.8;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  model::TriangulateModelPoints(FindPointTriangulator("trifocal"), &input);
  model::TriangulateModelLines(FindLineTriangulatorWithCeres("ml"), &input);
  BundleAdjustmentOptions ba;
  ba.constant_poses = true;
  ba.constant_intrinsics = true;
  ba.function_tolerance = 1e-12;
  ba.gradient_tolerance = 1e-14;
  ba.parameter_tolerance = 1e-12;
  EXPECT_FALSE(NoOpRefinementReason(ba, input, true, true).empty());
  // Not a no-op: free poses, a robust loss, points from another method, lines from OPTa.
  BundleAdjustmentOptions free_poses = ba;
  free_poses.constant_poses = false;
  EXPECT_TRUE(NoOpRefinementReason(free_poses, input, true, true).empty());
  BundleAdjustmentOptions robust = ba;
  robust.loss = RobustLoss::kHuber;
  EXPECT_TRUE(NoOpRefinementReason(robust, input, true, true).empty());
  EXPECT_TRUE(NoOpRefinementReason(ba, input, false, true).empty());
  EXPECT_TRUE(NoOpRefinementReason(ba, input, true, false).empty());

  Reconstruction refined = input;
  const BundleAdjustmentSummary summary = AdjustBundle(ba, &refined);
  ASSERT_TRUE(summary.ok) << summary.message;
  EXPECT_LE(summary.initial_cost - summary.final_cost, 1e-9 * summary.initial_cost) << summary.Report();
  double max_shift = 0.0;
  for (const auto& [id, point] : input.points3D)
    max_shift = std::max(max_shift, (point.xyz - refined.points3D.at(id).xyz).norm());
  EXPECT_LT(max_shift, 1e-6);
  double max_line = 0.0;
  for (const auto& [id, line] : input.lines3D) {
    max_line = std::max(max_line, QuasiRiemannianLineDistance(line.line, refined.lines3D.at(id).line));
  }
  EXPECT_LT(max_line, 1e-6);

  // Distorted cameras: trifocal's minimum is in the pinhole image, the point residual is not: no skip.
  options.camera_model = "SIMPLE_RADIAL";
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  EXPECT_TRUE(NoOpRefinementReason(ba, input, true, true).empty());
  input.points3D.clear();
  EXPECT_FALSE(NoOpRefinementReason(ba, input, true, true).empty());  // lines alone are measured in the pinhole image
}

}  // namespace
}  // namespace plucker::steps
