#include "plucker/evaluation/model_correspondence.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "plucker/evaluation/model_alignment.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/simulation/model_simulation.h"
#include "support/simulated_reference.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;

// The simulated reference without its lines (these tests are about images and points).
Reconstruction Reference() {
  Reconstruction reference = plucker::testing::SimulatedReference();
  reference.lines3D.clear();
  reference.segments2D.clear();
  return reference;
}

// The same model as another tool would number it: IMAGE_IDs in reverse order and shifted (names kept),
// POINT3D_IDs shifted by `point_shift`.
Reconstruction Renumbered(const Reconstruction& model, colmap::point3D_t point_shift) {
  const colmap::image_t last = model.images.rbegin()->first;
  auto new_id = [&](colmap::image_t id) { return static_cast<colmap::image_t>(100 + last - id); };
  Reconstruction out;
  out.cameras = model.cameras;
  for (const auto& [id, image] : model.images) {
    colmap::Image moved = image;
    moved.image_id = new_id(id);
    for (colmap::Point2D& p : moved.points2D) {
      if (p.HasPoint3D()) p.point3D_id += point_shift;
    }
    out.images.emplace(moved.image_id, moved);
  }
  for (const auto& [id, point] : model.points3D) {
    colmap::Point3D moved = point;
    for (colmap::TrackElement& element : moved.track) element.image_id = new_id(element.image_id);
    out.points3D.emplace(id + point_shift, moved);
  }
  return out;
}

TEST(ModelCorrespondenceTest, ImagesArePairedByNameNotById) {
  const Reconstruction reference = Reference();
  const Reconstruction estimate = Renumbered(reference, 0);
  const auto pairs = ImagesByName(reference, estimate);
  ASSERT_EQ(pairs.size(), reference.images.size());
  for (const auto& [ref_id, est_id] : pairs) {
    EXPECT_NE(ref_id, est_id);
    EXPECT_EQ(reference.images.at(ref_id).name, estimate.images.at(est_id).name);
  }
}

TEST(ModelCorrespondenceTest, CameraAlignmentOfARenumberedMovedModelIsExact) {
  const Reconstruction reference = Reference();
  Reconstruction estimate = Renumbered(reference, 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 0.3, -0.2).normalized()).toRotationMatrix();
  const double s = 2.0;
  const Eigen::Vector3d t(1.0, 5.0, -3.0);
  for (auto& [id, image] : estimate.images) {
    const Eigen::Matrix3d Rc = image.cam_from_world.RotationMatrix() * R.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(Rc);
    image.cam_from_world.translation = s * image.cam_from_world.translation - Rc * t;
  }
  const Alignment a = AlignEstimate(reference, estimate, AlignmentMethod::kCameras);
  ASSERT_TRUE(a.applied);
  EXPECT_EQ(a.correspondences, static_cast<int>(reference.images.size()));
  EXPECT_LT(a.rms, 1e-9);
  EXPECT_LT((a.reference_from_estimate.topLeftCorner<3, 3>() - R.transpose() / s).norm(), 1e-12);
}

TEST(ModelCorrespondenceTest, PointIdsOfAnotherNumberingAreNotCompared) {
  const Reconstruction reference = Reference();
  ASSERT_GT(reference.points3D.size(), 20u);
  // Shifted by 5: most ids exist on both sides but name other points.
  const Reconstruction estimate = Renumbered(reference, 5);
  const PointCorrespondences c = PointsById(reference, estimate);
  EXPECT_TRUE(c.ids.empty());
  EXPECT_EQ(c.unrelated, static_cast<int>(reference.points3D.size()) - 5);
  EXPECT_FALSE(AlignEstimate(reference, estimate, AlignmentMethod::kPoints).applied);

  ModelEvaluation evaluation;
  std::string error;
  ASSERT_TRUE(EvaluateModel(reference, estimate, EvaluationOptions{}, &evaluation, &error)) << error;
  EXPECT_EQ(evaluation.point_error.count, 0);
  EXPECT_EQ(evaluation.unrelated_points, c.unrelated);
}

TEST(ModelCorrespondenceTest, SameIdsWithSharedObservationsAreComparedWhateverTheImageIds) {
  const Reconstruction reference = Reference();
  const Reconstruction estimate = Renumbered(reference, 0);
  const PointCorrespondences c = PointsById(reference, estimate);
  EXPECT_EQ(c.ids.size(), reference.points3D.size());
  EXPECT_EQ(c.unrelated, 0);
  const Alignment a = AlignEstimate(reference, estimate, AlignmentMethod::kPoints);
  ASSERT_TRUE(a.applied);
  EXPECT_LT(a.rms, 1e-9);
}

TEST(ModelCorrespondenceTest, NoisyObservationsOfTheSameKeypointsNameTheSamePoints) {
  // The simulator's input observes the reference's keypoints with noise: same ids, same indices.
  simulation::SimulationOptions options;
  options.noise_px = 0.5;
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  const PointCorrespondences c = PointsById(reference, input);
  EXPECT_EQ(c.ids.size(), reference.points3D.size());
  EXPECT_EQ(c.unrelated, 0);
}

TEST(ModelCorrespondenceTest, ANumberingThatAgreesByChanceOnAFewIdsIsStillAnotherNumbering) {
  const Reconstruction reference = Reference();
  Reconstruction estimate = Renumbered(reference, 5);
  // Give three shifted points an observation of the reference point with their id, as two independent
  // numberings can by chance: still fewer than half agree, so no id is compared.
  int planted = 0;
  for (auto& [id, point] : estimate.points3D) {
    const auto ref = reference.points3D.find(id);
    if (ref == reference.points3D.end() || planted == 3) continue;
    colmap::TrackElement element = ref->second.track.front();
    const std::string& name = reference.images.at(element.image_id).name;
    for (const auto& [image_id, image] : estimate.images) {
      if (image.name == name) element.image_id = image_id;
    }
    point.track.push_back(element);
    ++planted;
  }
  ASSERT_EQ(planted, 3);
  const PointCorrespondences c = PointsById(reference, estimate);
  EXPECT_TRUE(c.ids.empty());
  EXPECT_EQ(c.unrelated, static_cast<int>(reference.points3D.size()) - 5);
}

TEST(ModelCorrespondenceTest, PointsWithoutTracksAreTrustedById) {
  const Reconstruction reference = Reference();
  Reconstruction bare = reference;
  for (auto& [id, point] : bare.points3D) point.track.clear();
  const Reconstruction estimate = Renumbered(reference, 5);
  const PointCorrespondences c = PointsById(bare, estimate);
  EXPECT_EQ(c.unrelated, 0);
  EXPECT_EQ(c.ids.size(), reference.points3D.size() - 5);
}

}  // namespace
}  // namespace plucker::evaluation
