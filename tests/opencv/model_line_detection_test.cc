#include "plucker/opencv/model_line_detection.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/model/model_views.h"
#include "plucker/opencv/edge_samples.h"
#include "plucker/opencv/opencv_threads.h"
#include "support/colmap_test_util.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

namespace fs = std::filesystem;
using colmap::testing::ScratchDirectory;

constexpr int kWidth = 480, kHeight = 360;

// Three nested rectangles of different grey levels, straight in the pinhole image of every camera:
// 12 edges whose lines are known exactly.
const std::vector<testing::GreyRectangle> kRects = {
    {60.3, 50.6, 420.2, 310.4, 90}, {120.7, 100.2, 360.5, 260.9, 170}, {200.4, 150.8, 290.1, 210.3, 240}};

struct TrueEdge {
  Eigen::Vector2d a, b;
};
std::vector<TrueEdge> TrueEdges() {
  std::vector<TrueEdge> edges;
  for (const testing::GreyRectangle& r : kRects) {
    const Eigen::Vector2d c00(r.x0, r.y0), c10(r.x1, r.y0), c11(r.x1, r.y1), c01(r.x0, r.y1);
    edges.push_back({c00, c10});
    edges.push_back({c10, c11});
    edges.push_back({c11, c01});
    edges.push_back({c01, c00});
  }
  return edges;
}

// Renders the scene as `camera` sees it through its distortion, in the original image's pixels
// (model = A · original when `map` is given).
cv::Mat RenderScene(const colmap::Camera& camera, const colmap::ImageMap* map = nullptr) {
  auto to_pinhole = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d raw =
        map ? Eigen::Vector2d(map->model_from_original.leftCols<2>() * original + map->model_from_original.col(2))
            : original;
    return model::ToPinholeImage(camera, raw);
  };
  return testing::RenderGreyRectanglesThrough(testing::MapPixelCorners(kWidth, kHeight, to_pinhole), kRects);
}

colmap::Camera MakeCamera(colmap::camera_t id, int model_id, std::vector<double> params) {
  colmap::Camera camera;
  camera.camera_id = id;
  camera.model_id = model_id;
  camera.width = kWidth;
  camera.height = kHeight;
  camera.params = std::move(params);
  return camera;
}

colmap::ImageMap SkewMap() {
  colmap::ImageMap map;
  map.model_from_original << 1.0, -0.015, 0.0, 0.0, 1.0, 0.0;
  return map;
}

// A model without points (detection does not need them): PINHOLE, SIMPLE_RADIAL with strong barrel
// distortion, OPENCV, and a PINHOLE image with a skew map (as import-vgg writes). Images as PNG, one in
// a subfolder and one as JPEG, found by name.
class ModelLineDetection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ScratchDirectory needs a running test; the suite's images are shared by all tests.
    dir_ = new fs::path(fs::temp_directory_path() / ("plucker_model_line_detection_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    model_ = new colmap::Reconstruction();
    maps_ = new colmap::ImageMaps();
    colmap::Reconstruction& model = *model_;
    model.cameras[1] = MakeCamera(1, colmap::PinholeCameraModel::kModelId, {400.0, 410.0, 240.0, 180.0});
    model.cameras[2] = MakeCamera(2, colmap::SimpleRadialCameraModel::kModelId, {400.0, 240.0, 180.0, -0.25});
    model.cameras[3] =
        MakeCamera(3, colmap::OpenCVCameraModel::kModelId, {400.0, 410.0, 241.0, 179.0, 0.1, -0.05, 0.001, -0.002});
    const std::vector<std::tuple<colmap::image_t, colmap::camera_t, std::string>> images = {
        {1, 1, "a.png"}, {2, 2, "sub/b.png"}, {5, 3, "c.png"}, {7, 1, "d.jpg"}, {9, 1, "skewed.png"}};
    fs::create_directories(File("images/sub"));
    (*maps_)[9] = SkewMap();
    for (const auto& [id, camera_id, name] : images) {
      colmap::Image image;
      image.image_id = id;
      image.camera_id = camera_id;
      image.name = name;
      model.images[id] = image;
      const auto map = maps_->find(id);
      cv::imwrite(File("images/" + name),
                  RenderScene(model.cameras[camera_id], map == maps_->end() ? nullptr : &map->second));
    }
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(*dir_, ignored);
    delete dir_;
    delete model_;
    delete maps_;
  }

  static std::string File(const std::string& name) { return (*dir_ / name).string(); }
  static std::string Images() { return File("images"); }

  static ModelLines Detect(const LineDetectionOptions& options, LineDetectionReport* report = nullptr) {
    ModelLines lines;
    LineDetectionReport local;
    const Status status = DetectModelLines(*model_, Images(), *maps_, options, &lines, report ? report : &local);
    EXPECT_TRUE(status.ok()) << status.message();
    return lines;
  }

  static fs::path* dir_;
  static colmap::Reconstruction* model_;
  static colmap::ImageMaps* maps_;
};
fs::path* ModelLineDetection::dir_ = nullptr;
colmap::Reconstruction* ModelLineDetection::model_ = nullptr;
colmap::ImageMaps* ModelLineDetection::maps_ = nullptr;

// Every detected segment, taken to the pinhole image by plucker's own ToPinholeImage, lies on one of
// the scene's straight edges, and every edge is found: distortion, skew maps and the pixel convention
// are all undone exactly.
TEST_F(ModelLineDetection, SegmentsLieOnTheTrueEdgesInThePinholeImage) {
  // (distance to the edge line in px, fraction of edges found) per detector, see line_detectors.h.
  // EDLines, which does not join the pieces of an edge here, may cut a short edge (60 px) near a corner
  // into a piece below the 20 px minimum and one that covers 74 % of it.
  const std::map<std::string, std::pair<double, double>> bounds = {
      {"lsd", {0.3, 1.0}}, {"fld", {0.7, 1.0}}, {"edlines", {0.7, 11.0 / 12.0}}};
  const std::vector<TrueEdge> edges = TrueEdges();
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (int max_image_size : {0, 240}) {
      LineDetectionOptions options;
      options.detector = detector.name;
      options.max_image_size = max_image_size;
      const ModelLines lines = Detect(options);
      const double scale = max_image_size == 0 ? 1.0 : 2.0;  // pixels of the full image per detection pixel
      for (const auto& [image_id, image] : model_->images) {
        SCOPED_TRACE(std::string(detector.name) + " " + image.name + " max " + std::to_string(max_image_size));
        const colmap::Camera& camera = model_->cameras.at(image.camera_id);
        std::vector<std::vector<std::pair<double, double>>> pieces(edges.size());  // covered parts of each edge
        int segments = 0;
        for (auto it = lines.segments2D.lower_bound({image_id, 0});
             it != lines.segments2D.end() && it->first.first == image_id; ++it, ++segments) {
          const Eigen::Vector2d a = model::ToPinholeImage(camera, it->second.p1);
          const Eigen::Vector2d b = model::ToPinholeImage(camera, it->second.p2);
          double best = 1e9;
          size_t best_edge = 0;
          for (size_t e = 0; e < edges.size(); ++e) {
            const double d = std::max(testing::DistanceToLine(a, edges[e].a, edges[e].b),
                                      testing::DistanceToLine(b, edges[e].a, edges[e].b));
            if (d < best) {
              best = d;
              best_edge = e;
            }
          }
          EXPECT_LT(best, bounds.at(detector.name).first * scale) << "segment " << it->first.second;
          const Eigen::Vector2d d = (edges[best_edge].b - edges[best_edge].a).normalized();
          const double length = (edges[best_edge].b - edges[best_edge].a).norm();
          const double t0 =
              std::clamp(std::min(d.dot(a - edges[best_edge].a), d.dot(b - edges[best_edge].a)), 0.0, length);
          const double t1 =
              std::clamp(std::max(d.dot(a - edges[best_edge].a), d.dot(b - edges[best_edge].a)), 0.0, length);
          pieces[best_edge].push_back({t0 / length, t1 / length});
        }
        EXPECT_GE(segments, 12);
        // An edge is found when the segments on it cover 80 % of it (a detector may split an edge).
        int found = 0;
        for (std::vector<std::pair<double, double>>& parts : pieces) {
          std::sort(parts.begin(), parts.end());
          double covered = 0.0, reach = 0.0;
          for (const auto& [from, to] : parts) {
            covered += std::max(0.0, to - std::max(from, reach));
            reach = std::max(reach, to);
          }
          found += covered >= 0.8;
        }
        EXPECT_GE(found, bounds.at(detector.name).second * edges.size());
      }
    }
  }
}

TEST_F(ModelLineDetection, SegmentsAreNumberedLongestFirstWithOneDescriptorEach) {
  LineDetectionReport report;
  const ModelLines lines = Detect({}, &report);
  EXPECT_EQ(report.images_detected, 5);
  EXPECT_EQ(report.images_skipped, 0);
  EXPECT_EQ(report.segments, lines.segments2D.size());
  ASSERT_EQ(report.images.size(), 5u);
  colmap::Reconstruction with_lines = *model_;
  with_lines.segments2D = lines.segments2D;
  EXPECT_TRUE(colmap::CheckLineDescriptors(with_lines, lines.descriptors).ok());
  EXPECT_TRUE(colmap::ValidateReconstruction(with_lines).ok());
  for (const ImageDetectionReport& image : report.images) {
    double previous = 1e9;
    colmap::segment_t expected_id = 0;
    for (auto it = lines.segments2D.lower_bound({image.image_id, 0});
         it != lines.segments2D.end() && it->first.first == image.image_id; ++it, ++expected_id) {
      EXPECT_EQ(it->first.second, expected_id);
      EXPECT_EQ(it->second.segment_id, expected_id);
      EXPECT_FALSE(it->second.HasLine3D());
      const colmap::Camera& camera = model_->cameras.at(model_->images.at(image.image_id).camera_id);
      const double length =
          (model::ToPinholeImage(camera, it->second.p2) - model::ToPinholeImage(camera, it->second.p1)).norm();
      EXPECT_GE(length, 20.0);  // the default minimum
      EXPECT_LE(length, previous + 1e-9);
      previous = length;
    }
    EXPECT_EQ(static_cast<int>(expected_id), image.segments);
  }
}

// --max-segments keeps the longest (the first of the unlimited run), --min-length drops the short.
TEST_F(ModelLineDetection, MaxSegmentsAndMinLength) {
  const ModelLines all = Detect({});
  LineDetectionOptions options;
  options.max_segments = 5;
  const ModelLines five = Detect(options);
  options.max_segments = 0;
  options.min_length_px = 150.0;
  const ModelLines long_ones = Detect(options);
  for (const auto& [image_id, image] : model_->images) {
    const colmap::Camera& camera = model_->cameras.at(image.camera_id);
    size_t n_all = 0, n_five = 0, n_long = 0;
    for (const auto& [key, segment] : all.segments2D) {
      if (key.first != image_id) continue;
      ++n_all;
      const auto in_five = five.segments2D.find(key);
      if (key.second < 5) {
        ASSERT_NE(in_five, five.segments2D.end());
        EXPECT_EQ(in_five->second, segment);
        EXPECT_EQ(five.descriptors.at(image_id).at(key.second), all.descriptors.at(image_id).at(key.second));
        ++n_five;
      } else {
        EXPECT_EQ(in_five, five.segments2D.end());
      }
      const double length =
          (model::ToPinholeImage(camera, segment.p2) - model::ToPinholeImage(camera, segment.p1)).norm();
      const auto in_long = long_ones.segments2D.find(key);
      if (length >= 150.0) {
        ASSERT_NE(in_long, long_ones.segments2D.end());
        EXPECT_EQ(in_long->second, segment);
        ++n_long;
      } else {
        EXPECT_EQ(in_long, long_ones.segments2D.end());
      }
    }
    EXPECT_GT(n_all, 5u);
    EXPECT_EQ(n_five, 5u);
    EXPECT_GT(n_long, 0u);
    EXPECT_LT(n_long, n_all);
  }
}

TEST_F(ModelLineDetection, OutputDoesNotDependOnTheNumberOfThreads) {
  for (const LineDetectorInfo& detector : LineDetectors()) {
    LineDetectionOptions options;
    options.detector = detector.name;
    options.num_threads = 1;
    const ModelLines one = Detect(options);
    for (int threads : {2, 3, 8}) {
      options.num_threads = threads;
      const ModelLines many = Detect(options);
      EXPECT_TRUE(many.segments2D == one.segments2D) << detector.name << " with " << threads << " threads";
      EXPECT_TRUE(many.descriptors == one.descriptors) << detector.name << " with " << threads << " threads";
    }
  }
}

// OpenCV's own thread pool (opencv_threads.h; a Dask worker sets 1) changes nothing either: the same
// segments and descriptors with its loops on the calling thread as on every core, through a resized and
// remapped canvas (max_image_size) as through the original.
TEST_F(ModelLineDetection, OutputDoesNotDependOnOpenCvsThreads) {
  const int default_threads = OpenCvThreads();
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (int max_image_size : {0, 400}) {
      LineDetectionOptions options;
      options.detector = detector.name;
      options.max_image_size = max_image_size;
      options.num_threads = 1;
      SetOpenCvThreads(1);
      ASSERT_EQ(OpenCvThreads(), 1);
      const ModelLines one = Detect(options);
      SetOpenCvThreads(0);
      ASSERT_EQ(OpenCvThreads(), default_threads);
      const ModelLines all = Detect(options);
      EXPECT_FALSE(one.segments2D.empty());
      EXPECT_TRUE(one.segments2D == all.segments2D) << detector.name << " at " << max_image_size;
      EXPECT_TRUE(one.descriptors == all.descriptors) << detector.name << " at " << max_image_size;
    }
  }
}

// Progress comes from the calling thread only (parallel_for.h: so that a Python callback never runs on
// a worker), counts up, and ends at every image. On one thread it counts every image; on more, the
// calling thread reports what it sees done when it finishes an item of its own.
TEST_F(ModelLineDetection, ProgressCountsUpToEveryImageFromTheCallingThread) {
  for (int threads : {1, 3}) {
    std::vector<int> done;
    ModelLines lines;
    LineDetectionReport report;
    LineDetectionOptions options;
    options.num_threads = threads;
    const std::thread::id caller = std::this_thread::get_id();
    ASSERT_TRUE(DetectModelLines(*model_, Images(), *maps_, options, &lines, &report, [&](int d, int total) {
                  done.push_back(d);
                  EXPECT_EQ(total, 5);
                  EXPECT_EQ(std::this_thread::get_id(), caller);
                }).ok());
    if (threads == 1) {
      EXPECT_EQ(done, (std::vector<int>{1, 2, 3, 4, 5}));
    } else {
      ASSERT_FALSE(done.empty());
      EXPECT_TRUE(std::is_sorted(done.begin(), done.end())) << threads << " threads";
      EXPECT_EQ(done.back(), 5);
    }
  }
}

// Images that are missing, do not decode or have the wrong size are named and skipped; the rest completes.
TEST_F(ModelLineDetection, BadImagesAreNamedAndSkipped) {
  const ScratchDirectory bad;
  fs::create_directories(bad.File("images/sub"));
  fs::copy_file(File("images/a.png"), bad.File("images/a.png"));
  fs::copy_file(File("images/skewed.png"), bad.File("images/skewed.png"));
  colmap::testing::WriteFile(bad.File("images/sub/b.png"), "this is not a PNG");
  cv::imwrite(bad.File("images/c.png"), cv::Mat(80, 100, CV_8U, cv::Scalar(7)));
  // d.jpg is missing.
  ModelLines lines;
  LineDetectionReport report;
  const Status status = DetectModelLines(*model_, bad.File("images"), *maps_, {}, &lines, &report);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(report.images_detected, 2);
  EXPECT_EQ(report.images_skipped, 3);
  std::map<colmap::image_t, std::string> skipped;
  for (const ImageDetectionReport& image : report.images) skipped[image.image_id] = image.skipped;
  EXPECT_EQ(skipped[1], "");
  EXPECT_EQ(skipped[2], bad.File("images") + "/sub/b.png (image 2): OpenCV cannot decode it");
  EXPECT_EQ(skipped[5],
            bad.File("images") + "/c.png (image 5): its header says 100 x 80 px, but its camera 3 is 480 x 360 px");
  EXPECT_EQ(skipped[7], bad.File("images") + "/d.jpg (image 7): no such file");
  EXPECT_EQ(skipped[9], "");
  for (const auto& [key, segment] : lines.segments2D) EXPECT_TRUE(key.first == 1 || key.first == 9);
  EXPECT_GT(lines.segments2D.size(), 20u);
  EXPECT_EQ(lines.descriptors.size(), 2u);
}

TEST_F(ModelLineDetection, RefusesBadOptionsAndMissingImageFolders) {
  ModelLines lines;
  LineDetectionReport report;
  auto message = [&](const std::string& images, const LineDetectionOptions& options) {
    const Status status = DetectModelLines(*model_, images, *maps_, options, &lines, &report);
    EXPECT_FALSE(status.ok());
    return status.message();
  };
  EXPECT_EQ(message(File("no_images"), {}),
            File("no_images") + ": the images directory does not exist (or is not a directory)");
  const ScratchDirectory empty;
  EXPECT_EQ(message(empty.path(), {}), "no image of the model could be used from " + empty.path() +
                                           " (first: " + empty.path() + "/a.png (image 1): no such file)");
  LineDetectionOptions options;
  options.detector = "hough";
  EXPECT_EQ(message(Images(), options), "unknown line detector 'hough' (lsd|fld|edlines)");
  options = {};
  options.min_length_px = -1.0;
  EXPECT_NE(message(Images(), options).find("minimum segment length"), std::string::npos);
  options = {};
  options.max_segments = -3;
  EXPECT_NE(message(Images(), options).find("maximum number of segments"), std::string::npos);
  options = {};
  options.max_image_size = -1;
  EXPECT_NE(message(Images(), options).find("maximum image size"), std::string::npos);
  EXPECT_TRUE(lines.segments2D.empty());
}

// A scanned image's dark frame (VGG's images have one) is not a line of the scene.
TEST_F(ModelLineDetection, TheEdgeOfTheFrameIsNotASegment) {
  const ScratchDirectory dir;
  fs::create_directories(dir.File("images"));
  colmap::Reconstruction model;
  model.cameras[1] = model_->cameras.at(1);
  model.cameras[2] = model_->cameras.at(2);
  for (colmap::image_t id : {1u, 2u}) {
    colmap::Image image;
    image.image_id = id;
    image.camera_id = id;
    image.name = "framed" + std::to_string(id) + ".png";
    model.images[id] = image;
    cv::Mat framed = RenderScene(model.cameras.at(id));
    framed(cv::Rect(0, 0, kWidth, kHeight)).setTo(cv::Scalar(160));  // a bright background ...
    cv::Mat scene = RenderScene(model.cameras.at(id));
    scene(cv::Rect(40, 40, kWidth - 80, kHeight - 80)).copyTo(framed(cv::Rect(40, 40, kWidth - 80, kHeight - 80)));
    cv::rectangle(framed, cv::Rect(0, 0, kWidth, kHeight), cv::Scalar(0), 3);  // ... in a 3 px black frame
    cv::imwrite(dir.File("images/" + image.name), framed);
  }
  for (const LineDetectorInfo& detector : LineDetectors()) {
    LineDetectionOptions options;
    options.detector = detector.name;
    ModelLines lines;
    LineDetectionReport report;
    ASSERT_TRUE(DetectModelLines(model, dir.File("images"), {}, options, &lines, &report).ok());
    int near_frame = 0;
    for (const auto& [key, segment] : lines.segments2D) {
      const colmap::Camera& camera = model.cameras.at(key.first);
      auto near = [&](const Eigen::Vector2d& p) {
        return std::min({p.x(), p.y(), camera.width - p.x(), camera.height - p.y()}) < 8.0;
      };
      near_frame += near(segment.p1) && near(segment.p2);
    }
    EXPECT_GT(lines.segments2D.size(), 10u) << detector.name;
    EXPECT_EQ(near_frame, 0) << detector.name;
  }
}

TEST_F(ModelLineDetection, WithoutDescriptorsOnlySegments) {
  LineDetectionOptions options;
  options.compute_descriptors = false;
  const ModelLines lines = Detect(options);
  EXPECT_TRUE(lines.descriptors.empty());
  EXPECT_TRUE(lines.segments2D == Detect({}).segments2D);
}

}  // namespace
}  // namespace plucker::opencv

namespace plucker::opencv {
namespace {

// The segment's true edge: the one of TrueEdges nearest to both its endpoints in `camera`'s pinhole
// image, and the larger of the two distances.
std::pair<TrueEdge, double> NearestTrueEdge(const colmap::Camera& camera, const colmap::LineSegment2D& segment) {
  const Eigen::Vector2d a = model::ToPinholeImage(camera, segment.p1), b = model::ToPinholeImage(camera, segment.p2);
  std::pair<TrueEdge, double> best{TrueEdge{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, 1e9};
  for (const TrueEdge& edge : TrueEdges()) {
    const double d = std::max(testing::DistanceToLine(a, edge.a, edge.b), testing::DistanceToLine(b, edge.a, edge.b));
    if (d < best.second) best = {edge, d};
  }
  return best;
}

// With the model's own cameras, every edge sample (in the model's raw pixels, through distortion and
// skew maps) lies on its segment's true edge in the pinhole image, and the endpoints, put on the edge with
// the samples, lie nearer it than the detector's own (EDLines puts axis-aligned edges on the nearest
// pixel centre), each within 1 px of one of them.
TEST_F(ModelLineDetection, EdgeSamplesLieOnTheTrueEdges) {
  LineDetectionOptions options;
  options.edge_samples = 4;
  const ModelLines lines = Detect(options);
  const ModelLines plain = Detect({});
  ASSERT_EQ(lines.segments2D.size(), plain.segments2D.size());
  EXPECT_EQ(lines.descriptors.size(), plain.descriptors.size());
  size_t samples = 0;
  double endpoint_error = 0.0, plain_error = 0.0;
  auto error_of = [&](const colmap::LineSegment2D& segment, const colmap::Camera& camera) {
    const TrueEdge edge = NearestTrueEdge(camera, segment).first;
    return testing::DistanceToLine(model::ToPinholeImage(camera, segment.p1), edge.a, edge.b) +
           testing::DistanceToLine(model::ToPinholeImage(camera, segment.p2), edge.a, edge.b);
  };
  for (const auto& [key, segment] : lines.segments2D) {
    const colmap::Camera& camera = model_->cameras.at(model_->images.at(key.first).camera_id);
    const auto [edge, endpoints] = NearestTrueEdge(camera, segment);
    ASSERT_LT(endpoints, 0.7);
    EXPECT_LE(segment.samples.size(), 4u);
    for (const Eigen::Vector2d& p : segment.samples) {
      EXPECT_LT(testing::DistanceToLine(model::ToPinholeImage(camera, p), edge.a, edge.b), 0.3)
          << "segment " << key.first << "/" << key.second;
    }
    samples += segment.samples.size();
    double nearest = 1e9;  // the plain detection's segment with the same ends
    for (auto it = plain.segments2D.lower_bound({key.first, 0});
         it != plain.segments2D.end() && it->first.first == key.first; ++it) {
      nearest = std::min(nearest, std::max((it->second.p1 - segment.p1).norm(), (it->second.p2 - segment.p2).norm()));
    }
    EXPECT_LE(nearest, 1.0 + 1e-9) << "segment " << key.first << "/" << key.second;
    endpoint_error += error_of(segment, camera);
  }
  for (const auto& [key, segment] : plain.segments2D) {
    plain_error += error_of(segment, model_->cameras.at(model_->images.at(key.first).camera_id));
  }
  std::printf("mean endpoint distance from the true edges: %.3f px as detected, %.3f px on the edge\n",
              plain_error / (2 * plain.segments2D.size()), endpoint_error / (2 * lines.segments2D.size()));
  EXPECT_LT(endpoint_error, 0.5 * plain_error);
  // Most segments have all their samples (a short one on a corner may lose one).
  EXPECT_GT(samples, 3.5 * lines.segments2D.size());
  options.edge_samples = kMaxEdgeSamples + 1;
  ModelLines refused;
  LineDetectionReport report;
  const Status status = DetectModelLines(*model_, Images(), *maps_, options, &refused, &report);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("edge samples"), std::string::npos) << status.message();
}

// RMS distance of points to their total-least-squares line.
double StraightnessRms(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues()(0) / points.size());
}

// The samples are measured on the image, not on the segment: when the model's camera misses the lens's
// distortion (it says k = 0; the picture was taken with k = −0.1), the edges are curves in the image the
// detector sees and its segments are their chords, yet the samples lie on the true edges through the true
// camera. Undistorted by the true camera they are straight; by the model's they bend. That bend is what
// a bundle adjustment with free intrinsics fits k to (plumb-line calibration).
TEST(ModelLineDetectionSamples, FollowTheLensWhereTheModelMissesItsDistortion) {
  const colmap::Camera truth = MakeCamera(1, colmap::SimpleRadialCameraModel::kModelId, {400.0, 240.0, 180.0, -0.1});
  colmap::Camera assumed = truth;
  assumed.params[3] = 0.0;
  const cv::Mat image = RenderScene(truth);
  const DetectionView view(assumed, nullptr, 0);
  LineDetectionOptions options;
  options.edge_samples = 6;
  std::vector<ImageSegment> segments;
  SegmentSamples samples;
  std::string error;
  ASSERT_TRUE(DetectImageLines(image, view, options, &segments, nullptr, &error, &samples)) << error;
  ASSERT_EQ(samples.size(), segments.size());
  double bend_truth = 0.0, bend_assumed = 0.0;
  int bent = 0, sampled = 0;
  for (size_t k = 0; k < segments.size(); ++k) {
    if (samples[k].size() < 5) continue;
    ++sampled;
    std::vector<Eigen::Vector2d> by_truth, by_assumed;
    for (const Eigen::Vector2d& p : samples[k]) {
      by_truth.push_back(model::ToPinholeImage(truth, p));
      by_assumed.push_back(model::ToPinholeImage(assumed, p));
    }
    double nearest = 1e9;
    for (const TrueEdge& edge : TrueEdges()) {
      double farthest = 0.0;
      for (const Eigen::Vector2d& q : by_truth)
        farthest = std::max(farthest, testing::DistanceToLine(q, edge.a, edge.b));
      nearest = std::min(nearest, farthest);
    }
    EXPECT_LT(nearest, 0.15) << "segment " << k;
    const double truth_rms = StraightnessRms(by_truth), assumed_rms = StraightnessRms(by_assumed);
    bend_truth = std::max(bend_truth, truth_rms);
    bend_assumed = std::max(bend_assumed, assumed_rms);
    bent += assumed_rms > 2.0 * truth_rms;
  }
  EXPECT_GE(sampled, 8);
  EXPECT_LT(bend_truth, 0.05);
  EXPECT_GT(bend_assumed, 0.1);
  EXPECT_GT(bent, sampled / 2);
}

}  // namespace
}  // namespace plucker::opencv
