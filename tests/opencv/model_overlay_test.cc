#include "plucker/opencv/model_overlay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include "support/pixel_colors.h"

namespace plucker::opencv {
namespace {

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
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(20, 120), TrackColor(7)))
      << canvas.at<cv::Vec3b>(20, 120);
  // 1 px anti-aliased: ~90 % of the colour on the pixel row it is centred on.
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(80, 120), kUntrackedColor, 20))
      << canvas.at<cv::Vec3b>(80, 120);
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(50, 30), TrackColor(9))) << canvas.at<cv::Vec3b>(50, 30);
  // The reprojected line y = 40 lies between pixel rows 39 and 40, drawn in line 7's colour (dimmer
  // where anti-aliasing splits it over the two rows).
  const cv::Vec3b above = canvas.at<cv::Vec3b>(39, 100), below = canvas.at<cv::Vec3b>(40, 100);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(above[k] + below[k], TrackColor(7)[k], 0.35 * TrackColor(7)[k] + 4) << k;
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(40, 170), cv::Scalar(0, 0, 0)));  // beyond the 3D extent
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(60, 120), cv::Scalar(0, 0, 0)));
}

// Untracked segments are grey — a mid grey, distinct from white and from every track's colour.
TEST(ModelOverlay, UntrackedGreyIsGreyNotWhite) {
  const double max = std::max({kUntrackedColor[0], kUntrackedColor[1], kUntrackedColor[2]});
  const double min = std::min({kUntrackedColor[0], kUntrackedColor[1], kUntrackedColor[2]});
  EXPECT_EQ(max, min);  // no hue
  EXPECT_LE(max, 170.0);
  EXPECT_GE(min, 110.0);
}

// Many parallel tracked segments close together: no two labels overlap, each one lies in the image,
// and every segment whose label fits is labelled with its id's colour.
TEST(ModelOverlay, LabelsDoNotOverlap) {
  colmap::Reconstruction model = OverlayModel();
  model.segments2D.clear();
  model.lines3D.clear();
  for (colmap::segment_t k = 0; k < 30; ++k) {
    colmap::LineSegment2D s;
    s.image_id = 3;
    s.segment_id = k;
    s.p1 = {10.0, 10.0 + 3.0 * k};  // 3 px apart: the labels (about 10 px high) would pile up
    s.p2 = {190.0, 10.0 + 3.0 * k};
    s.line3D_id = 100 + k;
    model.segments2D[{3, k}] = s;
  }
  cv::Mat canvas(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const OverlayStats stats = DrawModelOverlay(model, 3, nullptr, &canvas);
  EXPECT_EQ(stats.tracked_segments, 30);
  EXPECT_EQ(static_cast<int>(stats.labels.size()) + stats.labels_left_out, 30);
  EXPECT_GT(stats.labels.size(), 3u);
  for (size_t i = 0; i < stats.labels.size(); ++i) {
    const cv::Rect& box = stats.labels[i];
    EXPECT_EQ(box & cv::Rect(0, 0, 200, 100), box) << i;
    for (size_t j = 0; j < i; ++j) EXPECT_EQ((box & stats.labels[j]).area(), 0) << i << " " << j;
  }
}

// The legend is a band below the image: the image's pixels are unchanged above it, and the band shows
// every mark's colour (a track's, the untracked grey, the keypoints' green, the reprojections' red).
TEST(ModelOverlay, LegendBandBelowTheImage) {
  const colmap::Reconstruction model = OverlayModel();
  cv::Mat canvas(300, 900, CV_8UC3, cv::Scalar(90, 60, 30));
  DrawModelOverlay(model, 3, nullptr, &canvas);
  int band = 0;
  const cv::Mat with = WithOverlayLegend(canvas, &band);
  ASSERT_GT(band, 0);
  EXPECT_EQ(with.rows, canvas.rows + band);
  EXPECT_EQ(with.cols, canvas.cols);
  EXPECT_EQ(cv::norm(with(cv::Rect(0, 0, canvas.cols, canvas.rows)), canvas, cv::NORM_INF), 0.0);
  const cv::Mat legend = with(cv::Rect(0, canvas.rows, canvas.cols, band));
  auto shows = [&](const cv::Scalar& colour) {
    for (int y = 0; y < legend.rows; ++y)
      for (int x = 0; x < legend.cols; ++x)
        if (plucker::testing::NearColor(legend.at<cv::Vec3b>(y, x), colour, 12)) return true;
    return false;
  };
  EXPECT_TRUE(shows(TrackColor(7)));
  EXPECT_TRUE(shows(kUntrackedColor));
  // The keypoints' thin green circle, anti-aliased on the dark band: some pixel clearly green.
  bool green = false;
  for (int y = 0; y < legend.rows; ++y)
    for (int x = 0; x < legend.cols; ++x) {
      const cv::Vec3b p = legend.at<cv::Vec3b>(y, x);
      green |= p[1] > p[0] + 60 && p[1] > p[2] + 60;
    }
  EXPECT_TRUE(green);
  EXPECT_TRUE(shows(cv::Scalar(40, 40, 230)));  // reprojected points
  // A narrow image wraps the entries onto more rows rather than cutting them.
  int narrow_band = 0;
  WithOverlayLegend(cv::Mat(100, 200, CV_8UC3, cv::Scalar(0, 0, 0)), &narrow_band);
  EXPECT_GT(narrow_band, band);
}

TEST(ModelOverlay, ImageMapsTakeModelPixelsBackToTheOriginal) {
  const colmap::Reconstruction model = OverlayModel();
  colmap::ImageMap map;
  map.model_from_original << 1.0, 0.0, -10.0, 0.0, 1.0, 0.0;  // model = original shifted left by 10
  cv::Mat canvas(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawModelOverlay(model, 3, &map, &canvas);
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(50, 40), TrackColor(9))) << canvas.at<cv::Vec3b>(50, 40);
  EXPECT_TRUE(plucker::testing::NearColor(canvas.at<cv::Vec3b>(50, 30), cv::Scalar(0, 0, 0)))
      << canvas.at<cv::Vec3b>(50, 30);
}

}  // namespace
}  // namespace plucker::opencv
