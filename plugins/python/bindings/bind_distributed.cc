// The pieces plucker.distributed runs on a cluster (plugins/steps/plucker/steps/map_lines_job.h and
// map_lines_tasks.h): the client's MapLinesJob, the workers' run_detection_task / run_matching_task
// (bytes in, bytes out, GIL released), and MapLinesOutput, the CLI's output rules for the runner's
// command line (lock, checks before work, one-unit write). Built with map_lines (OpenCV and Ceres).
#include "opaque_types.h"  // first: see there

#include <filesystem>

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "errors.h"
#include "line_matching_bindings.h"
#include "mapping_result.h"
#include "plucker/colmap/io/directory_lock.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/opencv/opencv_threads.h"
#include "plucker/steps/map_lines_job.h"
#include "plucker/steps/map_lines_tasks.h"
#include "plucker/steps/model_io.h"
#include "plucker/steps/output_rule.h"
#include "step_hooks.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

nb::bytes Bytes(const std::string& bytes) { return nb::bytes(bytes.data(), bytes.size()); }
std::string String(const nb::bytes& bytes) { return std::string(bytes.c_str(), bytes.size()); }

// A task run by a worker: the bytes copied out with the GIL, the work without it.
template <typename Run>
nb::bytes RunTask(const nb::bytes& task, Run run) {
  const std::string in = String(task);
  std::string out;
  Status status = Status::Ok();
  {
    nb::gil_scoped_release release;
    status = run(in, &out);
  }
  ThrowIfError(status);
  return Bytes(out);
}

// map_lines' keyword arguments, checked as map_lines checks them, then the job built in place.
void MakeJob(steps::MapLinesJob* self, const colmap::Reconstruction& model, const std::filesystem::path& images_dir,
             const std::optional<std::filesystem::path>& image_maps_dir, const std::string& detector,
             double min_length_px, int max_segments, int max_image_size, uint64_t max_image_pixels, bool subpixel,
             int edge_samples, const std::optional<matching::LineMatchingOptions>& matching,
             double max_segment_error_px, double max_line_length_fraction, double min_line_plane_angle_deg,
             int num_threads) {
  ThrowIfError(colmap::ValidateReconstruction(model));
  colmap::ImageMaps maps;
  if (image_maps_dir) ThrowIfError(colmap::ReadImageMaps(image_maps_dir->string(), model, &maps));
  MapLinesArguments arguments;
  arguments.detector = detector;
  arguments.min_length_px = min_length_px;
  arguments.max_segments = max_segments;
  arguments.max_image_size = max_image_size;
  arguments.max_image_pixels = max_image_pixels;
  arguments.subpixel = subpixel;
  arguments.edge_samples = edge_samples;
  arguments.matching = matching;
  arguments.max_segment_error_px = max_segment_error_px;
  arguments.max_line_length_fraction = max_line_length_fraction;
  arguments.min_line_plane_angle_deg = min_line_plane_angle_deg;
  arguments.num_threads = num_threads;
  const steps::MapLinesOptions options = MapLinesOptionsOf(arguments);
  ThrowIfError(steps::MapLinesJob::Check(images_dir.string(), options));
  new (self) steps::MapLinesJob(model, images_dir.string(), std::move(maps), options);
}

MappingResult Finish(steps::MapLinesJob* job, colmap::Reconstruction* model, nb::object progress, nb::object on_stage) {
  MappingResult result;
  colmap::LineDescriptors descriptors;
  Status status = Status::Ok();
  StepHooks hooks("map_lines", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    status = job->Finish(model, &descriptors, &result.report, hooks.Progress(), hooks.Snapshot());
  }
  hooks.Finish(status.ok() ? result.report.Summary() : "");
  ThrowIfError(status);
  result.descriptors = DescriptorArrayOf(*model, descriptors);
  result.line_descriptors = std::move(descriptors);
  return result;
}

// The CLI's map-lines around its step (tools/plucker/cmd_map_lines.cc, ApplyOutputPolicy): the output
// is not an input; its lock; empty or absent unless overwrite; the model, its image maps and
// descriptors read and checked; the images folder there; all before any work. The lock is held until
// release() or the object is collected.
struct MapLinesOutput {
  std::string input;
  std::string output;
  colmap::ModelFormat format = colmap::ModelFormat::kText;
  colmap::DirectoryLock lock;
  steps::ModelInput model_input;
};

std::unique_ptr<MapLinesOutput> OpenOutput(const std::filesystem::path& input, const std::filesystem::path& images,
                                           const std::filesystem::path& output, const std::string& format,
                                           bool overwrite) {
  auto out = std::make_unique<MapLinesOutput>();
  out->input = input.string();
  out->output = output.string();
  if (!colmap::ParseModelFormat(format, &out->format)) {
    throw nb::value_error(("format: expected \"txt\" or \"bin\", got '" + format + "'").c_str());
  }
  const std::vector<std::string> inputs = {images.string(), out->input};
  Status status = Status::Ok();
  {
    nb::gil_scoped_release release;
    status = steps::CheckOutputIsNotInput("--output", out->output, inputs);
    if (status.ok()) status = colmap::DirectoryLock::Acquire(out->output, &out->lock);
    if (status.ok()) status = steps::CheckOutputDirectory(out->output, inputs, overwrite);
    if (status.ok())
      status = steps::ReadInput(out->input, steps::InputChecks::kComputation, out->format, &out->model_input);
    colmap::LineDescriptors descriptors;
    bool found = false;
    if (status.ok()) status = steps::ReadLineDescriptors(out->input, out->model_input.model, &descriptors, &found);
    if (status.ok()) status = steps::CheckImagesDirectory(images.string());
  }
  ThrowIfError(status);
  return out;
}

}  // namespace

void BindDistributed(nb::module_& m) {
  nb::class_<steps::MapLinesJob>(m, "MapLinesJob", R"doc(
map_lines with its per-image work done elsewhere: the client's side of plucker.distributed. Tasks and
results are bytes (run_detection_task, run_matching_task run them, on any worker, in any order); the
client merges them by IMAGE_ID and image pair, so finish() gives map_lines' model bit for bit. The
keyword arguments are map_lines' (and the CLI's --max-line-length, --min-line-plane-angle,
--max-megapixels as max_image_pixels).)doc")
      .def("__init__", &MakeJob, "model"_a, "images_dir"_a, nb::kw_only(), "image_maps_dir"_a = nb::none(),
           "detector"_a = opencv::kDefaultLineDetector, "min_length_px"_a = 20.0, "max_segments"_a = 0,
           "max_image_size"_a = 0, "max_image_pixels"_a = opencv::LineDetectionOptions{}.max_image_pixels,
           "subpixel"_a = false, "edge_samples"_a = 0, "matching"_a = nb::none(), "max_segment_error_px"_a = 1.5,
           "max_line_length_fraction"_a = 0.0,
           "min_line_plane_angle_deg"_a = LineTriangulationOptions{}.min_plane_angle_deg, "num_threads"_a = 0)
      .def("image_ids", &steps::MapLinesJob::ImageIds, "The model's IMAGE_IDs, ascending: one detection task each.")
      .def(
          "detection_task",
          [](const steps::MapLinesJob& job, colmap::image_t image_id, bool ship) {
            std::string task;
            ThrowIfError(job.DetectionTask(image_id, ship, &task));
            return Bytes(task);
          },
          "image_id"_a, "ship"_a = false,
          "The detection task of an image, as bytes. ship: the file's bytes go with it (read here now), for "
          "workers without the images folder.")
      .def(
          "add_detection",
          [](steps::MapLinesJob& job, const nb::bytes& result) { ThrowIfError(job.AddDetection(String(result))); },
          "result"_a, "A result of run_detection_task, in any order.")
      .def(
          "prepare_matching",
          [](steps::MapLinesJob& job) {
            Status status = Status::Ok();
            {
              nb::gil_scoped_release release;
              status = job.PrepareMatching();
            }
            ThrowIfError(status);
          },
          "After every detection: the segments merged by IMAGE_ID, views and neighbours. ModelError as map_lines "
          "raises it (no image could be used, ...).")
      .def("matching_image_ids", &steps::MapLinesJob::MatchingImageIds,
           "The IMAGE_IDs that lead an image pair: one matching task each.")
      .def(
          "matching_task",
          [](const steps::MapLinesJob& job, colmap::image_t image_id) {
            std::string task;
            ThrowIfError(job.MatchingTask(image_id, &task));
            return Bytes(task);
          },
          "image_id"_a, "The matching task of an image: its pairs and the views they read, as bytes.")
      .def(
          "add_matching",
          [](steps::MapLinesJob& job, const nb::bytes& result) { ThrowIfError(job.AddMatching(String(result))); },
          "result"_a, "A result of run_matching_task, in any order.")
      .def_prop_ro(
          "skipped",
          [](const steps::MapLinesJob& job) {
            std::vector<std::string> skipped;
            for (const auto& image : job.detection_report().images) {
              if (!image.skipped.empty()) skipped.push_back(image.skipped);
            }
            return skipped;
          },
          "After prepare_matching: why each skipped image was skipped (file, IMAGE_ID, reason).")
      .def("finish", &Finish, "model"_a, nb::kw_only(), "progress"_a = nb::none(), "on_stage"_a = nb::none(),
           "Tracks, consolidation, ml, refinement on this machine; `model` (any Reconstruction) receives the map "
           "as map_lines leaves its model. Returns the LineMapResult map_lines returns.");

  m.def(
      "run_detection_task", [](const nb::bytes& task) { return RunTask(task, steps::RunDetectionTask); }, "task"_a,
      "A worker's detection of one image: task bytes in, result bytes out (GIL released). An image that does not "
      "decode is a result that names it; ModelError for a task that does not decode or comes from another build.");
  m.def(
      "run_matching_task", [](const nb::bytes& task) { return RunTask(task, steps::RunMatchingTask); }, "task"_a,
      "A worker's matching of one image's pairs: task bytes in, result bytes out (GIL released).");

  m.def("set_opencv_threads", &opencv::SetOpenCvThreads, "num_threads"_a,
        "How many threads OpenCV's own loops may use in this process (0: every core); a cluster worker sets 1, "
        "its parallelism being its worker threads. Results do not depend on it.");
  m.def("opencv_threads", &opencv::OpenCvThreads, "The threads OpenCV's loops use now in this process.");

  nb::class_<MapLinesOutput>(m, "MapLinesOutput", R"doc(
The output rules of `plucker map-lines` for another runner's command line (plucker.distributed): made by
open_map_lines_output, which refuses (ModelError naming the path) an output that is an input or inside
one, locked by another writer, or not empty without overwrite, and reads and checks the input model, its
image maps and descriptors and the images folder -- all before any work.)doc")
      .def_prop_ro(
          "model", [](const MapLinesOutput& out) { return out.model_input.model; }, "A copy of the input model.")
      .def_prop_ro(
          "input", [](const MapLinesOutput& out) { return out.input; }, "The input directory (its image maps).")
      .def(
          "write",
          [](MapLinesOutput& out, const colmap::Reconstruction& model, const MappingResult& result) {
            const colmap::LineDescriptors& descriptors = result.line_descriptors;
            ThrowIfError(colmap::CheckLineDescriptors(model, descriptors));
            Status status = Status::Ok();
            {
              nb::gil_scoped_release release;
              status = steps::WriteModel(
                  out.output, model, out.format, out.model_input.maps,
                  {{colmap::kLineMatchesFileName, colmap::LineMatchesText(result.report.map.matching.matches)}},
                  &descriptors);
            }
            ThrowIfError(status);
          },
          "model"_a, "result"_a,
          "Writes the map as `plucker map-lines` does: the model, its image maps, lines2D_descriptors.bin and "
          "line_matches.txt as one unit (all or nothing).")
      .def(
          "release", [](MapLinesOutput& out) { out.lock.Release(); }, "Releases the output's lock.");
  m.def("open_map_lines_output", &OpenOutput, "input"_a, "images"_a, "output"_a, nb::kw_only(), "format"_a = "txt",
        "overwrite"_a = false, "The output rules of map-lines, before any work: see MapLinesOutput.");
}

}  // namespace plucker::python
