// plucker.detect_lines: 2D line segments (and LBD descriptors) for every image of a model, exactly as
// `plucker detect-lines` finds them (plugins/opencv/plucker/opencv/model_line_detection.h). Built only
// when plugins/opencv is (OpenCV with contrib); plucker.detect_lines is absent otherwise.
#include "opaque_types.h"  // first: see there

#include <filesystem>

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "line_matching_bindings.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/opencv/line_detectors.h"
#include "plucker/opencv/model_line_detection.h"
#include "step_hooks.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

struct DetectionResult {
  opencv::LineDetectionReport report;
  ArrayOut<uint8_t> descriptors;  // (S, 32), in segments2D order
};

DetectionResult DetectLines(colmap::Reconstruction* model, const std::filesystem::path& images_path,
                            const std::optional<std::filesystem::path>& image_maps_dir, const std::string& detector,
                            double min_length_px, int max_segments, int max_image_size, bool subpixel, int edge_samples,
                            bool compute_descriptors, int num_threads, nb::object progress, nb::object on_stage) {
  const std::string images_dir = images_path.string();
  ThrowIfError(colmap::ValidateReconstruction(*model));
  colmap::ImageMaps maps;
  if (image_maps_dir) ThrowIfError(colmap::ReadImageMaps(image_maps_dir->string(), &maps));
  opencv::LineDetectionOptions options;
  options.detector = detector;
  options.min_length_px = min_length_px;
  options.max_segments = max_segments;
  options.max_image_size = max_image_size;
  options.subpixel = subpixel;
  options.edge_samples = edge_samples;
  options.compute_descriptors = compute_descriptors;
  options.num_threads = num_threads;
  DetectionResult result;
  opencv::ModelLines lines;
  Status status = Status::Ok();
  StepHooks hooks("detect_lines", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    const steps::StageProgress forward = hooks.Progress();
    status = opencv::DetectModelLines(*model, images_dir, maps, options, &lines, &result.report,
                                      [&](int done, int total) { forward("detect lines", done, total); });
  }
  if (!status.ok()) hooks.Finish();
  ThrowIfError(status);
  // As the CLI: the detections replace the model's segments, and its 3D lines (their tracks are gone).
  model->segments2D = std::move(lines.segments2D);
  model->lines3D.clear();
  if (compute_descriptors) {
    result.descriptors = DescriptorArrayOf(*model, lines.descriptors);
  } else {
    uint8_t* out = nullptr;
    result.descriptors = NewArray<uint8_t>({0, 32}, &out);
  }
  hooks.Stage("detected", *model);
  hooks.Finish("detect_lines: " + std::to_string(result.report.segments) + " segments in " +
               std::to_string(result.report.images_detected) + " images (" +
               std::to_string(result.report.images_skipped) + " skipped)");
  return result;
}

}  // namespace

void BindDetection(nb::module_& m) {
  nb::class_<opencv::ImageDetectionReport>(m, "ImageDetectionReport", "One image of detect_lines.")
      .def_ro("image_id", &opencv::ImageDetectionReport::image_id)
      .def_ro("segments", &opencv::ImageDetectionReport::segments)
      .def_ro("milliseconds", &opencv::ImageDetectionReport::milliseconds, "read + resample + detect + describe")
      .def_ro("skipped", &opencv::ImageDetectionReport::skipped, "Why the image was skipped; empty if it was not.");
  nb::class_<DetectionResult>(m, "LineDetectionResult", "What detect_lines did.")
      .def_prop_ro(
          "images", [](const DetectionResult& r) { return r.report.images; }, "Per image, ascending IMAGE_ID.")
      .def_prop_ro("images_detected", [](const DetectionResult& r) { return r.report.images_detected; })
      .def_prop_ro("images_skipped", [](const DetectionResult& r) { return r.report.images_skipped; })
      .def_prop_ro("segments", [](const DetectionResult& r) { return r.report.segments; })
      .def_prop_ro(
          "seconds", [](const DetectionResult& r) { return r.report.seconds; }, "wall time")
      .def_prop_ro(
          "descriptors", [](const DetectionResult& r) { return r.descriptors; }, nb::rv_policy::move,
          "(S, 32) uint8 LBD descriptors (OpenCV's byte order), one row per segment in segments2D order.");

  m.def("detect_lines", &DetectLines, "model"_a, "images_dir"_a, nb::kw_only(), "image_maps_dir"_a = nb::none(),
        "detector"_a = opencv::kDefaultLineDetector, "min_length_px"_a = 20.0, "max_segments"_a = 0,
        "max_image_size"_a = 0, "subpixel"_a = false, "edge_samples"_a = 0, "compute_descriptors"_a = true,
        "num_threads"_a = 0, "progress"_a = nb::none(), "on_stage"_a = nb::none(), R"doc(
Detects 2D line segments in every image of `model`, as `plucker detect-lines` does, and replaces the
model's segments2D with them (LINE3D_ID none; lines3D is cleared, their tracks being gone).

Each image is found by its NAME under `images_dir` (any format OpenCV reads) and must have its camera's
size. Lines are detected in the camera's pinhole image (undistorted through plucker's camera model;
image_maps.txt from `image_maps_dir` applied), oriented with the darker side on the left, filtered by
length (min_length_px, pinhole pixels), sorted longest first and numbered SEGMENT_ID 0, 1, ...; the
endpoints are stored in the model's raw pixels (COLMAP's convention). detector: "edlines" (default),
"fld" or "lsd". edge_samples N > 0 (at most 32) also gives each segment up to N points of its edge
between the endpoints (LineSegment2D.samples, lines2D_samples.txt when written): the curvature that a
bundle adjustment with free intrinsics fits the distortion to. Images that are missing or of the wrong size are reported in the result and skipped;
ModelError when none could be used or an option is bad. The GIL is released; the output does not
depend on num_threads (0: one per hardware thread).

progress: a callable progress(stage, done, total), e.g. ("detect lines", 12, 40), called now and then while
the step runs; None (default) logs a line per stage and the summary on the "plucker" logger
(logging.getLogger("plucker"), INFO: set up logging to see them). on_stage: a callable
on_stage(stage, model) with a copy of the model after detection, stage "detected" (plucker.view.StageRecorder
logs it on rerun's "stage" timeline). An exception raised by either is raised when the step returns.)doc");
  m.attr("line_detectors") = opencv::LineDetectorNames();
}

}  // namespace plucker::python
