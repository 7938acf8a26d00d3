#include "plucker/evaluation/camera_comparison.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "support/simulated_reference.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;

constexpr double kPi = 3.14159265358979323846;

// Poses of `model` in a world moved by X' = s·R·X + t.
Reconstruction MovedPoses(const Reconstruction& model, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Reconstruction out = model;
  for (auto& [id, image] : out.images) {
    const Eigen::Matrix3d Rc = image.cam_from_world.RotationMatrix() * R.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(Rc);
    image.cam_from_world.translation = s * image.cam_from_world.translation - Rc * t;
  }
  return out;
}

// Turns image `image`'s camera by `angle` about its own axis `axis`, and moves its centre by `shift`
// (moved-world units), keeping everything else.
void Perturb(Reconstruction* model, colmap::image_t image, double angle, const Eigen::Vector3d& axis,
             const Eigen::Vector3d& shift) {
  colmap::Image& im = model->images.at(image);
  const Eigen::Vector3d center = im.ProjectionCenter() + shift;
  const Eigen::Matrix3d Rc =
      Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * im.cam_from_world.RotationMatrix();
  im.cam_from_world.rotation = Eigen::Quaterniond(Rc);
  im.cam_from_world.translation = -Rc * center;
}

Eigen::Matrix4d Similarity(double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = s * R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

TEST(CameraComparisonTest, FindsAKnownPerturbationThroughAKnownSimilarity) {
  Reconstruction reference = plucker::testing::SimulatedReference();
  reference.points3D.clear();  // cameras and poses are all a reference needs
  reference.lines3D.clear();
  ASSERT_GE(reference.images.size(), 3u);
  const double s = 2.5;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(-3.0, 1.0, 8.0);
  Reconstruction estimate = MovedPoses(reference, s, R, t);
  const colmap::image_t bad = std::next(estimate.images.begin())->first;
  const double angle = 2.0 * kPi / 180.0;
  const Eigen::Vector3d shift(0.3, -0.4, 1.2);  // |shift| = 1.3 in the moved world, 1.3 / s in the reference
  Perturb(&estimate, bad, angle, Eigen::Vector3d(0.3, 1.0, -0.2), shift);

  // The exact inverse of the move: X = (1/s)·Rᵀ·(X' − t).
  const Eigen::Matrix4d back = Similarity(1.0 / s, R.transpose(), -R.transpose() * t / s);
  const CameraEvaluation e = CompareCameras(reference, estimate, back);
  ASSERT_EQ(e.images.size(), reference.images.size());
  for (const CameraComparison& c : e.images) {
    EXPECT_EQ(c.name, reference.images.at(c.reference_id).name);
    if (c.estimate_id == bad) {
      EXPECT_NEAR(c.center_error, 1.3 / s, 1e-12);
      EXPECT_NEAR(c.rotation_deg, 2.0, 1e-10);
    } else {
      EXPECT_LT(c.center_error, 1e-12);
      EXPECT_LT(c.rotation_deg, 1e-6);
    }
  }
  EXPECT_NEAR(e.max_center, 1.3 / s, 1e-12);
  EXPECT_NEAR(e.max_rotation_deg, 2.0, 1e-10);
  const double n = static_cast<double>(reference.images.size());
  EXPECT_NEAR(e.center.rms, 1.3 / s / std::sqrt(n), 1e-12);
  EXPECT_NEAR(e.rotation_deg.rms, 2.0 / std::sqrt(n), 1e-10);
  EXPECT_EQ(e.center.count, static_cast<int>(n));

  // In a frame scaled by 10 (the normalised frame of model_evaluation.h), centre errors scale, angles do not.
  const CameraEvaluation scaled = CompareCameras(reference, estimate, back, 10.0);
  EXPECT_NEAR(scaled.max_center, 13.0 / s, 1e-11);
  EXPECT_NEAR(scaled.max_rotation_deg, 2.0, 1e-10);
}

TEST(CameraComparisonTest, PairsImagesByNameNotById) {
  const Reconstruction reference = plucker::testing::SimulatedReference();
  // The same cameras, numbered the other way round; one image the reference does not have.
  Reconstruction estimate;
  estimate.cameras = reference.cameras;
  colmap::image_t next = 1000;
  for (auto it = reference.images.rbegin(); it != reference.images.rend(); ++it) {
    colmap::Image image = it->second;
    image.image_id = next;
    estimate.images[next--] = image;
  }
  colmap::Image extra = reference.images.begin()->second;
  extra.image_id = 5000;
  extra.name = "not_in_reference.png";
  extra.cam_from_world.translation += Eigen::Vector3d(100, 0, 0);
  estimate.images[extra.image_id] = extra;

  const CameraEvaluation e = CompareCameras(reference, estimate, Eigen::Matrix4d::Identity());
  ASSERT_EQ(e.images.size(), reference.images.size());
  EXPECT_LT(e.max_center, 1e-12);
  EXPECT_LT(e.max_rotation_deg, 1e-6);
  for (const CameraComparison& c : e.images) EXPECT_NE(c.reference_id, c.estimate_id);
}

TEST(CameraComparisonTest, NothingInCommonGivesAnEmptyComparison) {
  const Reconstruction reference = plucker::testing::SimulatedReference();
  Reconstruction estimate = reference;
  for (auto& [id, image] : estimate.images) image.name = "other_" + image.name;
  const CameraEvaluation e = CompareCameras(reference, estimate, Eigen::Matrix4d::Identity());
  EXPECT_TRUE(e.images.empty());
  EXPECT_EQ(e.center.count, 0);
  EXPECT_EQ(e.max_center, 0.0);
}

}  // namespace
}  // namespace plucker::evaluation
