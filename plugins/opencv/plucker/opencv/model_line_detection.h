#pragma once

// Line segments and their LBD descriptors for every image of a COLMAP model: the detection half of
// `plucker detect-lines` (and of map-lines), one library call so that the CLI and other callers run
// the same code.
//
//   colmap::ImageMaps maps;  // image_maps.txt beside the model, if any
//   colmap::ReadImageMaps(model_dir, &maps);
//   opencv::ModelLines lines;
//   opencv::LineDetectionReport report;
//   Status status = opencv::DetectModelLines(model, "images/", maps, {}, &lines, &report);
//   model.segments2D = lines.segments2D;  // LINE3D_ID -1
//   model.lines3D.clear();
//   colmap::WriteModel(out_dir, model, colmap::ModelFormat::kText, &lines.descriptors);
//
// Per image: the image file is found by the image's NAME under `images_dir` (as COLMAP does; any
// format OpenCV decodes, read as 8-bit grey, EXIF orientation ignored as COLMAP ignores it) and must
// have its camera's width × height. Lines are detected in the camera's pinhole image (the original
// resampled through plucker's own camera model so that straight lines are straight; image_maps.txt
// applied; detection_view.h), clipped to where that image shows the original, dropped if they run
// along the edge of the frame (within 5 px of it over their whole length), oriented with the darker
// side on the left (lbd_descriptors.h), optionally refined to sub-pixel (subpixel_refinement.h),
// filtered by length, sorted longest first, optionally sampled along their edge (edge_samples.h) and numbered
// SEGMENT_ID 0, 1, … in that order, described with LBD on the image they were detected in, and their
// endpoints (and samples) mapped back to the model's raw pixels. A straight segment in the pinhole image is thus
// stored by its two endpoints in raw pixels, exactly what plucker's line residuals expect
// (ToPinholeImage of each endpoint gives the straight segment back).
//
// Images are read by ReadImageFile (image_file.h): those that are missing, not regular files, cut
// short, larger than max_image_pixels, do not decode or have the wrong size are reported (by file name,
// IMAGE_ID and reason) and skipped; the others complete. Output does not depend on the number of threads.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/opencv/detection_view.h"
#include "plucker/opencv/image_file.h"
#include "plucker/opencv/line_detectors.h"

namespace plucker::opencv {

struct LineDetectionOptions {
  std::string detector = kDefaultLineDetector;  // line_detectors.h
  // Shortest segment kept, in pixels of the pinhole image at full resolution.
  double min_length_px = 20.0;
  // Per image, keep only the longest this many (0: all).
  int max_segments = 0;
  // Detect on a copy whose longer side is at most this many pixels (0: full resolution); endpoints
  // are scaled back.
  int max_image_size = 0;
  // Images with more pixels than this (read from their header, before decoding) are skipped.
  uint64_t max_image_pixels = ImageReadOptions{}.max_pixels;
  bool compute_descriptors = true;
  // Move each segment onto the centre of its edge's intensity step (subpixel_refinement.h). Off by
  // default: exact on clean step edges, but no better on VGG's house (see plugins/opencv/README.md).
  bool subpixel = false;
  // Per segment, up to this many points of its edge strictly between the endpoints (edge_samples.h),
  // in the model's raw pixels (LineSegment2D::samples, lines2D_samples.txt): the curvature that a
  // distortion the model does not yet know gives the edge, for a bundle adjustment with free
  // intrinsics. With samples the endpoints, too, are put on the edge (PutEndpointsOnEdge, ≤ 1 px).
  // 0 (the default): none. At most kMaxEdgeSamples.
  int edge_samples = 0;
  // Images processed in parallel (0: one per hardware thread).
  int num_threads = 0;
};

struct ModelLines {
  std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::LineSegment2D> segments2D;
  colmap::LineDescriptors descriptors;  // one per segment, when compute_descriptors
};

struct ImageDetectionReport {
  colmap::image_t image_id = 0;
  int segments = 0;
  double milliseconds = 0.0;  // read + resample + detect + describe
  std::string skipped;        // why the image was skipped; empty if it was not
};

struct LineDetectionReport {
  std::vector<ImageDetectionReport> images;  // ascending IMAGE_ID
  int images_detected = 0;
  int images_skipped = 0;
  size_t segments = 0;
  double seconds = 0.0;  // wall time
};

// Fails (nothing in `lines`) on bad options, when `images_dir` is not a directory, or when no image
// could be used; the message names the option, directory or first skipped image. Otherwise ok, with
// every skipped image in `report`. `progress` (may be empty) is called with (done, total) after
// each image, from the worker threads but never concurrently.
Status DetectModelLines(const colmap::Reconstruction& model, const std::string& images_dir,
                        const colmap::ImageMaps& maps, const LineDetectionOptions& options, ModelLines* lines,
                        LineDetectionReport* report, const std::function<void(int done, int total)>& progress = {});

// DetectModelLines in pieces, for a runner that detects each image elsewhere (a cluster worker:
// plucker/steps/map_lines_tasks.h): DetectModelLines is CheckLineDetectionOptions, the images folder
// checked, DetectModelImage for each image and CollectModelLines, so that both give the same output.
Status CheckLineDetectionOptions(const LineDetectionOptions& options);

// One image's detection: its segments in the model's raw pixels (longest first) and their descriptors
// (when compute_descriptors), or, in report.skipped, why it was skipped, naming the file and IMAGE_ID.
// Each segment's edge samples (edge_samples.h), in the model's raw pixels.
using SegmentSamples = std::vector<std::vector<Eigen::Vector2d>>;

struct ImageDetection {
  ImageDetectionReport report;
  std::vector<ImageSegment> segments;
  std::vector<colmap::LineDescriptor> descriptors;
  SegmentSamples samples;  // one list per segment when edge_samples > 0, else empty
};

// An image file's bytes read where the file is (ReadImageFileBytes), to be decoded where they are sent;
// `read` says why they could not be read.
struct ShippedImage {
  Status read = Status::Ok();
  std::string bytes;
};
ShippedImage ShipModelImage(const colmap::Camera& camera, const colmap::Image& image, const std::string& images_dir,
                            const LineDetectionOptions& options);

// Reads images_dir/NAME (or decodes `shipped`, when given) and detects through `view`, the image's
// DetectionView (its camera's and image map's, at options.max_image_size). Options must have passed
// CheckLineDetectionOptions.
ImageDetection DetectModelImage(const colmap::Camera& camera, const colmap::Image& image, const DetectionView& view,
                                const std::string& images_dir, const LineDetectionOptions& options,
                                const ShippedImage* shipped = nullptr);

// The images' detections, one per image of the model in ascending IMAGE_ID, into the model's segments
// (SEGMENT_ID 0, 1, … per image) and descriptors; report->seconds is left to the caller. Fails as
// DetectModelLines does when no image could be used.
Status CollectModelLines(const std::vector<ImageDetection>& images, const std::string& images_dir,
                         const LineDetectionOptions& options, ModelLines* lines, LineDetectionReport* report);

// The per-image step, for callers that hold the image already (tests, benchmarks): detects on
// `original` (8-bit, one channel, the camera's size) through `view` and returns the segments in the
// model's raw pixels, longest first, with their descriptors (when `descriptors` is not null) and their
// options.edge_samples edge samples (when `samples` is not null; one list per segment).
// `options.detector` must be a known name. False with a message if LBD fails.
bool DetectImageLines(const cv::Mat& original, const DetectionView& view, const LineDetectionOptions& options,
                      std::vector<ImageSegment>* segments, std::vector<colmap::LineDescriptor>* descriptors,
                      std::string* error, SegmentSamples* samples = nullptr);

}  // namespace plucker::opencv
