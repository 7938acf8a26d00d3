#include "plucker/evaluation/model_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "plucker/simulation/model_simulation.h"
#include "support/simulated_reference.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;

using plucker::testing::SimulatedReference;

// The model in a world moved by X' = s·R·X + t: poses and structure alike.
Reconstruction Moved(const Reconstruction& model, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Reconstruction out = model;
  for (auto& [id, image] : out.images) {
    const Eigen::Matrix3d Rc = image.cam_from_world.RotationMatrix() * R.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(Rc);
    image.cam_from_world.translation = s * image.cam_from_world.translation - Rc * t;
  }
  for (auto& [id, point] : out.points3D) point.xyz = s * R * point.xyz + t;
  for (auto& [id, line] : out.lines3D) {
    line.p1 = s * R * line.p1 + t;
    line.p2 = s * R * line.p2 + t;
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
  return out;
}

TEST(ModelAlignmentTest, CamerasAndPointsBothUndoAKnownSimilarity) {
  const Reconstruction reference = SimulatedReference();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.2, 1, -0.4).normalized()).toRotationMatrix();
  const double s = 3.5;
  const Eigen::Vector3d t(4.0, -2.0, 11.0);
  const Reconstruction estimate = Moved(reference, s, R, t);
  for (AlignmentMethod method : {AlignmentMethod::kCameras, AlignmentMethod::kPoints}) {
    const Alignment a = AlignEstimate(reference, estimate, method);
    ASSERT_TRUE(a.applied) << AlignmentMethodName(method);
    EXPECT_LT(a.rms, 1e-9);
    // The inverse of the move: X = (1/s)·Rᵀ·(X' − t).
    const Eigen::Matrix3d sR = a.reference_from_estimate.topLeftCorner<3, 3>();
    EXPECT_LT((sR - R.transpose() / s).norm(), 1e-12);
    EXPECT_LT((a.reference_from_estimate.topRightCorner<3, 1>() + R.transpose() * t / s).norm(), 1e-10);
    const Reconstruction back = TransformedStructure(estimate, a.reference_from_estimate);
    for (const auto& [id, line] : back.lines3D) {
      EXPECT_LT((line.p1 - reference.lines3D.at(id).p1).norm(), 1e-10);
      EXPECT_LT(std::abs(std::abs(line.line.coords().dot(reference.lines3D.at(id).line.coords())) - 1.0), 1e-12);
    }
  }
  EXPECT_EQ(AlignEstimate(reference, estimate, AlignmentMethod::kCameras).correspondences,
            static_cast<int>(reference.images.size()));
  EXPECT_EQ(AlignEstimate(reference, estimate, AlignmentMethod::kPoints).correspondences,
            static_cast<int>(reference.points3D.size()));
}

TEST(ModelAlignmentTest, NoneAndTooFewCorrespondencesLeaveTheEstimateAlone) {
  const Reconstruction reference = SimulatedReference();
  EXPECT_FALSE(AlignEstimate(reference, reference, AlignmentMethod::kNone).applied);
  Reconstruction no_points = reference;
  no_points.points3D.clear();
  const Alignment a = AlignEstimate(reference, no_points, AlignmentMethod::kPoints);
  EXPECT_FALSE(a.applied);
  EXPECT_TRUE(a.reference_from_estimate.isIdentity());
  AlignmentMethod m;
  EXPECT_TRUE(ParseAlignmentMethod("points", &m));
  EXPECT_EQ(m, AlignmentMethod::kPoints);
  EXPECT_FALSE(ParseAlignmentMethod("umeyama", &m));
}

}  // namespace
}  // namespace plucker::evaluation
