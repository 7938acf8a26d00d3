#include "plucker/opencv/detection_view.h"

#include <gtest/gtest.h>

#include "plucker/model/model_views.h"
#include "support/colmap_test_util.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

colmap::Camera MakeCamera(int model_id, std::vector<double> params = {}) {
  colmap::Camera camera;
  camera.camera_id = 1;
  camera.model_id = model_id;
  camera.width = 640;
  camera.height = 480;
  camera.params = params.empty() ? colmap::testing::ExampleParams(model_id) : params;
  return camera;
}

// Every COLMAP model with the test parameters, plus strong barrel and pincushion distortion.
std::vector<colmap::Camera> TestCameras() {
  std::vector<colmap::Camera> cameras;
  for (int id = 0; id <= 10; ++id) cameras.push_back(MakeCamera(id));
  cameras.push_back(MakeCamera(colmap::SimpleRadialCameraModel::kModelId, {500.0, 320.0, 240.0, -0.2}));
  cameras.push_back(MakeCamera(colmap::SimpleRadialCameraModel::kModelId, {500.0, 320.0, 240.0, 0.15}));
  return cameras;
}

// Where a pinhole point lands on the canvas (the inverse of ToPinhole for resampled views).
Eigen::Vector2d CanvasOf(const DetectionView& view, const Eigen::Vector2d& pinhole) {
  return (pinhole - view.ToPinhole(Eigen::Vector2d::Zero())) * view.scale();
}

TEST(DetectionView, UndistortedCamerasUseTheOriginalScaled) {
  const colmap::Camera camera = MakeCamera(colmap::PinholeCameraModel::kModelId);
  const DetectionView full(camera, nullptr, 0);
  EXPECT_FALSE(full.resamples());
  EXPECT_EQ(full.canvas_size(), cv::Size(640, 480));
  EXPECT_EQ(full.ToModel({12.25, 7.5}), Eigen::Vector2d(12.25, 7.5));

  const DetectionView half(camera, nullptr, 320);
  EXPECT_EQ(half.canvas_size(), cv::Size(320, 240));
  EXPECT_DOUBLE_EQ(half.scale(), 0.5);
  // Corner convention: scaling is exact, the first pixel's centre (0.5, 0.5) goes to (1, 1).
  EXPECT_EQ(half.ToModel({0.5, 0.5}), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(half.ToModel({320.0, 240.0}), Eigen::Vector2d(640.0, 480.0));

  colmap::ImageMap map;
  map.model_from_original << 1.0, -0.01, 0.0, 0.0, 1.0, 0.0;  // a skew, as import-vgg writes
  const DetectionView skewed(camera, &map, 320);
  const Eigen::Vector2d original(2.0 * 100.0, 2.0 * 50.0);
  EXPECT_LT((skewed.ToModel({100.0, 50.0}) - Eigen::Vector2d(original.x() - 0.01 * original.y(), original.y())).norm(),
            1e-12);
  EXPECT_EQ(half.ToOriginal({100.0, 50.0}), Eigen::Vector2d(200.0, 100.0));
  EXPECT_TRUE(half.IsInterior({10.0, 100.0}, 5.0));
  EXPECT_FALSE(half.IsInterior({2.0, 100.0}, 5.0));    // 4 px from the left edge of the original
  EXPECT_FALSE(half.IsInterior({100.0, 238.0}, 5.0));  // 4 px from the bottom
  EXPECT_TRUE(half.IsInterior({3.0, 100.0}, 5.0));
  EXPECT_TRUE(skewed.IsValid({0.0, 0.0}));
  EXPECT_FALSE(skewed.IsValid({320.0, 10.0}));
  EXPECT_FALSE(skewed.IsValid({-0.1, 10.0}));
}

// ToModel is the exact inverse of plucker's unprojection (ToPinholeImage) wherever the canvas is valid,
// and the canvas holds the whole image: every raw pixel away from the border has a valid canvas point
// (up to the canvas' extent, which cuts off the periphery of the fisheye test cameras).
TEST(DetectionView, DistortedCamerasInvertPluckersUnprojectionAndHoldTheWholeImage) {
  for (const colmap::Camera& camera : TestCameras()) {
    for (int max_size : {0, 400}) {
      SCOPED_TRACE(camera.ModelName() +
                   " params[3]=" + (camera.params.size() > 3 ? std::to_string(camera.params[3]) : std::string("none")) +
                   " max " + std::to_string(max_size));
      const DetectionView view(camera, nullptr, max_size);
      if (!view.resamples()) continue;
      int valid = 0;
      double worst = 0.0;
      for (int r = 0; r < view.canvas_size().height; r += 7) {
        for (int c = 0; c < view.canvas_size().width; c += 7) {
          const Eigen::Vector2d q(c + 0.5, r + 0.5);
          if (!view.IsValid(q)) continue;
          ++valid;
          worst = std::max(worst, (model::ToPinholeImage(camera, view.ToModel(q)) - view.ToPinhole(q)).norm());
        }
      }
      EXPECT_GT(valid, 1000);
      EXPECT_LT(worst, 1e-9);
      int missing = 0, cut_off = 0;
      for (int y = 3; y <= 477; y += 6) {
        for (int x = 3; x <= 637; x += 6) {
          const Eigen::Vector2d raw(x, y);
          const Eigen::Vector2d q = CanvasOf(view, model::ToPinholeImage(camera, raw));
          const cv::Size size = view.canvas_size();
          if (q.x() < 1.0 || q.y() < 1.0 || q.x() > size.width - 1.0 || q.y() > size.height - 1.0) {
            ++cut_off;
            continue;
          }
          if (!view.IsValid(q)) {
            ++missing;
          } else {
            EXPECT_LT((view.ToModel(q) - raw).norm(), 1e-8);
          }
        }
      }
      EXPECT_EQ(missing, 0);
      const bool fisheye = camera.ModelName().find("FISHEYE") != std::string::npos;
      if (!fisheye) {
        EXPECT_EQ(cut_off, 0);
      }
    }
  }
}

// The resampled canvas shows the scene where the pinhole camera would: a rectangle that is straight
// in the pinhole image, rendered through the distortion into the raw image, has its left and right
// edges at the expected canvas columns along a canvas row. A half-pixel mistake in the map's pixel
// convention shows as 0.5 px (× scale), both edges shifted the same way.
TEST(DetectionView, ResampledCanvasPutsEdgesWhereThePinholeCameraSeesThem) {
  const double x0 = 180.3, x1 = 455.8, y0 = 120.0, y1 = 380.0;  // pinhole frame
  for (const colmap::Camera& camera :
       {MakeCamera(colmap::SimpleRadialCameraModel::kModelId, {500.0, 320.0, 240.0, -0.2}),
        MakeCamera(colmap::OpenCVCameraModel::kModelId), MakeCamera(colmap::FullOpenCVCameraModel::kModelId)}) {
    for (bool with_map : {false, true}) {
      colmap::ImageMap map;
      map.model_from_original << 1.0, 0.02, -3.0, 0.0, 1.0, 0.0;
      const colmap::ImageMap* map_or_null = with_map ? &map : nullptr;
      // The original image: original pixel → model raw pixel → pinhole point.
      const cv::Mat original = testing::RenderRectangle(640, 480, x0, y0, x1, y1, [&](const Eigen::Vector2d& o) {
        const Eigen::Vector2d raw =
            map_or_null ? Eigen::Vector2d(map.model_from_original.leftCols<2>() * o + map.model_from_original.col(2))
                        : o;
        return model::ToPinholeImage(camera, raw);
      });
      for (int max_size : {0, 320}) {
        SCOPED_TRACE(camera.ModelName() + (with_map ? " with map" : "") + " max " + std::to_string(max_size));
        const DetectionView view(camera, map_or_null, max_size);
        ASSERT_TRUE(view.resamples());
        const cv::Mat canvas = view.Render(original);
        ASSERT_EQ(canvas.size(), view.canvas_size());
        const int row = static_cast<int>(CanvasOf(view, {0.0, 250.0}).y());
        const double pinhole_y = view.ToPinhole({0.0, row + 0.5}).y();
        ASSERT_GT(pinhole_y, y0 + 10);
        ASSERT_LT(pinhole_y, y1 - 10);
        for (double x : {x0, x1}) {
          const double expected = CanvasOf(view, {x, pinhole_y}).x();
          const int c = static_cast<int>(expected);
          // 0.1: 8-bit rounding twice and remap's 1/32 px fixed-point steps; a convention error is 0.5 × scale.
          EXPECT_NEAR(testing::EdgeColumn(canvas, row, c - 5, c + 5), expected, 0.1) << "edge at pinhole x " << x;
        }
      }
    }
  }
}

TEST(DetectionView, ClipsSegmentsToThePartThatShowsTheImage) {
  const colmap::Camera camera = MakeCamera(colmap::SimpleRadialCameraModel::kModelId, {500.0, 320.0, 240.0, -0.2});
  const DetectionView view(camera, nullptr, 0);
  // Barrel distortion: the pinhole image of the raw frame is a pincushion, its corners are empty.
  const Eigen::Vector2d centre = CanvasOf(view, {320.0, 240.0});
  ASSERT_TRUE(view.IsValid(centre));
  const Eigen::Vector2d corner(1.0, 1.0);
  ASSERT_FALSE(view.IsValid(corner));
  Eigen::Vector2d a = centre, b = corner;
  ASSERT_TRUE(view.ClipToValid(&a, &b));
  EXPECT_EQ(a, centre);
  EXPECT_TRUE(view.IsValid(b));
  EXPECT_FALSE(view.IsValid(b + (corner - centre).normalized() * 1.5));  // clipped at the edge of the image
  EXPECT_TRUE(view.IsInterior(centre, 5.0));
  EXPECT_FALSE(view.IsInterior(b, 5.0));  // at the edge of the valid region
  // Interior: at least 5 px of the original image away from its edges.
  int interior = 0;
  for (double back = 0.0; back < 30.0; back += 0.5) {
    const Eigen::Vector2d q = b - (corner - centre).normalized() * back;
    const Eigen::Vector2d o = view.ToOriginal(q);
    EXPECT_LT((o - view.ToModel(q)).norm(), 1e-12);  // no image map
    const bool expected = view.IsValid(q) && std::min({o.x(), o.y(), 640.0 - o.x(), 480.0 - o.y()}) >= 5.0;
    EXPECT_EQ(view.IsInterior(q, 5.0), expected) << back;
    interior += expected;
  }
  EXPECT_GT(interior, 10);
  EXPECT_LT(interior, 55);
  Eigen::Vector2d c = corner, d = corner + Eigen::Vector2d(3.0, 0.0);
  EXPECT_FALSE(view.ClipToValid(&c, &d));
  Eigen::Vector2d e = centre, f = centre + Eigen::Vector2d(50.0, 20.0);
  ASSERT_TRUE(view.ClipToValid(&e, &f));
  EXPECT_EQ(f, centre + Eigen::Vector2d(50.0, 20.0));  // wholly valid: unchanged
}

}  // namespace
}  // namespace plucker::opencv
