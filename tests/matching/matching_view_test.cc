#include "plucker/matching/matching_view.h"

#include <gtest/gtest.h>

#include "plucker/model/model_views.h"
#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SimulateDetections;

TEST(MatchingViewTest, SegmentsAreInThePinholeImageWithPlanesThroughTheirLine) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 4, 20, "OPENCV"), CleanDetections());
  std::vector<MatchingView> views;
  std::string error;
  ASSERT_TRUE(BuildMatchingViews(sim.model, nullptr, LineMatchingOptions(), &views, &error)) << error;
  ASSERT_EQ(views.size(), 4u);
  for (const MatchingView& view : views) {
    const colmap::Image& image = sim.model.images.at(view.image_id);
    const colmap::Camera& camera = sim.model.cameras.at(image.camera_id);
    EXPECT_TRUE(view.center.isApprox(image.ProjectionCenter()));
    for (const MatchingSegment& s : view.segments) {
      const colmap::LineSegment2D& raw = sim.model.segments2D.at({view.image_id, s.segment_id});
      // The pinhole image: K times the undistorted normalised point.
      EXPECT_LT((s.x1 - (camera.CalibrationMatrix() * camera.CamFromImg(raw.p1)).hnormalized()).norm(), 1e-9);
      // The back-projected plane holds the camera centre and the true 3D segment.
      const colmap::Line3D& line = sim.lines.at(sim.truth.at({view.image_id, s.segment_id}));
      for (const Eigen::Vector3d& X : {view.center, line.p1, line.p2})
        EXPECT_LT(std::abs(s.plane.dot(X.homogeneous())), 1e-9);
      // Rays are depth-scaled: centre + depth·ray reaches the point at that depth.
      const Eigen::Vector3d X = view.center + 3.0 * s.ray1;
      EXPECT_NEAR(view.Depth(X), 3.0, 1e-12);
      EXPECT_LT((view.Project(X) - s.x1).norm(), 1e-9);
      EXPECT_GE(s.length, LineMatchingOptions().min_segment_length_px);
    }
  }
}

TEST(MatchingViewTest, FundamentalMatrixMapsPointsToTheirEpipolarLines) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("box", 5, 5), CleanDetections());
  std::vector<MatchingView> views;
  std::string error;
  ASSERT_TRUE(BuildMatchingViews(sim.model, nullptr, LineMatchingOptions(), &views, &error));
  for (const auto& [id, point] : sim.model.points3D) {
    for (size_t v = 0; v + 1 < views.size(); ++v) {
      const MatchingView& a = views[v];
      const MatchingView& b = views[v + 1];
      if (a.Depth(point.xyz) <= 0 || b.Depth(point.xyz) <= 0) continue;
      Eigen::Vector3d l = FundamentalMatrix(a, b) * a.Project(point.xyz).homogeneous();
      l /= l.head<2>().norm();
      EXPECT_LT(std::abs(l.dot(b.Project(point.xyz).homogeneous())), 1e-8);
    }
  }
}

// Exact points fit their cameras to rounding; every observation moved by (0.6, 0.8) px — 1 px — makes
// each image's median point error 1 px (PINHOLE: the pinhole image is the image).
TEST(MatchingViewTest, PointErrorIsTheMedianReprojectionErrorOfTheImagesPoints) {
  simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 4, 10), CleanDetections());
  ASSERT_GT(sim.model.points3D.size(), 100u);
  for (const MatchingView& view : testing::Views(sim.model)) EXPECT_NEAR(view.point_error_px, 0.0, 1e-6);
  for (auto& [id, image] : sim.model.images) {
    for (colmap::Point2D& point : image.points2D) point.xy += Eigen::Vector2d(0.6, 0.8);
  }
  for (const MatchingView& view : testing::Views(sim.model)) EXPECT_NEAR(view.point_error_px, 1.0, 1e-6);
  // Without points, no error is claimed.
  sim.model.points3D.clear();
  for (const MatchingView& view : testing::Views(sim.model)) EXPECT_EQ(view.point_error_px, -1.0);
}

TEST(MatchingViewTest, ShortSegmentsAreLeftOut) {
  simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 3, 10), CleanDetections());
  auto& segment = sim.model.segments2D.begin()->second;
  segment.p2 = segment.p1 + Eigen::Vector2d(3.0, 4.0);  // 5 px
  std::vector<MatchingView> views;
  std::string error;
  ASSERT_TRUE(BuildMatchingViews(sim.model, nullptr, LineMatchingOptions(), &views, &error));
  size_t total = 0;
  for (const MatchingView& view : views) total += view.segments.size();
  EXPECT_EQ(total, sim.model.segments2D.size() - 1);
}

TEST(MatchingViewTest, BadInputIsNamed) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 3, 10), CleanDetections());
  std::vector<MatchingView> views;
  std::string error;
  colmap::Reconstruction model = sim.model;
  model.cameras.erase(model.images.begin()->second.camera_id);
  EXPECT_FALSE(BuildMatchingViews(model, nullptr, LineMatchingOptions(), &views, &error));
  EXPECT_NE(error.find("image 1 names camera 1"), std::string::npos) << error;

  model = sim.model;
  auto& segment = model.segments2D.begin()->second;
  segment.p1.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(BuildMatchingViews(model, nullptr, LineMatchingOptions(), &views, &error));
  EXPECT_NE(
      error.find("segment " + std::to_string(segment.segment_id) + " of image " + std::to_string(segment.image_id)),
      std::string::npos)
      << error;
}

TEST(MatchingViewTest, DescriptorsMustDescribeExactlyTheSegments) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 3, 10), CleanDetections());
  colmap::LineDescriptors descriptors;
  for (const auto& [key, segment] : sim.model.segments2D) descriptors[key.first][key.second] = colmap::LineDescriptor{};
  std::vector<MatchingView> views;
  std::string error;
  ASSERT_TRUE(BuildMatchingViews(sim.model, &descriptors, LineMatchingOptions(), &views, &error)) << error;
  for (const MatchingView& view : views) {
    for (const MatchingSegment& s : view.segments)
      EXPECT_EQ(s.descriptor, &descriptors.at(view.image_id).at(s.segment_id));
  }
  // One missing, one extra: the first segment at fault is named (colmap::CheckLineDescriptors).
  const std::pair<colmap::image_t, colmap::segment_t> key = std::next(sim.model.segments2D.begin(), 3)->first;
  colmap::LineDescriptors missing = descriptors;
  missing[key.first].erase(key.second);
  EXPECT_FALSE(BuildMatchingViews(sim.model, &missing, LineMatchingOptions(), &views, &error));
  EXPECT_NE(error.find("segment " + std::to_string(key.second) + " of image " + std::to_string(key.first) +
                       " has no descriptor"),
            std::string::npos)
      << error;
  colmap::LineDescriptors extra = descriptors;
  extra[999][0] = colmap::LineDescriptor{};
  EXPECT_FALSE(BuildMatchingViews(sim.model, &extra, LineMatchingOptions(), &views, &error));
  EXPECT_NE(error.find("image 999"), std::string::npos) << error;
}

}  // namespace
}  // namespace plucker::matching
