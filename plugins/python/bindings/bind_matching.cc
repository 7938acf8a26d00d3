// plucker.match_lines: line tracks from a posed model's 2D segments, exactly as `plucker match-lines`
// builds them (plugins/matching/plucker/matching/match_model_lines.h), and
// plucker.LineMatchingOptions, the thresholds it shares with map_lines.
#include "opaque_types.h"  // first: see there

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <string>

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "line_matching_bindings.h"
#include "options_kwargs.h"
#include "parallel.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/matching/match_model_lines.h"
#include "step_hooks.h"

namespace plucker::python {

using namespace nb::literals;

colmap::LineDescriptors DescriptorsOf(const colmap::Reconstruction& model, const DescriptorArray& array) {
  if (array.ndim() != 2 || array.shape(1) != 32 || array.shape(0) != model.segments2D.size()) {
    std::string shape = "(";
    for (size_t i = 0; i < array.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape(i));
    throw nb::value_error(("descriptors: expected shape (" + std::to_string(model.segments2D.size()) +
                           ", 32), one row per segment in segments2D order, got " + shape + ")")
                              .c_str());
  }
  colmap::LineDescriptors descriptors;
  size_t row = 0;
  for (const auto& [key, segment] : model.segments2D) {
    colmap::LineDescriptor& d = descriptors[key.first][key.second];
    std::copy(array.data() + 32 * row, array.data() + 32 * (row + 1), d.begin());
    ++row;
  }
  return descriptors;
}

ArrayOut<uint8_t> DescriptorArrayOf(const colmap::Reconstruction& model, const colmap::LineDescriptors& descriptors) {
  uint8_t* out = nullptr;
  ArrayOut<uint8_t> array = NewArray<uint8_t>({model.segments2D.size(), 32}, &out);
  for (const auto& [key, segment] : model.segments2D) {
    const colmap::LineDescriptor& d = descriptors.at(key.first).at(key.second);
    out = std::copy(d.begin(), d.end(), out);
  }
  return array;
}

ArrayOut<double> MatchesArray(const colmap::LineMatches& matches) {
  double* out = nullptr;
  ArrayOut<double> array = NewArray<double>({matches.size(), 10}, &out);
  for (const colmap::LineMatch& m : matches) {
    const double line = m.line3D_id == colmap::kInvalidLine3DId ? -1.0 : static_cast<double>(m.line3D_id);
    const double row[10] = {static_cast<double>(m.image_id1),
                            static_cast<double>(m.segment_id1),
                            static_cast<double>(m.image_id2),
                            static_cast<double>(m.segment_id2),
                            m.score,
                            static_cast<double>(m.support_views),
                            m.overlap,
                            m.plane_angle_deg,
                            static_cast<double>(m.descriptor_distance),
                            line};
    out = std::copy(row, row + 10, out);
  }
  return array;
}

namespace {

struct MatchingResult {
  matching::LineMatchingReport report;
};

MatchingResult MatchLines(colmap::Reconstruction* model, const std::optional<DescriptorArray>& descriptors,
                          const std::optional<matching::LineMatchingOptions>& options, nb::object progress,
                          nb::object on_stage) {
  ThrowIfError(colmap::ValidateReconstruction(*model));
  matching::LineMatchingOptions o = options.value_or(matching::LineMatchingOptions());
  o.num_threads = RequestedThreads(o.num_threads);
  std::optional<colmap::LineDescriptors> by_segment;
  if (descriptors) by_segment = DescriptorsOf(*model, *descriptors);
  MatchingResult result;
  bool ok = false;
  StepHooks hooks("match_lines", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    const steps::StageProgress forward = hooks.Progress();
    ok = matching::MatchModelLines(model, by_segment ? &*by_segment : nullptr, o, &result.report,
                                   [&](int done, int total) { forward("match lines", done, total); });
  }
  if (ok) hooks.Stage("matched", *model);
  hooks.Finish(ok ? result.report.Summary() : "");
  if (!ok) throw ModelError("match_lines: " + result.report.message);
  return result;
}

}  // namespace

void BindMatching(nb::module_& m) {
  using O = matching::LineMatchingOptions;
  nb::class_<O>(m, "LineMatchingOptions", R"doc(
The thresholds of line matching (plucker/matching/line_matching_options.h; the CLI's
match-lines / map-lines options). Pixels are pinhole-image pixels, angles degrees; a zero threshold or a
false flag switches a rule off. num_threads 0 means one per hardware thread; results do not depend on it.)doc")
      .def(nb::init<>())
      .def("__init__", &InitFromKwargs<O>, "kwargs"_a,
           "Any of the attributes as keywords, e.g. LineMatchingOptions(min_overlap=0.3).")
      .def_rw("num_neighbors", &O::num_neighbors)
      .def_rw("min_shared_points", &O::min_shared_points)
      .def_rw("min_segment_length_px", &O::min_segment_length_px)
      .def_rw("min_overlap", &O::min_overlap)
      .def_rw("min_plane_angle_deg", &O::min_plane_angle_deg)
      .def_rw("require_positive_depth", &O::require_positive_depth)
      .def_rw("depth_range_factor", &O::depth_range_factor)
      .def_rw("use_polarity", &O::use_polarity)
      .def_rw("max_candidates_per_segment", &O::max_candidates_per_segment)
      .def_rw("use_third_view", &O::use_third_view)
      .def_rw("support_distance_px", &O::support_distance_px)
      .def_rw("support_angle_deg", &O::support_angle_deg)
      .def_rw("support_min_overlap", &O::support_min_overlap)
      .def_rw("max_support_views", &O::max_support_views)
      .def_rw("min_support_views", &O::min_support_views)
      .def_rw("mutual_best", &O::mutual_best)
      .def_rw("uniqueness_margin", &O::uniqueness_margin)
      .def_rw("weight_by_overlap", &O::weight_by_overlap)
      .def_rw("descriptor_scale", &O::descriptor_scale)
      .def_rw("max_descriptor_distance", &O::max_descriptor_distance)
      .def_rw("check_same_image_collinear", &O::check_same_image_collinear)
      .def_rw("collinear_angle_deg", &O::collinear_angle_deg)
      .def_rw("collinear_distance_px", &O::collinear_distance_px)
      .def_rw("max_track_reprojection_px", &O::max_track_reprojection_px)
      .def_rw("min_track_views", &O::min_track_views)
      .def_rw("merge_duplicate_tracks", &O::merge_duplicate_tracks)
      .def_rw("remove_ambiguous_segments", &O::remove_ambiguous_segments)
      .def_rw("complete_tracks", &O::complete_tracks)
      .def_rw("purity_outlier_px", &O::purity_outlier_px)
      .def_rw("purity_min_pull_px", &O::purity_min_pull_px)
      .def_rw("purity_far_outlier_px", &O::purity_far_outlier_px)
      .def_rw("purity_separation_px", &O::purity_separation_px)
      .def_rw("purity_descriptor_margin", &O::purity_descriptor_margin)
      .def_rw("adapt_to_model_accuracy", &O::adapt_to_model_accuracy)
      .def_rw("reference_point_error_px", &O::reference_point_error_px)
      .def_rw("num_threads", &O::num_threads);

  nb::class_<MatchingResult>(m, "LineMatchingResult", "What match_lines did.")
      .def_prop_ro("tracks", [](const MatchingResult& r) { return r.report.tracks.tracks; })
      .def_prop_ro("image_pairs", [](const MatchingResult& r) { return r.report.image_pairs; })
      .def_prop_ro(
          "neighbors_from_points", [](const MatchingResult& r) { return r.report.neighbors_from_points; },
          "False when the model had no co-visible points and neighbours came from overlapping frusta.")
      .def_prop_ro("warnings", [](const MatchingResult& r) { return r.report.warnings; })
      .def_prop_ro(
          "matches", [](const MatchingResult& r) { return MatchesArray(r.report.matches); }, nb::rv_policy::move,
          kMatchesDoc)
      .def(
          "summary", [](const MatchingResult& r) { return r.report.Summary(); },
          "The counts of every stage, as the CLI prints them.")
      .def("__repr__", [](const MatchingResult& r) { return r.report.Summary(); });

  m.def("match_lines", &MatchLines, "model"_a, "descriptors"_a = nb::none(), "options"_a = nb::none(), nb::kw_only(),
        "progress"_a = nb::none(), "on_stage"_a = nb::none(), R"doc(
Builds line tracks from the model's 2D segments and its poses, as `plucker match-lines` does, in place:
every segment gets the LINE3D_ID of its track (none when in no track) and lines3D is cleared, so that
triangulate(model) makes the 3D lines next. Cameras, poses and points are not changed.

descriptors: optional (S, 32) uint8 LBD descriptors, one row per segment in segments2D order (what
detect_lines returns). Neighbour views come from co-visibility of the model's 3D points (a model
without points falls back to overlapping frusta; the result says so). Raises ModelError naming the
image, segment or camera when the model cannot be matched. The GIL is released.

progress: a callable progress(stage, done, total), e.g. ("match lines", 12, 40), called now and then while
the step runs; None (default) logs a line per stage and the summary on the "plucker" logger
(logging.getLogger("plucker"), INFO: set up logging to see them). on_stage: a callable
on_stage(stage, model) with a copy of the model after matching, stage "matched" (plucker.view.StageRecorder
logs it on rerun's "stage" timeline). An exception raised by either is raised when the step returns.)doc");
}

}  // namespace plucker::python
