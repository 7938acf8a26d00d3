#include "plucker/opencv/line_map_render.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "plucker/colmap/sensor/camera_models.h"

namespace plucker::opencv {
namespace {

using colmap::Reconstruction;

// One 200 × 100 PINHOLE camera (f = 100, principal point at the centre) at the origin looking along
// +z (identity pose), and two segments 5 in front of it: a horizontal one seen in 2 views and a
// vertical one seen in 5.
Reconstruction Scene() {
  Reconstruction model;
  colmap::Camera camera;
  camera.camera_id = 1;
  camera.model_id = colmap::CameraModelNameToId("PINHOLE");
  camera.width = 200;
  camera.height = 100;
  camera.params = {100.0, 100.0, 100.0, 50.0};
  model.cameras[1] = camera;
  colmap::Image image;
  image.image_id = 1;
  image.name = "a.png";
  image.camera_id = 1;
  model.images[1] = image;
  auto add_line = [&](colmap::line3D_t id, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int track) {
    colmap::Line3D line;
    line.line3D_id = id;
    line.p1 = a;
    line.p2 = b;
    line.line = PluckerLine::FromPoints(a, b).Normalized();
    line.error = 0.1 * id;
    // One segment in each of `track` images (ids 1, 2, ...): the colour counts views.
    for (int k = 0; k < track; ++k)
      line.track.push_back({static_cast<colmap::image_t>(1 + k), static_cast<colmap::segment_t>(10 * id + k)});
    model.lines3D[id] = line;
  };
  add_line(1, {-0.8, 0.0, 5.0}, {0.8, 0.0, 5.0}, 2);
  add_line(2, {0.5, -0.3, 5.0}, {0.5, 0.3, 5.0}, 5);
  return model;
}

// The turbo colour map at t ∈ [0.1, 1] (the range the renderer uses), computed here independently.
cv::Vec3b Turbo(double t) {
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(std::lround(255.0 * t)))), coloured;
  cv::applyColorMap(one, coloured, cv::COLORMAP_TURBO);
  return coloured.at<cv::Vec3b>(0, 0);
}

bool Near(const cv::Vec3b& a, const cv::Vec3b& b, int tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(a[c] - b[c]) > tolerance) return false;
  }
  return true;
}

TEST(LineMapRenderTest, CameraViewPutsSegmentsWhereTheCameraProjectsThem) {
  RenderOptions options;
  ASSERT_TRUE(ParseRenderView("camera:1", &options));
  options.width = 400;  // twice the camera's size
  cv::Mat image;
  RenderStats stats;
  std::string error;
  ASSERT_TRUE(RenderLineMap(Scene(), options, &image, &stats, &error)) << error;
  EXPECT_EQ(image.cols, 400);
  EXPECT_EQ(image.rows, 200);
  EXPECT_EQ(stats.lines, 2);
  // Line 1 projects to v = 50, u ∈ [84, 116] (COLMAP pixels), i.e. row 99.5 and columns 167.5–231.5 at
  // scale 2 in OpenCV's pixel centres; line 2 to u = 110, v ∈ [44, 56]: column 219.5, rows 87.5–111.5.
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(100, 190), Turbo(0.1), 30)) << image.at<cv::Vec3b>(100, 190);
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(92, 220), Turbo(1.0), 30)) << image.at<cv::Vec3b>(92, 220);
  const cv::Vec3b background = image.at<cv::Vec3b>(150, 60);
  EXPECT_TRUE(Near(background, cv::Vec3b(28, 28, 28), 0));
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(100, 150), background, 0)) << "left of line 1's start";
  EXPECT_TRUE(Near(image.at<cv::Vec3b>(120, 220), background, 0)) << "below line 2's end";
}

TEST(LineMapRenderTest, FrontViewLooksAlongTheCamerasAndTopViewFromAbove) {
  // The camera's up is world −y and it looks along +z: the front view shows world x to the right and
  // −y up, so line 1 (along x) is horizontal and line 2 (along y) vertical; from the top, line 2 runs
  // along the viewing direction and shrinks to (almost) a dot, line 1 stays horizontal.
  const Reconstruction model = Scene();
  for (RenderView view : {RenderView::kFront, RenderView::kTop}) {
    RenderOptions options;
    options.view = view;
    options.cameras = false;
    cv::Mat image;
    RenderStats stats;
    std::string error;
    ASSERT_TRUE(RenderLineMap(model, options, &image, &stats, &error)) << error;
    cv::Mat mask;
    cv::inRange(image, cv::Scalar(Turbo(1.0)) - cv::Scalar(30, 30, 30), cv::Scalar(Turbo(1.0)) + cv::Scalar(30, 30, 30),
                mask);
    mask(cv::Rect(image.cols - 250, 0, 250, image.rows)).setTo(0);  // not the colour bar
    const cv::Rect line2 = cv::boundingRect(mask);
    cv::inRange(image, cv::Scalar(Turbo(0.1)) - cv::Scalar(30, 30, 30), cv::Scalar(Turbo(0.1)) + cv::Scalar(30, 30, 30),
                mask);
    mask(cv::Rect(image.cols - 250, 0, 250, image.rows)).setTo(0);
    const cv::Rect line1 = cv::boundingRect(mask);
    EXPECT_GT(line1.width, 10 * line1.height);
    if (view == RenderView::kFront) {
      EXPECT_GT(line2.height, 5 * line2.width);
      EXPECT_NEAR(static_cast<double>(line2.height) / line1.width, 0.6 / 1.6, 0.02);
    } else {
      EXPECT_LT(line2.height, 12);
      EXPECT_LT(line2.width, 12);
    }
  }
}

TEST(LineMapRenderTest, OutlyingGeometryStopsAtTheTitleBandAndTheColourBarColumn) {
  // 200 short segments in a square, a camera, and one segment that reaches far up and right (its far
  // endpoint is in the outlying 1 % the framing leaves out): it must not cross the labels' areas.
  Reconstruction model = Scene();
  model.lines3D.clear();
  for (int k = 0; k < 200; ++k) {
    colmap::Line3D line;
    line.line3D_id = k + 1;
    line.p1 = Eigen::Vector3d(-1.0 + 0.01 * k, -1.0 + 0.01 * k, 5.0);
    line.p2 = line.p1 + Eigen::Vector3d(0.05, 0.0, 0.0);
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    line.track.resize(3 + k % 3);
    model.lines3D[line.line3D_id] = line;
  }
  colmap::Line3D far = model.lines3D.at(1);
  far.line3D_id = 1000;
  far.p2 = Eigen::Vector3d(40.0, -40.0, 5.0);  // world −y is up in the picture
  far.line = PluckerLine::FromPoints(far.p1, far.p2).Normalized();
  model.lines3D[far.line3D_id] = far;
  RenderOptions options;
  options.view = RenderView::kFront;
  options.points = false;
  cv::Mat image;
  RenderStats stats;
  std::string error;
  ASSERT_TRUE(RenderLineMap(model, options, &image, &stats, &error)) << error;
  const cv::Vec3b background(28, 28, 28);
  auto count_drawn = [&](const cv::Rect& area) {
    int drawn = 0;
    for (int y = area.y; y < area.y + area.height; ++y) {
      for (int x = area.x; x < area.x + area.width; ++x) drawn += image.at<cv::Vec3b>(y, x) != background;
    }
    return drawn;
  };
  // Right of the title's text in the title band, and above and below the colour bar in its column.
  const int column = image.cols - std::max(120, image.cols / 8);
  EXPECT_EQ(count_drawn(cv::Rect(700, 0, column - 700, 40)), 0);
  EXPECT_EQ(count_drawn(cv::Rect(column, 0, image.cols - column, image.rows / 3 - 40)), 0);
  EXPECT_EQ(count_drawn(cv::Rect(column, 2 * image.rows / 3 + 40, image.cols - column, image.rows / 3 - 40)), 0);
  EXPECT_GT(count_drawn(cv::Rect(0, 60, column, image.rows - 60)), 1000) << "the scene is drawn";
}

// Track length is counted in views (distinct images), not segments: two fragments of one edge in one
// image do not make a longer track.
TEST(LineMapRenderTest, TrackLengthCountsViews) {
  Reconstruction model = Scene();
  colmap::Line3D& line = model.lines3D.at(2);
  line.track.clear();
  for (colmap::segment_t k = 0; k < 6; ++k) line.track.push_back({static_cast<colmap::image_t>(1 + k % 3), k});
  RenderOptions options;
  cv::Mat image;
  RenderStats stats;
  std::string error;
  ASSERT_TRUE(RenderLineMap(model, options, &image, &stats, &error)) << error;
  EXPECT_DOUBLE_EQ(stats.colour_min, 2.0);  // line 1: 2 segments in 2 images
  EXPECT_DOUBLE_EQ(stats.colour_max, 3.0);  // line 2: 6 segments in 3 images
}

// Through a camera, another camera beside or behind the viewer is not drawn (it would cross the whole
// picture); one well in front of it is, small and where it projects.
TEST(LineMapRenderTest, CameraViewLeavesOutCamerasAtTheViewer) {
  Reconstruction model = Scene();
  auto add_camera = [&](colmap::image_t id, const Eigen::Vector3d& centre) {
    colmap::Image image = model.images.at(1);
    image.image_id = id;
    image.name = "c" + std::to_string(id) + ".png";
    image.cam_from_world.translation = -centre;  // identity rotation: t = −R·C
    model.images[id] = image;
  };
  add_camera(2, {0.05, 0.0, 0.0});  // beside the viewer
  add_camera(3, {0.0, 0.0, -1.0});  // behind it
  add_camera(4, {0.0, 0.6, 4.0});   // in front, below the lines
  RenderOptions options;
  ASSERT_TRUE(ParseRenderView("camera:1", &options));
  cv::Mat image;
  RenderStats stats;
  std::string error;
  ASSERT_TRUE(RenderLineMap(model, options, &image, &stats, &error)) << error;
  EXPECT_EQ(stats.cameras, 1);
  EXPECT_EQ(stats.cameras_hidden, 2);
  // Only camera 4's small pyramid (around x = 100 + 100·0/4, y = 50 + 100·0.6/4 = 65, at scale 8:
  // within 60 px of (800, 520)) is grey: nothing grey crosses the rest of the picture.
  options.points = false;
  Reconstruction cameras_only = model;
  cameras_only.lines3D.clear();
  cameras_only.points3D[1].xyz = {0.0, 0.0, 5.0};  // something to draw besides cameras (not drawn)
  ASSERT_TRUE(RenderLineMap(cameras_only, options, &image, &stats, &error)) << error;
  const cv::Vec3b background(28, 28, 28);
  int far_from_camera4 = 0, near_camera4 = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (image.at<cv::Vec3b>(y, x) == background || y < image.rows / 10) continue;  // title band
      if (std::hypot(x - 800.0, y - 520.0) < 140.0) ++near_camera4;
      else ++far_from_camera4;
    }
  }
  EXPECT_GT(near_camera4, 0);
  EXPECT_EQ(far_from_camera4, 0);
}

TEST(LineMapRenderTest, ColoursByErrorAndRefusesBadInput) {
  RenderOptions options;
  ASSERT_TRUE(ParseRenderColour("error", &options.colour));
  cv::Mat image;
  RenderStats stats;
  std::string error;
  ASSERT_TRUE(RenderLineMap(Scene(), options, &image, &stats, &error)) << error;
  EXPECT_DOUBLE_EQ(stats.colour_min, 0.1);
  EXPECT_DOUBLE_EQ(stats.colour_max, 0.2);
  EXPECT_EQ(stats.cameras, 1);

  ASSERT_TRUE(ParseRenderView("camera:7", &options));
  EXPECT_FALSE(RenderLineMap(Scene(), options, &image, &stats, &error));
  EXPECT_EQ(error, "image 7 is not in the model");
  options.view = RenderView::kTop;
  EXPECT_FALSE(RenderLineMap(Reconstruction(), options, &image, &stats, &error));
  EXPECT_EQ(error, "the model has no 3D lines or points: nothing to draw");
  Reconstruction bad = Scene();
  bad.lines3D.at(2).p1.x() = NAN;
  EXPECT_FALSE(RenderLineMap(bad, options, &image, &stats, &error));
  EXPECT_EQ(error, "3D line 2 has non-finite endpoints");
  options.width = 10;
  EXPECT_FALSE(RenderLineMap(Scene(), options, &image, &stats, &error));
  for (const char* wrong : {"camera:", "camera:x", "bottom", "camera:99999999999"}) {
    EXPECT_FALSE(ParseRenderView(wrong, &options)) << wrong;
  }
  RenderColour colour;
  EXPECT_FALSE(ParseRenderColour("depth", &colour));
}

}  // namespace
}  // namespace plucker::opencv
