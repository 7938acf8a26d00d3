#include "plucker/opencv/model_overlay.h"

#include <gtest/gtest.h>

#include <set>

namespace plucker::opencv {
namespace {

bool Near(const cv::Vec3b& pixel, const cv::Scalar& color, int tolerance = 2) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(pixel[k] - static_cast<int>(color[k])) > tolerance) return false;
  }
  return true;
}

TEST(ModelOverlay, TrackColoursAreStableDistinctAndNotGrey) {
  std::set<std::tuple<int, int, int>> colours;
  for (colmap::line3D_t id = 0; id < 200; ++id) {
    const cv::Scalar c = TrackColor(id);
    EXPECT_EQ(c, TrackColor(id));
    const double max = std::max({c[0], c[1], c[2]}), min = std::min({c[0], c[1], c[2]});
    EXPECT_GE(max, 200.0) << id;        // bright
    EXPECT_GE(max - min, 120.0) << id;  // saturated: never mistaken for the untracked grey
    colours.insert({static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])});
  }
  EXPECT_GE(colours.size(), 190u);
  EXPECT_NE(TrackColor(1), TrackColor(2));
}

// A PINHOLE camera looking down +z; one 3D line (id 7) with a track, one track not triangulated yet
// (id 9), one untracked segment.
colmap::Reconstruction OverlayModel() {
  colmap::Reconstruction model;
  model.cameras[1] = colmap::Camera{1, colmap::PinholeCameraModel::kModelId, 200, 100, {100.0, 100.0, 100.0, 50.0}};
  colmap::Image image;
  image.image_id = 3;
  image.camera_id = 1;
  image.name = "a.png";
  model.images[3] = image;
  auto add = [&](colmap::segment_t id, Eigen::Vector2d p1, Eigen::Vector2d p2, colmap::line3D_t line) {
    colmap::LineSegment2D s;
    s.image_id = 3;
    s.segment_id = id;
    s.p1 = p1;
    s.p2 = p2;
    s.line3D_id = line;
    model.segments2D[{3, id}] = s;
  };
  add(0, {20.0, 20.5}, {180.0, 20.5}, 7);  // observed: row y = 20.5, i.e. OpenCV row 20
  add(1, {20.0, 80.5}, {180.0, 80.5}, colmap::kInvalidLine3DId);
  add(2, {30.5, 35.0}, {30.5, 70.0}, 9);
  colmap::Line3D line;
  line.line3D_id = 7;
  // Projects to y = 50 + 100 · (-0.1) = 40 (OpenCV row 39.5), x from 50 to 150.
  line.p1 = {-0.5, -0.1, 1.0};
  line.p2 = {0.5, -0.1, 1.0};
  line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  line.track = {{3, 0}};
  model.lines3D[7] = line;
  return model;
}

TEST(ModelOverlay, SegmentsInTrackColoursUntrackedGreyReprojectionsInTheirTracksColour) {
  const colmap::Reconstruction model = OverlayModel();
  cv::Mat canvas(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const OverlayStats stats = DrawModelOverlay(model, 3, nullptr, &canvas);
  EXPECT_EQ(stats.segments, 3);
  EXPECT_EQ(stats.tracked_segments, 2);
  EXPECT_EQ(stats.lines, 1);
  EXPECT_EQ(stats.points, 0);
  // Plucker's y = 20.5 is the centre of pixel row 20.
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(20, 120), TrackColor(7))) << canvas.at<cv::Vec3b>(20, 120);
  // 1 px anti-aliased: ~90 % of the colour on the pixel row it is centred on.
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(80, 120), kUntrackedColor, 20)) << canvas.at<cv::Vec3b>(80, 120);
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(50, 30), TrackColor(9))) << canvas.at<cv::Vec3b>(50, 30);
  // The reprojected line y = 40 lies between pixel rows 39 and 40, drawn in line 7's colour (dimmer
  // where anti-aliasing splits it over the two rows).
  const cv::Vec3b above = canvas.at<cv::Vec3b>(39, 100), below = canvas.at<cv::Vec3b>(40, 100);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(above[k] + below[k], TrackColor(7)[k], 0.35 * TrackColor(7)[k] + 4) << k;
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(40, 170), cv::Scalar(0, 0, 0)));  // beyond the 3D extent
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(60, 120), cv::Scalar(0, 0, 0)));
}

TEST(ModelOverlay, ImageMapsTakeModelPixelsBackToTheOriginal) {
  const colmap::Reconstruction model = OverlayModel();
  colmap::ImageMap map;
  map.model_from_original << 1.0, 0.0, -10.0, 0.0, 1.0, 0.0;  // model = original shifted left by 10
  cv::Mat canvas(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawModelOverlay(model, 3, &map, &canvas);
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(50, 40), TrackColor(9))) << canvas.at<cv::Vec3b>(50, 40);
  EXPECT_TRUE(Near(canvas.at<cv::Vec3b>(50, 30), cv::Scalar(0, 0, 0))) << canvas.at<cv::Vec3b>(50, 30);
}

}  // namespace
}  // namespace plucker::opencv
