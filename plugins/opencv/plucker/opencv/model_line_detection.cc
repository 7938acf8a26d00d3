#include "plucker/opencv/model_line_detection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numeric>

#include "plucker/base/parallel_for.h"
#include "plucker/opencv/edge_samples.h"
#include "plucker/opencv/image_file.h"
#include "plucker/opencv/lbd_descriptors.h"
#include "plucker/opencv/subpixel_refinement.h"

namespace plucker::opencv {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Segments that run within this many pixels of the edge of the image over their whole length are the
// edge of the frame (scanned images such as VGG's have a dark border), not lines of the scene.
constexpr double kFrameMarginPx = 5.0;

bool RunsAlongTheFrame(const DetectionView& view, const ImageSegment& segment) {
  const int samples = std::max(2, static_cast<int>(std::ceil(segment.Length())));
  for (int k = 0; k <= samples; ++k) {
    if (view.IsInterior(segment.p1 + (segment.p2 - segment.p1) * (static_cast<double>(k) / samples), kFrameMarginPx)) {
      return false;
    }
  }
  return true;
}

// The segment's edge samples found on the canvas, in the model's raw pixels: those where the canvas
// shows the image and that map to finite points.
std::vector<Eigen::Vector2d> SamplesInModel(const cv::Mat& canvas, const DetectionView& view,
                                            const ImageSegment& segment, int count) {
  std::vector<Eigen::Vector2d> in_model;
  for (const Eigen::Vector2d& sample : SampleSegmentEdge(canvas, segment, count)) {
    if (!view.IsValid(sample)) continue;
    const Eigen::Vector2d p = view.ToModel(sample);
    if (p.allFinite()) in_model.push_back(p);
  }
  return in_model;
}

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Detection views are built once per camera (per image for images with an image map), on first use.
class ViewCache {
 public:
  ViewCache(const colmap::ImageMaps& maps, int max_image_size) : maps_(maps), max_image_size_(max_image_size) {}

  std::shared_ptr<const DetectionView> Get(const colmap::Camera& camera, colmap::image_t image_id) {
    const auto map = maps_.find(image_id);
    const Key key{camera.camera_id, map == maps_.end() ? -1 : static_cast<int64_t>(image_id)};
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<const DetectionView>& view = views_[key];
    if (view == nullptr) {
      view = std::make_shared<DetectionView>(camera, map == maps_.end() ? nullptr : &map->second, max_image_size_);
    }
    return view;
  }

 private:
  using Key = std::pair<colmap::camera_t, int64_t>;
  const colmap::ImageMaps& maps_;
  const int max_image_size_;
  std::mutex mutex_;
  std::map<Key, std::shared_ptr<const DetectionView>> views_;
};

}  // namespace

bool DetectImageLines(const cv::Mat& original, const DetectionView& view, const LineDetectionOptions& options,
                      std::vector<ImageSegment>* segments, std::vector<colmap::LineDescriptor>* descriptors,
                      std::string* error, SegmentSamples* samples) {
  const LineDetectorInfo* detector = FindLineDetector(options.detector);
  const cv::Mat canvas = view.Render(original);
  // Segments in the canvas, with their length in full-resolution pinhole pixels.
  struct Candidate {
    ImageSegment canvas;
    ImageSegment model;
    double length = 0.0;
  };
  std::vector<Candidate> candidates;
  for (ImageSegment segment : detector->detect(canvas)) {
    if (!segment.p1.allFinite() || !segment.p2.allFinite()) continue;
    if (!view.ClipToValid(&segment.p1, &segment.p2) || RunsAlongTheFrame(view, segment)) continue;
    OrientSegment(canvas, &segment);
    if (options.subpixel) RefineSegmentToSubpixel(canvas, &segment);
    if (options.edge_samples > 0) PutEndpointsOnEdge(canvas, &segment);
    const double length = (view.ToPinhole(segment.p2) - view.ToPinhole(segment.p1)).norm();
    if (!(length >= options.min_length_px) || !(length > 0.0)) continue;
    const ImageSegment in_model{view.ToModel(segment.p1), view.ToModel(segment.p2)};
    if (!in_model.p1.allFinite() || !in_model.p2.allFinite()) continue;
    candidates.push_back({segment, in_model, length});
  }
  // Longest first; ties keep the detector's order, so the order is a function of the image alone.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.length > b.length; });
  if (options.max_segments > 0 && candidates.size() > static_cast<size_t>(options.max_segments)) {
    candidates.resize(static_cast<size_t>(options.max_segments));
  }
  std::vector<ImageSegment> in_canvas;
  in_canvas.reserve(candidates.size());
  for (const Candidate& c : candidates) in_canvas.push_back(c.canvas);
  if (descriptors != nullptr && !ComputeLbdDescriptors(canvas, in_canvas, descriptors, error)) return false;
  segments->clear();
  segments->reserve(candidates.size());
  for (const Candidate& c : candidates) segments->push_back(c.model);
  if (samples != nullptr) {
    samples->assign(candidates.size(), {});
    if (options.edge_samples > 0) {
      for (size_t k = 0; k < candidates.size(); ++k)
        (*samples)[k] = SamplesInModel(canvas, view, candidates[k].canvas, options.edge_samples);
    }
  }
  return true;
}

Status CheckLineDetectionOptions(const LineDetectionOptions& options) {
  if (FindLineDetector(options.detector) == nullptr) {
    return Status::Error("unknown line detector '" + options.detector + "' (" + LineDetectorNames() + ")");
  }
  if (!(options.min_length_px >= 0.0) || !std::isfinite(options.min_length_px)) {
    return Status::Error("the minimum segment length must be a finite number of pixels >= 0");
  }
  if (options.max_segments < 0) return Status::Error("the maximum number of segments must be >= 0");
  if (options.max_image_size < 0) return Status::Error("the maximum image size must be >= 0");
  if (options.edge_samples < 0 || options.edge_samples > kMaxEdgeSamples) {
    return Status::Error("the number of edge samples per segment must be 0 to " + std::to_string(kMaxEdgeSamples));
  }
  return Status::Ok();
}

ShippedImage ShipModelImage(const colmap::Camera& camera, const colmap::Image& image, const std::string& images_dir,
                            const LineDetectionOptions& options) {
  ImageReadOptions read = CameraImageReadOptions(camera);
  read.max_pixels = options.max_image_pixels;
  ShippedImage shipped;
  shipped.read = ReadImageFileBytes((fs::path(images_dir) / image.name).string(), read, &shipped.bytes);
  return shipped;
}

ImageDetection DetectModelImage(const colmap::Camera& camera, const colmap::Image& image, const DetectionView& view,
                                const std::string& images_dir, const LineDetectionOptions& options,
                                const ShippedImage* shipped) {
  const Clock::time_point start = Clock::now();
  ImageDetection result;
  result.report.image_id = image.image_id;
  const std::string path = (fs::path(images_dir) / image.name).string();
  const std::string what = path + " (image " + std::to_string(image.image_id) + ")";
  ImageReadOptions read = CameraImageReadOptions(camera);
  read.max_pixels = options.max_image_pixels;
  cv::Mat original;
  const Status status = shipped == nullptr    ? ReadImageFile(path, read, &original)
                        : !shipped->read.ok() ? shipped->read
                                              : DecodeImageFileBytes(shipped->bytes, read, &original);
  if (!status.ok()) {
    result.report.skipped = what + ": " + status.message();
    return result;
  }
  std::string error;
  if (!DetectImageLines(original, view, options, &result.segments,
                        options.compute_descriptors ? &result.descriptors : nullptr, &error,
                        options.edge_samples > 0 ? &result.samples : nullptr)) {
    result.segments.clear();
    result.descriptors.clear();
    result.samples.clear();
    result.report.skipped = what + ": " + error;
    return result;
  }
  result.report.segments = static_cast<int>(result.segments.size());
  result.report.milliseconds = MillisecondsSince(start);
  return result;
}

Status CollectModelLines(const std::vector<ImageDetection>& images, const std::string& images_dir,
                         const LineDetectionOptions& options, ModelLines* lines, LineDetectionReport* report) {
  LineDetectionReport out_report;
  ModelLines out;
  for (const ImageDetection& result : images) {
    out_report.images.push_back(result.report);
    if (!result.report.skipped.empty()) {
      ++out_report.images_skipped;
      continue;
    }
    ++out_report.images_detected;
    const colmap::image_t image_id = result.report.image_id;
    for (size_t k = 0; k < result.segments.size(); ++k) {
      colmap::LineSegment2D segment;
      segment.image_id = image_id;
      segment.segment_id = static_cast<colmap::segment_t>(k);
      segment.p1 = result.segments[k].p1;
      segment.p2 = result.segments[k].p2;
      if (k < result.samples.size()) segment.samples = result.samples[k];
      out.segments2D.emplace(std::make_pair(image_id, segment.segment_id), segment);
      if (options.compute_descriptors) out.descriptors[image_id][segment.segment_id] = result.descriptors[k];
    }
    out_report.segments += result.segments.size();
  }
  *report = out_report;
  if (out_report.images_detected == 0 && !images.empty()) {
    return Status::Error("no image of the model could be used from " + images_dir +
                         " (first: " + out_report.images.front().skipped + ")");
  }
  *lines = std::move(out);
  return Status::Ok();
}

Status DetectModelLines(const colmap::Reconstruction& model, const std::string& images_dir,
                        const colmap::ImageMaps& maps, const LineDetectionOptions& options, ModelLines* lines,
                        LineDetectionReport* report, const std::function<void(int done, int total)>& progress) {
  const Clock::time_point start = Clock::now();
  Status status = CheckLineDetectionOptions(options);
  if (!status.ok()) return status;
  std::error_code ec;
  if (!fs::is_directory(images_dir, ec)) {
    return Status::Error(images_dir + ": the images directory does not exist (or is not a directory)");
  }
  std::vector<const colmap::Image*> images;
  for (const auto& [id, image] : model.images) images.push_back(&image);
  std::vector<ImageDetection> results(images.size());
  ViewCache views(maps, options.max_image_size);

  // One image per item: images cost alike, and progress counts images.
  ParallelFor(
      static_cast<int>(images.size()), options.num_threads,
      [&](int i) {
        const colmap::Camera& camera = model.cameras.at(images[i]->camera_id);
        results[i] = DetectModelImage(camera, *images[i], *views.Get(camera, images[i]->image_id), images_dir, options);
      },
      progress);
  status = CollectModelLines(results, images_dir, options, lines, report);
  report->seconds = MillisecondsSince(start) / 1000.0;
  return status;
}

}  // namespace plucker::opencv
