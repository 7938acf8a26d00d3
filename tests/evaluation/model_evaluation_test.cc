#include "plucker/evaluation/model_evaluation.h"

#include <gtest/gtest.h>

#include "plucker/simulation/model_simulation.h"
#include "support/simulated_reference.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;

using plucker::testing::SimulatedReference;

// The model after X' = s·R·X + c, poses and structure alike (images see the same pixels).
Reconstruction Moved(const Reconstruction& model, double s, const Eigen::Quaterniond& q, const Eigen::Vector3d& c) {
  Reconstruction out = model;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  for (auto& [id, image] : out.images) {
    const Eigen::Matrix3d Rc = image.cam_from_world.RotationMatrix() * R.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(Rc);
    image.cam_from_world.translation = s * image.cam_from_world.translation - Rc * c;
  }
  for (auto& [id, point] : out.points3D) point.xyz = s * R * point.xyz + c;
  for (auto& [id, line] : out.lines3D) {
    line.p1 = s * R * line.p1 + c;
    line.p2 = s * R * line.p2 + c;
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
  return out;
}

TEST(ModelEvaluationTest, IdenticalModelsHaveZeroErrors) {
  const Reconstruction reference = SimulatedReference();
  const ModelEvaluation e = EvaluateModel(reference, reference, EvaluationFrame::kWorld);
  EXPECT_EQ(e.qr.count, static_cast<int>(reference.lines3D.size()));
  EXPECT_EQ(e.point_error.count, static_cast<int>(reference.points3D.size()));
  EXPECT_LT(e.qr.rms, 1e-12);
  EXPECT_LT(e.distance.rms, 1e-12);
  EXPECT_LT(e.point_error.rms, 1e-12);
  EXPECT_LT(e.points_reprojection_px.rms, 1e-9);
  EXPECT_LT(e.lines_reprojection_px.rms, 1e-9);
}

TEST(ModelEvaluationTest, KnownOffsetsAreMeasured) {
  const Reconstruction reference = SimulatedReference();
  Reconstruction estimate = reference;
  const Eigen::Vector3d offset(0.0, 0.0, 0.01);
  auto& line = estimate.lines3D.begin()->second;
  // Move the line along a direction orthogonal to it by 0.01: distance 0.01, angle 0.
  const Eigen::Vector3d normal = line.line.UnitDirection().cross(Eigen::Vector3d(0.3, 0.5, 0.8)).normalized();
  line.p1 += 0.01 * normal;
  line.p2 += 0.01 * normal;
  line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  estimate.points3D.begin()->second.xyz += offset;
  const ModelEvaluation e = EvaluateModel(reference, estimate, EvaluationFrame::kWorld);
  EXPECT_NEAR(e.lines.front().distance, 0.01, 1e-12);
  EXPECT_NEAR(e.lines.front().angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(e.lines.front().endpoint_distance, 0.01, 1e-12);
  EXPECT_NEAR(e.points.front().error, 0.01, 1e-12);
  EXPECT_GT(e.lines.front().d_qr, 0.0);
}

TEST(ModelEvaluationTest, NormalizedFrameIsInvariantToTheWorldFrame) {
  const Reconstruction reference = SimulatedReference();
  Reconstruction estimate = reference;
  for (auto& [id, line] : estimate.lines3D) {
    line.p1 += Eigen::Vector3d(0.01, -0.02, 0.015);
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d c(40.0, -25.0, 12.0);
  const double s = 7.5;
  const ModelEvaluation here = EvaluateModel(reference, estimate, EvaluationFrame::kNormalized);
  const ModelEvaluation moved =
      EvaluateModel(Moved(reference, s, q, c), Moved(estimate, s, q, c), EvaluationFrame::kNormalized);
  const ModelEvaluation world_here = EvaluateModel(reference, estimate, EvaluationFrame::kWorld);
  const ModelEvaluation world_moved =
      EvaluateModel(Moved(reference, s, q, c), Moved(estimate, s, q, c), EvaluationFrame::kWorld);
  // Rotation is not removed by the normalisation, so compare rotation-invariant pieces: d_QR depends
  // on the frame's rotation only through the sphere's symmetry, which rotations preserve.
  EXPECT_NEAR(here.qr.rms, moved.qr.rms, 1e-9 * here.qr.rms);
  EXPECT_NEAR(here.distance.rms, moved.distance.rms, 1e-9);
  EXPECT_NEAR(here.angle_deg.rms, moved.angle_deg.rms, 1e-9);
  // In the world frame the line metrics change with the frame (translation and scale).
  EXPECT_GT(std::abs(world_here.qr.rms - world_moved.qr.rms), 1e-3 * world_here.qr.rms);
  // Reprojection does not depend on the frame at all.
  EXPECT_NEAR(here.lines_reprojection_px.rms, moved.lines_reprojection_px.rms, 1e-6);
}

TEST(ModelEvaluationTest, SummaryStatistics) {
  const Summary s = Summarize({3.0, 4.0, 1.0, 2.0});
  EXPECT_EQ(s.count, 4);
  EXPECT_NEAR(s.rms, std::sqrt(30.0 / 4.0), 1e-15);
  EXPECT_NEAR(s.median, 2.5, 1e-15);
  EXPECT_EQ(Summarize({}).count, 0);
}

TEST(ModelEvaluationTest, InputsThatWouldGiveNaNOrInfAreRefusedNamingTheElement) {
  const Reconstruction reference = SimulatedReference();
  ASSERT_TRUE(CheckEvaluationInputs(reference, reference).ok());
  const colmap::camera_t camera_id = reference.cameras.begin()->first;
  for (double focal : {0.0, 1e300}) {
    Reconstruction estimate = reference;
    estimate.cameras.at(camera_id).params[0] = focal;
    const Status status = CheckEvaluationInputs(reference, estimate);
    ASSERT_FALSE(status.ok()) << focal;
    EXPECT_NE(status.message().find("estimate: camera " + std::to_string(camera_id)), std::string::npos)
        << status.message();
    EXPECT_NE(status.message().find("focal length"), std::string::npos) << status.message();
    // Why: evaluated anyway, the reprojection summaries are not finite.
    const ModelEvaluation e = EvaluateModel(reference, estimate, EvaluationFrame::kWorld);
    EXPECT_FALSE(std::isfinite(e.points_reprojection_px.rms) && std::isfinite(e.lines_reprojection_px.rms)) << focal;
  }
  Reconstruction far = reference;
  far.points3D.begin()->second.xyz.x() = 1e300;
  const Status status = CheckEvaluationInputs(far, reference);
  EXPECT_NE(status.message().find("reference: 3D point " + std::to_string(far.points3D.begin()->first) +
                                  ": a coordinate of magnitude 1e+300 is out of range"),
            std::string::npos)
      << status.message();
}

}  // namespace
}  // namespace plucker::evaluation
