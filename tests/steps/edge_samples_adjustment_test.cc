// Plumb-line calibration end to end, on rendered images: a wall of rectangles photographed through a
// barrel lens (SIMPLE_RADIAL k = −0.08) from six known poses, a model whose camera says k = 0, segments
// detected with and without edge samples (plugins/opencv, edge_samples.h), tracks by the true edges, and
// the bundle adjustment with the poses held and the focal length and k free (plugins/ceres). The
// detector's own endpoints are chords' ends, off the curved edges (0.3 px on average), and they pull k
// towards 0 (measured: −0.0760); with samples, and the endpoints put on the edge with them, k comes to
// the truth (−0.0798). The test asks for k within 2 % of the truth, and at most half the error of the
// segments as detected.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/model/model_views.h"
#include "plucker/opencv/model_line_detection.h"
#include "support/synthetic_images.h"

namespace plucker {
namespace {

constexpr int kImageWidth = 480, kImageHeight = 360;
constexpr double kTrueK = -0.08;

// Rectangles on the wall Z = 0 (metres), each a grey level over the one before.
const std::vector<opencv::testing::GreyRectangle> kWall = {
    {-1.6, -1.1, 1.6, 1.1, 90}, {-0.9, -0.6, 0.9, 0.6, 170}, {-0.3, -0.2, 0.4, 0.25, 240}};

struct WallEdge {
  Eigen::Vector3d a, b;
};
std::vector<WallEdge> WallEdges() {
  std::vector<WallEdge> edges;
  for (const opencv::testing::GreyRectangle& r : kWall) {
    const Eigen::Vector3d c00(r.x0, r.y0, 0), c10(r.x1, r.y0, 0), c11(r.x1, r.y1, 0), c01(r.x0, r.y1, 0);
    edges.push_back({c00, c10});
    edges.push_back({c10, c11});
    edges.push_back({c11, c01});
    edges.push_back({c01, c00});
  }
  return edges;
}

colmap::Camera WallCamera(double k) {
  colmap::Camera camera;
  camera.camera_id = 1;
  camera.model_id = colmap::SimpleRadialCameraModel::kModelId;
  camera.width = kImageWidth;
  camera.height = kImageHeight;
  camera.params = {400.0, 240.0, 180.0, k};
  return camera;
}

// Six views from 3.2 m, each turned a few degrees towards the wall's middle.
std::vector<colmap::Rigid3d> WallPoses() {
  std::vector<colmap::Rigid3d> poses;
  for (const Eigen::Vector3d& centre :
       {Eigen::Vector3d(-0.4, -0.3, -3.2), Eigen::Vector3d(0.4, -0.3, -3.1), Eigen::Vector3d(-0.4, 0.3, -3.3),
        Eigen::Vector3d(0.4, 0.3, -3.2), Eigen::Vector3d(0.0, 0.0, -3.0), Eigen::Vector3d(0.2, -0.1, -3.4)}) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.04 * centre.x(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.04 * centre.y(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    colmap::Rigid3d pose;
    pose.rotation = Eigen::Quaterniond(R);
    pose.translation = -R * centre;
    poses.push_back(pose);
  }
  return poses;
}

// The view through the lens: every pixel corner's ray meets the wall; grey levels by coverage.
cv::Mat Photograph(const colmap::Camera& lens, const colmap::Rigid3d& pose) {
  const Eigen::Matrix3d R = pose.rotation.toRotationMatrix();
  const Eigen::Vector3d centre = -R.transpose() * pose.translation;
  auto on_wall = [&](const Eigen::Vector2d& raw) {
    const Eigen::Vector2d pinhole = model::ToPinholeImage(lens, raw);
    const Eigen::Vector3d ray = R.transpose() * Eigen::Vector3d((pinhole.x() - lens.params[1]) / lens.params[0],
                                                                (pinhole.y() - lens.params[2]) / lens.params[0], 1.0);
    const Eigen::Vector3d X = centre - (centre.z() / ray.z()) * ray;
    return Eigen::Vector2d(X.x(), X.y());
  };
  return opencv::testing::RenderGreyRectanglesThrough(
      opencv::testing::MapPixelCorners(kImageWidth, kImageHeight, on_wall), kWall);
}

// Each 3D edge's image through the lens in each view ([view][edge]): a dense polyline of the projected edge.
using EdgeImages = std::vector<std::vector<std::vector<Eigen::Vector2d>>>;
EdgeImages ProjectWallEdges() {
  const colmap::Camera lens = WallCamera(kTrueK);
  EdgeImages images;
  for (const colmap::Rigid3d& pose : WallPoses()) {
    images.emplace_back();
    for (const WallEdge& edge : WallEdges()) {
      std::vector<Eigen::Vector2d>& curve = images.back().emplace_back();
      for (int i = 0; i <= 2000; ++i) {
        curve.push_back(
            lens.ImgFromCam(pose.rotation * (edge.a + (edge.b - edge.a) * (i / 2000.0)) + pose.translation));
      }
    }
  }
  return images;
}

// A point's distance from a polyline: from its nearest vertex.
double DistanceToCurve(const std::vector<Eigen::Vector2d>& curve, const Eigen::Vector2d& p) {
  double nearest = 1e9;
  for (const Eigen::Vector2d& q : curve) nearest = std::min(nearest, (q - p).norm());
  return nearest;
}

// The model as a user would have it after detection and matching: the camera without its distortion,
// the true poses, the detected segments (with their edge samples) in tracks of the true edges, and the
// true 3D edges as the lines' starting point.
colmap::Reconstruction DetectedWall(int edge_samples, int* tracked) {
  const colmap::Camera lens = WallCamera(kTrueK);
  const colmap::Camera assumed = WallCamera(0.0);
  const std::vector<WallEdge> edges = WallEdges();
  const std::vector<colmap::Rigid3d> poses = WallPoses();
  const EdgeImages edge_images = ProjectWallEdges();
  colmap::Reconstruction model;
  model.cameras[1] = assumed;
  for (size_t e = 0; e < edges.size(); ++e) {
    colmap::Line3D& line = model.lines3D[e + 1];
    line.line3D_id = e + 1;
    line.p1 = edges[e].a;
    line.p2 = edges[e].b;
    line.line = PluckerLine::FromPoints(edges[e].a, edges[e].b).Normalized();
  }
  const opencv::DetectionView view(assumed, nullptr, 0);
  opencv::LineDetectionOptions options;
  options.edge_samples = edge_samples;
  *tracked = 0;
  for (size_t v = 0; v < poses.size(); ++v) {
    const colmap::image_t image_id = static_cast<colmap::image_t>(v + 1);
    colmap::Image& image = model.images[image_id];
    image.image_id = image_id;
    image.camera_id = 1;
    image.name = "wall" + std::to_string(v) + ".png";
    image.cam_from_world = poses[v];
    std::vector<opencv::ImageSegment> segments;
    opencv::SegmentSamples samples;
    std::string error;
    EXPECT_TRUE(
        opencv::DetectImageLines(Photograph(lens, poses[v]), view, options, &segments, nullptr, &error, &samples))
        << error;
    for (size_t k = 0; k < segments.size(); ++k) {
      colmap::LineSegment2D& segment = model.segments2D[{image_id, static_cast<colmap::segment_t>(k)}];
      segment = {image_id,       static_cast<colmap::segment_t>(k), segments[k].p1,
                 segments[k].p2, colmap::kInvalidLine3DId,          samples[k]};
      for (size_t e = 0; e < edges.size(); ++e) {
        const std::vector<Eigen::Vector2d>& curve = edge_images[v][e];
        if (std::max(DistanceToCurve(curve, segments[k].p1), DistanceToCurve(curve, segments[k].p2)) < 1.0) {
          segment.line3D_id = e + 1;
          model.lines3D.at(e + 1).track.push_back({image_id, segment.segment_id});
          ++*tracked;
          break;
        }
      }
    }
  }
  for (auto it = model.lines3D.begin(); it != model.lines3D.end();) {
    it = it->second.track.size() < 2 ? model.lines3D.erase(it) : std::next(it);
  }
  for (auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D() && model.lines3D.count(segment.line3D_id) == 0)
      segment.line3D_id = colmap::kInvalidLine3DId;
  }
  return model;
}

double AdjustedK(colmap::Reconstruction model, bool use_samples, BundleAdjustmentSummary* summary) {
  BundleAdjustmentOptions options;
  options.constant_poses = true;
  options.use_segment_samples = use_samples;
  options.function_tolerance = 1e-12;
  options.num_threads = 1;
  *summary = AdjustBundle(options, &model);
  EXPECT_TRUE(summary->ok) << summary->message;
  return model.cameras.at(1).params[3];
}

// The mean distance of the tracked segments' endpoints and samples from their true edge's image.
std::pair<double, double> DetectionErrors(const colmap::Reconstruction& model) {
  const EdgeImages edge_images = ProjectWallEdges();
  double endpoints = 0.0, samples = 0.0;
  int num_endpoints = 0, num_samples = 0;
  for (const auto& [key, segment] : model.segments2D) {
    if (!segment.HasLine3D()) continue;
    const std::vector<Eigen::Vector2d>& curve = edge_images[key.first - 1][segment.line3D_id - 1];
    for (const Eigen::Vector2d& p : {segment.p1, segment.p2}) {
      endpoints += DistanceToCurve(curve, p);
      ++num_endpoints;
    }
    for (const Eigen::Vector2d& p : segment.samples) {
      samples += DistanceToCurve(curve, p);
      ++num_samples;
    }
  }
  return {endpoints / std::max(1, num_endpoints), num_samples > 0 ? samples / num_samples : 0.0};
}

TEST(EdgeSamplesAdjustment, TheSamplesOfRenderedEdgesFindTheLens) {
  int tracked_plain = 0, tracked = 0;
  const colmap::Reconstruction plain = DetectedWall(0, &tracked_plain);
  const colmap::Reconstruction sampled = DetectedWall(6, &tracked);
  for (const colmap::Reconstruction* model : {&plain, &sampled}) {
    ASSERT_TRUE(colmap::ValidateReconstruction(*model).ok()) << colmap::ValidateReconstruction(*model).message();
    EXPECT_GE(model->lines3D.size(), 10u);
  }
  EXPECT_GE(tracked, 50);
  const auto [plain_endpoints, no_samples] = DetectionErrors(plain);
  const auto [endpoints, samples] = DetectionErrors(sampled);
  std::printf(
      "mean distance from the true edges: endpoints %.3f px as detected, %.3f px put on the edge; samples %.3f px\n",
      plain_endpoints, endpoints, samples);
  EXPECT_EQ(no_samples, 0.0);
  EXPECT_LT(samples, 0.1);
  EXPECT_LT(endpoints, 0.5 * plain_endpoints);
  BundleAdjustmentSummary summary_plain, summary_with, summary_without;
  const double k_plain = AdjustedK(plain, true, &summary_plain);
  const double k_with = AdjustedK(sampled, true, &summary_with);
  const double k_without = AdjustedK(sampled, false, &summary_without);
  std::printf("k: truth %+.4f; detected as is %+.5f; endpoints on the edge %+.5f, with %d edge samples %+.5f\n", kTrueK,
              k_plain, k_without, summary_with.num_segment_samples, k_with);
  EXPECT_EQ(summary_plain.num_segment_samples, 0);
  EXPECT_GT(summary_with.num_segment_samples, 3 * tracked);
  EXPECT_LT(std::abs(k_with - kTrueK), 0.5 * std::abs(k_plain - kTrueK));
  EXPECT_LT(std::abs(k_with - kTrueK), 0.02 * std::abs(kTrueK));
}

}  // namespace
}  // namespace plucker
