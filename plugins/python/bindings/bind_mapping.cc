// plucker.map_lines: a refined 3D line map from a posed model and its images, exactly as
// `plucker map-lines` makes it (plugins/steps/plucker/steps/map_lines.h). Built only when
// OpenCV with contrib is; plucker.map_lines is absent otherwise.
#include "opaque_types.h"  // first: see there

#include <filesystem>

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <string>

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "line_matching_bindings.h"
#include "mapping_result.h"
#include "parallel.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/steps/map_lines.h"
#include "step_hooks.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

MappingResult MapLines(colmap::Reconstruction* model, const std::filesystem::path& images_path,
                       const std::optional<std::filesystem::path>& image_maps_dir, const std::string& detector,
                       double min_length_px, int max_segments, int max_image_size, bool subpixel, int edge_samples,
                       const std::optional<matching::LineMatchingOptions>& matching, double max_segment_error_px,
                       int num_threads, nb::object progress, nb::object on_stage) {
  const std::string images_dir = images_path.string();
  ThrowIfError(colmap::ValidateReconstruction(*model));
  colmap::ImageMaps maps;
  if (image_maps_dir) ThrowIfError(colmap::ReadImageMaps(image_maps_dir->string(), &maps));
  MapLinesArguments arguments;
  arguments.detector = detector;
  arguments.min_length_px = min_length_px;
  arguments.max_segments = max_segments;
  arguments.max_image_size = max_image_size;
  arguments.subpixel = subpixel;
  arguments.edge_samples = edge_samples;
  arguments.matching = matching;
  arguments.max_segment_error_px = max_segment_error_px;
  arguments.num_threads = num_threads;
  const steps::MapLinesOptions options = MapLinesOptionsOf(arguments);
  MappingResult result;
  colmap::LineDescriptors descriptors;
  Status status = Status::Ok();
  StepHooks hooks("map_lines", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    status = steps::MapLines(model, images_dir, maps, options, &descriptors, &result.report, hooks.Progress(),
                             hooks.Snapshot());
  }
  hooks.Finish(status.ok() ? result.report.Summary() : "");
  ThrowIfError(status);
  result.descriptors = DescriptorArrayOf(*model, descriptors);
  result.line_descriptors = std::move(descriptors);
  return result;
}

}  // namespace

steps::MapLinesOptions MapLinesOptionsOf(const MapLinesArguments& arguments) {
  // The CLI's map-lines: one thread count for every stage, one length for detection and matching.
  const int threads = RequestedThreads(arguments.num_threads);
  steps::MapLinesOptions options;
  options.detection.detector = arguments.detector;
  options.detection.min_length_px = arguments.min_length_px;
  options.detection.max_segments = arguments.max_segments;
  options.detection.max_image_size = arguments.max_image_size;
  options.detection.max_image_pixels = arguments.max_image_pixels;
  options.detection.subpixel = arguments.subpixel;
  options.detection.edge_samples = arguments.edge_samples;
  options.detection.num_threads = threads;
  options.map.matching = arguments.matching.value_or(matching::LineMatchingOptions());
  options.map.matching.min_segment_length_px = arguments.min_length_px;
  options.map.max_segment_error_px = arguments.max_segment_error_px;
  options.map.max_line_length_fraction = arguments.max_line_length_fraction;
  options.map.triangulation.min_plane_angle_deg = arguments.min_line_plane_angle_deg;
  options.map.num_threads = threads;
  return options;
}

void BindMapping(nb::module_& m) {
  nb::class_<MappingResult>(m, "LineMapResult", "What map_lines did.")
      .def_prop_ro("images", [](const MappingResult& r) { return r.report.map.images; })
      .def_prop_ro(
          "segments", [](const MappingResult& r) { return r.report.map.segments; }, "detected, in all images")
      .def_prop_ro(
          "lines", [](const MappingResult& r) { return r.report.map.lines; }, "in the final map")
      .def_prop_ro(
          "line_segments", [](const MappingResult& r) { return r.report.map.line_segments; },
          "segments in the final map's tracks")
      .def_prop_ro(
          "rms_px", [](const MappingResult& r) { return r.report.map.rms_px; },
          "RMS endpoint-to-line distance of those segments, pinhole-image pixels")
      .def_prop_ro("images_skipped", [](const MappingResult& r) { return r.report.detection.images_skipped; })
      .def_prop_ro("warnings", [](const MappingResult& r) { return r.report.warnings; })
      .def_prop_ro(
          "matches", [](const MappingResult& r) { return MatchesArray(r.report.map.matching.matches); },
          nb::rv_policy::move, kMatchesDoc)
      .def_prop_ro(
          "descriptors", [](const MappingResult& r) { return r.descriptors; }, nb::rv_policy::move,
          "(S, 32) uint8 LBD descriptors, one row per segment in segments2D order.")
      .def_prop_ro(
          "seconds", [](const MappingResult& r) { return r.report.seconds_total; }, "wall time")
      .def(
          "summary", [](const MappingResult& r) { return r.report.Summary(); },
          "What every stage did, as the CLI prints it.")
      .def("__repr__", [](const MappingResult& r) { return r.report.Summary(); });

  m.def("map_lines", &MapLines, "model"_a, "images_dir"_a, nb::kw_only(), "image_maps_dir"_a = nb::none(),
        "detector"_a = opencv::kDefaultLineDetector, "min_length_px"_a = 20.0, "max_segments"_a = 0,
        "max_image_size"_a = 0, "subpixel"_a = false, "edge_samples"_a = 0, "matching"_a = nb::none(),
        "max_segment_error_px"_a = 1.5, "num_threads"_a = 0, "progress"_a = nb::none(), "on_stage"_a = nb::none(),
        R"doc(
Makes a refined 3D line map of a posed model from its images, as `plucker map-lines` does, in place:
detect segments (detect_lines' detection, with LBD; edge_samples as there), match them into tracks (match_lines; `matching` a
LineMatchingOptions, its min_segment_length_px taken from min_length_px as in the CLI), triangulate
(maximum likelihood from OPTa), refine the lines with a robust loss (poses fixed), drop segments still
farther than max_segment_error_px from their line, triangulate and refine again. The model's segments2D
and lines3D are replaced; cameras, poses and points are kept. Images that are missing or of the wrong
size are skipped and listed in the result's warnings; ModelError when none can be used or the map cannot
be built. The GIL is released; the map does not depend on num_threads (0: one per hardware thread).

progress: a callable progress(stage, done, total), e.g. ("match lines", 12, 40), called now and then
for each stage (detect lines, match lines, triangulate lines, refine lines, retriangulate lines, refine
lines again); None (default) logs a line per stage and the summary on the "plucker" logger
(logging.getLogger("plucker"), INFO: set up logging to see them). on_stage: a callable
on_stage(stage, model) called with a copy of the model as each stage left it: "detected", "matched",
"triangulated", "refined" (plucker.view.StageRecorder logs them on rerun's "stage" timeline, so the
viewer's slider steps through the map being made). An exception raised by either is raised when the
step returns.)doc");
}

}  // namespace plucker::python
