#include "plucker/evaluation/segment_transfer.h"

#include <gtest/gtest.h>

namespace plucker::evaluation {
namespace {

colmap::Image Named(colmap::image_t id, const std::string& name) {
  colmap::Image image;
  image.image_id = id;
  image.camera_id = 1;
  image.name = name;
  return image;
}

// The reference names its images 1 = a.png, 2 = b.png, with a skew map on image 1; the estimate (other
// cameras, other ids) 5 = b.png, 6 = a.png.
struct Models {
  colmap::Reconstruction reference, estimate;
  colmap::ImageMaps maps;
  Models() {
    reference.cameras[1] = colmap::Camera{1, colmap::PinholeCameraModel::kModelId, 100, 100, {90, 90, 50, 50}};
    reference.images[1] = Named(1, "a.png");
    reference.images[2] = Named(2, "b.png");
    reference.images[2].points2D.resize(3);
    estimate.cameras[1] = colmap::Camera{1, colmap::PinholeCameraModel::kModelId, 100, 100, {80, 80, 50, 50}};
    estimate.images[5] = Named(5, "b.png");
    estimate.images[6] = Named(6, "a.png");
    estimate.segments2D[{5, 0}] = {5, 0, {10, 20}, {30, 40}, 7, {}};
    estimate.segments2D[{6, 3}] = {6, 3, {10, 20}, {30, 40}, colmap::kInvalidLine3DId, {}};
    maps[1].model_from_original << 1.0, -0.1, 0.0, 0.0, 1.0, 0.0;  // u' = u − 0.1·v
  }
};

TEST(SegmentTransferTest, SegmentsAndMatchesGoToTheReferencesImagesByName) {
  const Models m;
  colmap::LineMatches matches = {{5, 0, 6, 3}};
  colmap::Reconstruction out;
  colmap::LineMatches out_matches;
  ASSERT_TRUE(TransferTracksByImageName(m.reference, m.maps, m.estimate, &matches, &out, &out_matches).ok());
  EXPECT_EQ(out.cameras, m.reference.cameras);  // judged with the reference's cameras
  ASSERT_EQ(out.images.size(), 2u);
  EXPECT_TRUE(out.images.at(2).points2D.empty());
  ASSERT_EQ(out.segments2D.size(), 2u);
  // b.png: image 2, no map; the track kept.
  const colmap::LineSegment2D& b = out.segments2D.at({2, 0});
  EXPECT_EQ(b.image_id, 2u);
  EXPECT_EQ(b.p1, Eigen::Vector2d(10, 20));
  EXPECT_EQ(b.line3D_id, 7u);
  // a.png: image 1, through its map: (10 − 2, 20) and (30 − 4, 40).
  const colmap::LineSegment2D& a = out.segments2D.at({1, 3});
  EXPECT_NEAR((a.p1 - Eigen::Vector2d(8, 20)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((a.p2 - Eigen::Vector2d(26, 40)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(a.HasLine3D());
  ASSERT_EQ(out_matches.size(), 1u);
  EXPECT_EQ(out_matches[0].image_id1, 2u);
  EXPECT_EQ(out_matches[0].image_id2, 1u);
}

TEST(SegmentTransferTest, AnImageTheReferenceDoesNotHaveIsNamed) {
  Models m;
  m.estimate.images[9] = Named(9, "c.png");
  colmap::Reconstruction out;
  const Status status = TransferTracksByImageName(m.reference, m.maps, m.estimate, nullptr, &out, nullptr);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("estimate image 9 (c.png)"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace plucker::evaluation
