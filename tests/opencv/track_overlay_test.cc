#include "plucker/opencv/track_overlay.h"

#include <gtest/gtest.h>

#include "plucker/opencv/model_overlay.h"
#include "support/pixel_colors.h"

namespace plucker::opencv {
namespace {

// A PINHOLE camera looking down +z from the origin (image 3) and the same camera 0.2 to the right
// (image 4). Line 7, y = −0.1 at z = 1, projects to row y = 40 in both; its track holds segment 0 of image
// 3 (row 20.5: 19.5 px off its line, the kind of member --track is for) and nothing in image 4. Line 9
// (segment 1 of image 3, column 30.5) and segment 2 (untracked) are context.
colmap::Reconstruction TwoImages() {
  colmap::Reconstruction model;
  model.cameras[1] = colmap::Camera{1, colmap::PinholeCameraModel::kModelId, 200, 100, {100.0, 100.0, 100.0, 50.0}};
  for (colmap::image_t id : {3, 4}) {
    colmap::Image image;
    image.image_id = id;
    image.camera_id = 1;
    image.name = std::to_string(id) + ".png";
    if (id == 4) image.cam_from_world.translation = Eigen::Vector3d(-0.2, 0.0, 0.0);
    model.images[id] = image;
  }
  auto add = [&](colmap::image_t image, colmap::segment_t id, Eigen::Vector2d p1, Eigen::Vector2d p2,
                 colmap::line3D_t line) {
    model.segments2D[{image, id}] = {image, id, p1, p2, line, {}};
  };
  add(3, 0, {20.0, 20.5}, {180.0, 20.5}, 7);
  add(3, 1, {30.5, 35.0}, {30.5, 70.0}, 9);
  add(3, 2, {20.0, 80.5}, {180.0, 80.5}, colmap::kInvalidLine3DId);
  add(4, 0, {20.0, 90.5}, {180.0, 90.5}, colmap::kInvalidLine3DId);
  colmap::Line3D line;
  line.line3D_id = 7;
  line.p1 = {-0.5, -0.1, 1.0};
  line.p2 = {0.5, -0.1, 1.0};
  line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  line.track = {{3, 0}};
  model.lines3D[7] = line;
  return model;
}

TEST(TrackOverlay, MembersInTheTracksColourOthersGreyItsLineInEveryImage) {
  const colmap::Reconstruction model = TwoImages();
  cv::Mat first(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const TrackOverlayStats in_first = DrawTrackOverlay(model, 7, 3, nullptr, &first);
  EXPECT_EQ(in_first.segments, 3);
  EXPECT_EQ(in_first.members, 1);
  EXPECT_TRUE(in_first.line_drawn);
  // The member (row 20.5 = pixel row 20), thick in line 7's colour, away from its SEGMENT_ID label.
  EXPECT_TRUE(plucker::testing::NearColor(first.at<cv::Vec3b>(20, 40), TrackColor(7), 2))
      << first.at<cv::Vec3b>(20, 40);
  // Line 9's segment is not drawn in its colour: only the track asked for has one.
  EXPECT_FALSE(plucker::testing::NearColor(first.at<cv::Vec3b>(60, 30), TrackColor(9), 60))
      << first.at<cv::Vec3b>(60, 30);
  EXPECT_GT(first.at<cv::Vec3b>(60, 30)[0], 40);  // ...but grey is there
  // The reprojected line: x = 100 ± 100·0.5 at y = 40, between pixel rows 39 and 40.
  const cv::Vec3b above = first.at<cv::Vec3b>(39, 100), below = first.at<cv::Vec3b>(40, 100);
  EXPECT_GT(std::max(above[0] + above[1] + above[2], below[0] + below[1] + below[2]), 100);

  // Image 4 holds no member, and the line is drawn there too: x from 30 to 130 (shifted by 100·0.2).
  cv::Mat second(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const TrackOverlayStats in_second = DrawTrackOverlay(model, 7, 4, nullptr, &second);
  EXPECT_EQ(in_second.members, 0);
  EXPECT_TRUE(in_second.line_drawn);
  auto lit = [&](int x) {
    const cv::Vec3b a = second.at<cv::Vec3b>(39, x), b = second.at<cv::Vec3b>(40, x);
    return std::max(a[0] + a[1] + a[2], b[0] + b[1] + b[2]) > 100;
  };
  EXPECT_TRUE(lit(50));
  EXPECT_TRUE(lit(120));
  EXPECT_FALSE(lit(160));  // past the extent's end at x = 130
}

TEST(TrackOverlay, ATrackWithoutALineDrawsItsMembersOnly) {
  const colmap::Reconstruction model = TwoImages();
  cv::Mat canvas(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const TrackOverlayStats stats = DrawTrackOverlay(model, 9, 3, nullptr, &canvas);
  EXPECT_EQ(stats.members, 1);
  EXPECT_FALSE(stats.line_drawn);
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(50, 30), TrackColor(9), 2))
      << canvas.at<cv::Vec3b>(50, 30);
}

}  // namespace
}  // namespace plucker::opencv
