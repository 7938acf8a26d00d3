// The model-level steps: triangulate(model), refine(model, options), evaluate(reference, estimate),
// simulate(...), and the views of one track (line_track_views, point_track_views) for the core
// triangulators. Each step does exactly what the CLI's step does (tools/plucker/model_pipeline.cc), so
// that the same input gives the same model bit for bit.
#include "opaque_types.h"  // first: see there

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <ceres/types.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "options_kwargs.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/evaluation/evaluation_json.h"
#include "plucker/evaluation/geometric_line_evaluation.h"
#include "plucker/evaluation/model_alignment.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/geometry/reference_surface.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_point_triangulation.h"
#include "plucker/model/model_views.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/steps/evaluate.h"
#include "plucker/steps/refine.h"
#include "plucker/steps/triangulate.h"
#include "plucker/triangulation/point_triangulators.h"
#include "step_hooks.h"

namespace plucker::python {

namespace {

using namespace nb::literals;
using colmap::Reconstruction;

// ---------------------------------------------------------------------------------------------------
// triangulate

struct TriangulationReport {
  int line_tracks = 0;
  int lines_triangulated = 0;
  std::vector<std::string> lines_skipped;
  int point_tracks = 0;
  int points_triangulated = 0;
  std::vector<std::string> points_removed;
};

TriangulationReport Triangulate(Reconstruction* model, const std::string& lines,
                                const std::optional<std::string>& points, nb::object progress, nb::object on_stage) {
  const LineTriangulator triangulate_lines = FindLineTriangulatorWithCeres(lines);
  if (!triangulate_lines) {
    RegisterCeresLineTriangulators();
    LineMethod unused;
    throw nb::value_error(("lines: " + LineTriangulators().Get(lines, &unused).message()).c_str());
  }
  PointTriangulator triangulate_points = nullptr;
  if (points) {
    triangulate_points = FindPointTriangulator(*points);
    if (!triangulate_points) {
      PointTriangulator unused = nullptr;
      throw nb::value_error(("points: " + PointTriangulators().Get(*points, &unused).message() + "; or None").c_str());
    }
  }
  // The work is the library step's (plugins/steps/triangulate.h), as the CLI's; the checks above give
  // Python's errors, naming the arguments.
  steps::TriangulateOptions options;
  options.line_method = lines;
  options.point_method = points ? *points : "none";
  steps::TriangulateReport r;
  Status valid = Status::Ok();
  StepHooks hooks("triangulate", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    valid = colmap::ValidateReconstruction(*model);
    if (valid.ok()) valid = steps::Triangulate(options, model, &r, hooks.Progress());
  }
  if (valid.ok()) hooks.Stage("triangulated", *model);
  hooks.Finish(valid.ok() ? r.Summary() : "");
  TriangulationReport report;
  report.point_tracks = r.points.tracks;
  report.points_triangulated = r.points.triangulated;
  report.points_removed = r.points.skipped;
  report.line_tracks = r.lines.tracks;
  report.lines_triangulated = r.lines.triangulated;
  report.lines_skipped = r.lines.skipped;
  ThrowIfError(valid);
  return report;
}

// ---------------------------------------------------------------------------------------------------
// refine

// The shared loss as the CLI writes it: "auto", "none", "huber" or "cauchy" (its scale: loss_scale_px).
std::string LossName(const BundleAdjustmentOptions& o) {
  if (o.loss_automatic) return "auto";
  switch (o.loss) {
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
    default: return "none";
  }
}

void SetLossName(BundleAdjustmentOptions* o, const std::string& name) {
  if (name == "auto") return SetSharedLoss(AutomaticLoss(), o);
  if (!ParseRobustLoss(name, &o->loss)) {
    throw nb::value_error(("loss: expected \"auto\", \"none\", \"huber\" or \"cauchy\", got '" + name + "'").c_str());
  }
  o->loss_automatic = false;
}

// A kind's own loss as the CLI writes it ("cauchy:2", "auto"), None when unset (the shared `loss` applies).
std::optional<std::string> KindLossSpec(const std::optional<ResidualLoss>& kind) {
  if (!kind) return std::nullopt;
  return ResidualLossSpec(*kind);
}

// ParseResidualLoss's specs; None unsets.
void SetKindLoss(std::optional<ResidualLoss>* kind, const char* what, const std::optional<std::string>& spec) {
  if (!spec) return kind->reset();
  ResidualLoss loss;
  std::string error;
  if (!ParseResidualLoss(*spec, &loss, &error)) throw nb::value_error((std::string(what) + ": " + error).c_str());
  *kind = loss;
}

// The CLI's names (--solver): "auto" for unset.
std::string SolverName(const std::optional<ceres::LinearSolverType>& solver) {
  if (!solver) return "auto";
  switch (*solver) {
    case ceres::SPARSE_SCHUR: return "sparse_schur";
    case ceres::DENSE_SCHUR: return "dense_schur";
    case ceres::ITERATIVE_SCHUR: return "iterative_schur";
    default: return ceres::LinearSolverTypeToString(*solver);
  }
}

void SetSolver(BundleAdjustmentOptions& options, const std::string& name) {
  if (!ParseLinearSolver(name, &options.linear_solver)) {
    throw nb::value_error(
        ("linear_solver: expected \"auto\", \"sparse_schur\", \"dense_schur\" or \"iterative_schur\", got '" + name +
         "'")
            .c_str());
  }
}

BundleAdjustmentSummary Refine(Reconstruction* model, const std::optional<BundleAdjustmentOptions>& options_in,
                               nb::object progress, nb::object on_stage) {
  BundleAdjustmentOptions options = options_in ? *options_in : steps::DefaultRefineOptions();
  options.callbacks.clear();
  steps::RefineReport report;  // the library step (plugins/steps/refine.h), as the CLI's
  Status status = Status::Ok();
  StepHooks hooks("refine", std::move(progress), std::move(on_stage));
  {
    nb::gil_scoped_release release;
    status = steps::Refine(options, model, &report, hooks.Progress());
  }
  if (status.ok()) hooks.Stage("refined", *model);
  hooks.Finish(status.ok() ? report.summary.Report() : "");
  if (!status.ok()) throw ModelError("refine: " + report.summary.message);
  return report.summary;
}

void BindRefine(nb::module_& m) {
  nb::class_<BundleAdjustmentOptions>(m, "BundleAdjustmentOptions", R"doc(
Options of the Ceres bundle adjuster (plucker/ceres/bundle_adjuster.h), with the defaults of the CLI's
`refine` (one set: steps::DefaultRefineOptions): points and lines refined, poses and intrinsics held,
no robust loss, all cores. Each CLI flag is one attribute: --refine-poses is constant_poses=False;
--refine-focal, --refine-principal-point, --refine-extra-params are refine_focal_length,
refine_principal_point, refine_extra_params = True; --refine-intrinsics (COLMAP's default granularity)
is refine_focal_length=True, refine_extra_params=True (the principal point held: it drifts);
constant_intrinsics=True holds every intrinsic whatever the refine_* say; --loss is loss (and
loss_scale_px), --point-loss / --line-loss are point_loss / line_loss, --line-weight line_weight,
--solver linear_solver, --threads num_threads, --verbose verbose. With free poses the gauge is fixed by
the first pose and one coordinate of a second (as COLMAP does).)doc")
      .def(
          "__init__",
          [](BundleAdjustmentOptions* self) { new (self) BundleAdjustmentOptions(steps::DefaultRefineOptions()); },
          "The CLI's refine defaults: points and lines refined, poses and intrinsics held.")
      .def(
          "__init__",
          [](BundleAdjustmentOptions* self, nb::kwargs kwargs) {
            InitFromKwargsOver(self, steps::DefaultRefineOptions(), std::move(kwargs));
          },
          "kwargs"_a,
          "Any of the attributes as keywords over the CLI's defaults, e.g. "
          "BundleAdjustmentOptions(constant_poses=False, loss='huber').")
      .def_rw("constant_poses", &BundleAdjustmentOptions::constant_poses,
              "Hold the poses (default True; False is --refine-poses).")
      .def_rw("constant_intrinsics", &BundleAdjustmentOptions::constant_intrinsics, "Hold every intrinsic parameter.")
      .def_rw("refine_focal_length", &BundleAdjustmentOptions::refine_focal_length,
              "Refine the focal length(s) unless constant_intrinsics (default False: --refine-focal).")
      .def_rw("refine_principal_point", &BundleAdjustmentOptions::refine_principal_point,
              "Refine the principal point unless constant_intrinsics (default False: --refine-principal-point; "
              "COLMAP holds it too, it drifts).")
      .def_rw("refine_extra_params", &BundleAdjustmentOptions::refine_extra_params,
              "Refine the distortion (extra) parameters unless constant_intrinsics (default False: "
              "--refine-extra-params).")
      .def_rw("constant_points", &BundleAdjustmentOptions::constant_points)
      .def_rw("constant_lines", &BundleAdjustmentOptions::constant_lines)
      .def_prop_rw(
          "loss", [](const BundleAdjustmentOptions& o) { return LossName(o); },
          [](BundleAdjustmentOptions& o, const std::string& name) { SetLossName(&o, name); },
          "\"none\", \"huber\" or \"cauchy\" (scale: loss_scale_px), or \"auto\": Cauchy flattening at max(1 px, "
          "twice each kind's residual scale, 1.4826 x median, measured before the solve).")
      .def_rw("loss_scale_px", &BundleAdjustmentOptions::loss_scale_px, "Where the robust loss flattens, pixels.")
      .def_prop_rw(
          "point_loss", [](const BundleAdjustmentOptions& o) { return KindLossSpec(o.point_loss); },
          [](BundleAdjustmentOptions& o, const std::optional<std::string>& spec) {
            SetKindLoss(&o.point_loss, "point_loss", spec);
          },
          nb::arg("spec").none(), "The points' own loss, e.g. \"none\" or \"cauchy:2\"; None (default): `loss`.")
      .def_prop_rw(
          "line_loss", [](const BundleAdjustmentOptions& o) { return KindLossSpec(o.line_loss); },
          [](BundleAdjustmentOptions& o, const std::optional<std::string>& spec) {
            SetKindLoss(&o.line_loss, "line_loss", spec);
          },
          nb::arg("spec").none(), "The lines' own loss, e.g. \"cauchy:1\"; None (default): `loss`.")
      .def_rw("line_weight", &BundleAdjustmentOptions::line_weight,
              "Every line residual's cost times this, against the points' (after its loss; default 1).")
      .def_prop_rw(
          "fix_gauge", [](const BundleAdjustmentOptions& o) { return o.gauge == GaugeFixing::kFirstPoseAndBaseline; },
          [](BundleAdjustmentOptions& o, bool fix) {
            o.gauge = fix ? GaugeFixing::kFirstPoseAndBaseline : GaugeFixing::kNone;
          },
          "Fix the 7 gauge freedoms when poses are free (first pose + one baseline coordinate).")
      .def_rw("points_first", &BundleAdjustmentOptions::points_first,
              "With poses and an intrinsic free and both points and lines: solve with the points first, re-fit "
              "the lines, then solve everything (default True; the C++ steps::PointsFirstApplies).")
      .def_rw("max_line_sigma", &BundleAdjustmentOptions::max_line_sigma,
              "When the cameras move: lines uncertain by more than this fraction of their depth per pixel of "
              "noise stay out of the cameras' solve and are re-fitted after it (default 0.01; 0: every line in; "
              "the C++ steps::HoldOutApplies).")
      .def_rw("weight_lines_by_length", &BundleAdjustmentOptions::weight_lines_by_length,
              "Scale each segment's residuals by √(length / mean length).")
      .def_prop_rw(
          "linear_solver", [](const BundleAdjustmentOptions& o) { return SolverName(o.linear_solver); }, &SetSolver,
          "\"auto\" (default: chosen by problem size and density, see the C++ ChooseLinearSolver), \"sparse_schur\", "
          "\"dense_schur\" or \"iterative_schur\".")
      .def_rw("num_threads", &BundleAdjustmentOptions::num_threads)
      .def_rw("max_iterations", &BundleAdjustmentOptions::max_iterations)
      .def_rw("function_tolerance", &BundleAdjustmentOptions::function_tolerance)
      .def_rw("gradient_tolerance", &BundleAdjustmentOptions::gradient_tolerance)
      .def_rw("parameter_tolerance", &BundleAdjustmentOptions::parameter_tolerance)
      .def_rw("verbose", &BundleAdjustmentOptions::verbose, "Let Ceres' own log through (stderr); off by default.");

  nb::class_<IntrinsicParameterConstraint>(m, "IntrinsicParameterConstraint",
                                           "How well the data determine one freed intrinsic parameter "
                                           "(plucker/ceres/intrinsics_constraint.h).")
      .def_ro("name", &IntrinsicParameterConstraint::name, "COLMAP's name: \"f\", \"cx\", \"k1\", ...")
      .def_ro("index", &IntrinsicParameterConstraint::index, "Index in the camera's params.")
      .def_ro("value", &IntrinsicParameterConstraint::value, "At the solution.")
      .def_ro("sigma", &IntrinsicParameterConstraint::sigma,
              "Standard deviation (the parameter's units), whole problem, structure and poses marginalised; "
              "inf: not determined.")
      .def_ro("corner_shift_px", &IntrinsicParameterConstraint::corner_shift_px,
              "How far 1 sigma of it alone moves the image corner that moves most, pixels.")
      .def_ro("partner", &IntrinsicParameterConstraint::partner,
              "The camera's other freed intrinsic most correlated with it.")
      .def_ro("correlation", &IntrinsicParameterConstraint::correlation)
      .def_ro("poorly_constrained", &IntrinsicParameterConstraint::poorly_constrained,
              "corner_shift_px above 1 px, or sigma infinite.")
      .def_ro("reason", &IntrinsicParameterConstraint::reason);
  nb::class_<CameraIntrinsicsConstraint>(m, "CameraIntrinsicsConstraint")
      .def_ro("camera_id", &CameraIntrinsicsConstraint::camera_id)
      .def_ro("model", &CameraIntrinsicsConstraint::model)
      .def_ro("parameters", &CameraIntrinsicsConstraint::parameters, "The freed ones, in the model's order.");
  nb::class_<IntrinsicsConstraintReport>(m, "IntrinsicsConstraintReport",
                                         "BundleAdjustmentSummary.intrinsics: the freed intrinsics' uncertainty.")
      .def_ro("analysed", &IntrinsicsConstraintReport::analysed)
      .def_ro("not_analysed", &IntrinsicsConstraintReport::not_analysed, "Why not, when intrinsics were freed.")
      .def_ro("point_sigma_px", &IntrinsicsConstraintReport::point_sigma_px, "Measured noise per coordinate.")
      .def_ro("line_sigma_px", &IntrinsicsConstraintReport::line_sigma_px)
      .def_ro("cameras", &IntrinsicsConstraintReport::cameras)
      .def("poorly_constrained", &IntrinsicsConstraintReport::PoorlyConstrainedLines,
           "One line per poorly constrained parameter (empty when all are determined).");

  nb::class_<BundleAdjustmentSummary>(m, "BundleAdjustmentSummary",
                                      "What refine() did (costs are Ceres' ½Σρ(r²); RMS in pixels).")
      .def_ro("num_images", &BundleAdjustmentSummary::num_images)
      .def_ro("num_cameras", &BundleAdjustmentSummary::num_cameras)
      .def_ro("num_points", &BundleAdjustmentSummary::num_points)
      .def_ro("num_lines", &BundleAdjustmentSummary::num_lines)
      .def_ro("num_point_observations", &BundleAdjustmentSummary::num_point_observations)
      .def_ro("num_line_observations", &BundleAdjustmentSummary::num_line_observations)
      .def_ro("num_residuals", &BundleAdjustmentSummary::num_residuals)
      .def_ro("num_free_parameters", &BundleAdjustmentSummary::num_free_parameters)
      .def_ro("unobservable_points", &BundleAdjustmentSummary::unobservable_points,
              "Ids left unchanged (< 2 distinct centres).")
      .def_ro("unobservable_lines", &BundleAdjustmentSummary::unobservable_lines,
              "Ids left unchanged (< 2 distinct centres).")
      .def_ro("initial_cost", &BundleAdjustmentSummary::initial_cost)
      .def_ro("final_cost", &BundleAdjustmentSummary::final_cost)
      .def_ro("initial_rms_point_px", &BundleAdjustmentSummary::initial_rms_point_px)
      .def_ro("final_rms_point_px", &BundleAdjustmentSummary::final_rms_point_px)
      .def_ro("initial_rms_line_px", &BundleAdjustmentSummary::initial_rms_line_px)
      .def_ro("final_rms_line_px", &BundleAdjustmentSummary::final_rms_line_px)
      .def_ro("iterations", &BundleAdjustmentSummary::iterations)
      .def_ro("time_seconds", &BundleAdjustmentSummary::time_seconds)
      .def_prop_ro(
          "termination",
          [](const BundleAdjustmentSummary& s) { return std::string(ceres::TerminationTypeToString(s.termination)); })
      .def_ro("termination_reason", &BundleAdjustmentSummary::termination_reason)
      .def_ro("message", &BundleAdjustmentSummary::message)
      .def_ro("intrinsics", &BundleAdjustmentSummary::intrinsics,
              "With intrinsics freed: how well the data determine each (IntrinsicsConstraintReport).")
      .def("report", &BundleAdjustmentSummary::Report, "The few lines the CLI prints.")
      .def("__repr__", &BundleAdjustmentSummary::Report);

  m.def("refine", &Refine, "model"_a, "options"_a = nb::none(), nb::kw_only(), "progress"_a = nb::none(),
        "on_stage"_a = nb::none(), R"doc(
Refines the model in place with the Ceres bundle adjuster (points, lines and, when the options free
them, poses and intrinsics; options=None is BundleAdjustmentOptions(), the CLI's refine defaults), then recomputes every 3D line's extent and error from its track,
as the CLI's refine step does. Returns the BundleAdjustmentSummary. Points and lines seen from fewer
than two distinct centres are left unchanged and listed in the summary. Raises ModelError (with the
C++ message naming the element) when the model is refused (NaN/Inf, bad references) or Ceres fails.
The GIL is released while it runs.

progress: a callable progress(stage, done, total), e.g. ("triangulate lines", 120, 400), called now and
then while the step runs; None (default) logs a line per stage and the summary on the "plucker" logger
(logging.getLogger("plucker"), INFO: set up logging to see them). on_stage: a callable
on_stage(stage, model) with a copy of the model after the step, stage "refined" (plucker.view.StageRecorder
logs it on rerun's "stage" timeline). An exception raised by either is raised when the step returns.)doc");
}

// ---------------------------------------------------------------------------------------------------
// evaluate: the CLI's evaluation JSON (plucker evaluate --json, run's evaluation.json), produced by the
// CLI's own writer and parsed by Python's json module, so that the keys, their order and the numbers
// (shortest round-trip decimals) are the file's.

nb::dict Evaluate(const Reconstruction* reference, const Reconstruction& estimate, const std::string& frame,
                  const std::string& align, const std::string& match, double max_angle_deg, double max_distance,
                  const std::vector<double>& tau, const std::optional<std::string>& reference_points,
                  const std::optional<std::string>& reference_mesh, double surface_scale, const std::string& unit,
                  int min_views, int surface_samples, int num_threads) {
  // The options as `plucker evaluate` builds them from its flags (tools/plucker/cmd_evaluate.cc).
  evaluation::EvaluationOptions options;
  if (frame != "world" && frame != "normalized") {
    throw nb::value_error(("frame: expected \"world\" or \"normalized\", got '" + frame + "'").c_str());
  }
  options.frame = frame == "world" ? evaluation::EvaluationFrame::kWorld : evaluation::EvaluationFrame::kNormalized;
  if (!evaluation::ParseAlignmentMethod(align, &options.alignment)) {
    throw nb::value_error(("align: expected \"cameras\", \"points\" or \"none\", got '" + align + "'").c_str());
  }
  if (!evaluation::ParseLineMatching(match, &options.matching)) {
    throw nb::value_error(("match: expected \"auto\", \"ids\" or \"geometric\", got '" + match + "'").c_str());
  }
  evaluation::SurfaceUnit surface_unit = evaluation::SurfaceUnit::kModel;
  if (!evaluation::ParseSurfaceUnit(unit, &surface_unit)) {
    throw nb::value_error(("unit: expected \"model\", \"m\" or \"mm\", got '" + unit + "'").c_str());
  }
  if (!(max_angle_deg > 0.0 && max_angle_deg <= 90.0)) throw nb::value_error("max_angle_deg: expected (0, 90]");
  if (!std::isfinite(max_distance) || max_distance < 0.0)
    throw nb::value_error("max_distance: expected ≥ 0 (0: 0.2 S)");
  for (double t : tau) {
    if (!(t > 0.0) || !std::isfinite(t)) throw nb::value_error("tau: expected positive distances");
  }
  if (reference_points && reference_mesh) throw nb::value_error("give reference_points or reference_mesh, not both");
  const bool surface_given = reference_points || reference_mesh;
  if (!reference && !surface_given) {
    throw nb::value_error("give a reference model, reference_points or reference_mesh");
  }
  if (!reference && (frame != "world" || align != "cameras" || match != "auto")) {
    throw nb::value_error("frame, align and match compare with a reference model: give one");
  }
  if (!(surface_scale > 0.0) || !std::isfinite(surface_scale)) throw nb::value_error("surface_scale: expected > 0");
  if (min_views < 0 || surface_samples < 0) throw nb::value_error("min_views, surface_samples: expected ≥ 0");
  options.geometric.max_angle_deg = max_angle_deg;
  options.geometric.max_distance = max_distance;
  for (double t : tau) options.geometric.tau.push_back(evaluation::ToModelLength(t, surface_unit));
  if (reference) ThrowIfError(colmap::ValidateReconstruction(*reference));
  ThrowIfError(colmap::ValidateReconstruction(estimate));
  steps::EvaluateReport report;
  Status status = Status::Ok();
  {
    nb::gil_scoped_release release;
    ReferenceSurface surface;
    if (surface_given) {
      std::vector<std::string> notes;
      status = steps::ReadReferenceSurface(reference_points ? *reference_points : *reference_mesh,
                                           reference_points ? steps::SurfaceAs::kPoints : steps::SurfaceAs::kMesh,
                                           surface_scale, &surface, &notes);
      options.surface = &surface;
      options.surface_options.tau = tau;
      options.surface_options.unit = surface_unit;
      options.surface_options.min_views = min_views;
      options.surface_options.samples = surface_samples;
      options.surface_options.num_threads = num_threads;
    }
    if (status.ok()) {
      status = reference ? steps::Evaluate(*reference, estimate, options, &report)
                         : steps::EvaluateAgainstSurface(estimate, options, &report);
    }
  }
  if (!status.ok()) throw ModelError("evaluate: " + status.message());
  return nb::cast<nb::dict>(nb::module_::import_("json").attr("loads")(evaluation::EvaluationJson(report.evaluation)));
}

// ---------------------------------------------------------------------------------------------------
// simulate

std::tuple<Reconstruction, Reconstruction> Simulate(const std::string& scene, int views, int lines, int points,
                                                    double noise_px, double pose_noise_deg, double pose_noise_frac,
                                                    double point_noise_frac, const std::string& camera_model,
                                                    int cameras, int width, int height, double focal,
                                                    int max_line_track, int max_point_track, uint64_t seed) {
  simulation::SimulationOptions options;
  options.pose_noise_frac = pose_noise_frac;
  options.point_noise_frac = point_noise_frac;
  options.cameras = cameras;
  options.width = width;
  options.height = height;
  options.focal = focal;
  options.scene = scene;
  options.views = views;
  options.lines = lines;
  options.points = points;
  options.noise_px = noise_px;
  options.pose_noise_deg = pose_noise_deg;
  options.camera_model = camera_model;
  options.max_line_track = max_line_track;
  options.max_point_track = max_point_track;
  options.seed = seed;
  Reconstruction input, reference;
  std::string error;
  bool ok = false;
  {
    nb::gil_scoped_release release;
    ok = simulation::SimulateModels(options, &input, &reference, &error);
  }
  if (!ok) throw nb::value_error(("simulate: " + error).c_str());
  return {std::move(input), std::move(reference)};
}

// ---------------------------------------------------------------------------------------------------
// The views of one track, as the pipeline builds them.

const colmap::Camera& CameraOf(const Reconstruction& model, const colmap::Image& image) {
  auto camera = model.cameras.find(image.camera_id);
  if (camera == model.cameras.end() || !camera->second.HasValidParams()) {
    throw ModelError("image " + std::to_string(image.image_id) + ": camera " + std::to_string(image.camera_id) +
                     " is missing or has invalid parameters");
  }
  return camera->second;
}

std::tuple<ArrayOut<double>, ArrayOut<double>, ArrayOut<double>> LineTrackViews(const Reconstruction& model,
                                                                                colmap::line3D_t id) {
  colmap::Line3D line;
  auto found = model.lines3D.find(id);
  if (found != model.lines3D.end()) {
    line = found->second;
  } else {
    const auto tracks = model::LineTracksFromSegments(model);
    auto track = tracks.find(id);
    if (track == tracks.end())
      throw nb::key_error(("line " + std::to_string(id) + ": no such 3D line or track").c_str());
    line.line3D_id = id;
    line.track = track->second;
  }
  std::vector<LineObservation> views;
  std::string error;
  if (!model::LineTrackObservations(model, line, &views, &error)) throw ModelError(error);
  const size_t n = views.size();
  double *cameras, *sizes, *points;
  ArrayOut<double> cameras_out = NewArray<double>({n, 3, 4}, &cameras);
  ArrayOut<double> sizes_out = NewArray<double>({n, 2}, &sizes);
  ArrayOut<double> points_out = NewArray<double>({n, 2, 2}, &points);
  for (size_t i = 0; i < n; ++i) {
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(cameras + 12 * i) = views[i].P;
    sizes[2 * i] = views[i].width;
    sizes[2 * i + 1] = views[i].height;
    if (views[i].points.size() != 2) throw ModelError("line " + std::to_string(id) + ": a view without two endpoints");
    for (int k = 0; k < 2; ++k) Eigen::Map<Eigen::Vector2d>(points + 4 * i + 2 * k) = views[i].points[k];
  }
  return {cameras_out, sizes_out, points_out};
}

std::tuple<ArrayOut<double>, ArrayOut<double>, ArrayOut<double>> PointTrackViews(const Reconstruction& model,
                                                                                 colmap::point3D_t id) {
  auto point = model.points3D.find(id);
  if (point == model.points3D.end())
    throw nb::key_error(("point " + std::to_string(id) + ": no such 3D point").c_str());
  const size_t n = point->second.track.size();
  double *cameras, *sizes, *points;
  ArrayOut<double> cameras_out = NewArray<double>({n, 3, 4}, &cameras);
  ArrayOut<double> sizes_out = NewArray<double>({n, 2}, &sizes);
  ArrayOut<double> points_out = NewArray<double>({n, 2}, &points);
  for (size_t i = 0; i < n; ++i) {
    const colmap::TrackElement& element = point->second.track[i];
    auto image = model.images.find(element.image_id);
    if (image == model.images.end() || element.point2D_idx >= image->second.points2D.size()) {
      throw ModelError("point " + std::to_string(id) + ": track element (" + std::to_string(element.image_id) + ", " +
                       std::to_string(element.point2D_idx) + ") is not in the model");
    }
    const colmap::Camera& camera = CameraOf(model, image->second);
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(cameras + 12 * i) =
        model::PinholeProjection(camera, image->second);
    sizes[2 * i] = static_cast<double>(camera.width);
    sizes[2 * i + 1] = static_cast<double>(camera.height);
    Eigen::Map<Eigen::Vector2d>(points + 2 * i) =
        model::ToPinholeImage(camera, image->second.points2D[element.point2D_idx].xy);
  }
  return {cameras_out, sizes_out, points_out};
}

}  // namespace

void BindPipeline(nb::module_& m) {
  nb::class_<TriangulationReport>(m, "TriangulationReport", "What triangulate() did.")
      .def_ro("line_tracks", &TriangulationReport::line_tracks, "Line tracks considered (≥ 1 segment).")
      .def_ro("lines_triangulated", &TriangulationReport::lines_triangulated)
      .def_ro("lines_skipped", &TriangulationReport::lines_skipped, "One message per skipped track, naming it.")
      .def_ro("point_tracks", &TriangulationReport::point_tracks)
      .def_ro("points_triangulated", &TriangulationReport::points_triangulated)
      .def_ro("points_removed", &TriangulationReport::points_removed, "One message per removed point, naming it.")
      .def("__repr__", [](const TriangulationReport& r) {
        return "TriangulationReport(lines " + std::to_string(r.lines_triangulated) + "/" +
               std::to_string(r.line_tracks) + ", points " + std::to_string(r.points_triangulated) + "/" +
               std::to_string(r.point_tracks) + ")";
      });

  m.def("triangulate", &Triangulate, "model"_a, "lines"_a = "ml", "points"_a = kDefaultPointTriangulator, nb::kw_only(),
        "progress"_a = nb::none(), "on_stage"_a = nb::none(), R"doc(
Triangulates the model in place, cameras and poses fixed, as the CLI's `triangulate` does: first every
3D point from its track with `points` ("trifocal" default, "dlt", "two-view", "ml", "trifocal-dense";
None keeps the points), removing those that fail; then every line track (segments sharing a
LINE3D_ID) with `lines` ("ml" default: maximum likelihood from OPTa; "opta", "lina", "lin",
"opta-enum"), replacing lines3D with the results (line, extent p1/p2, mean endpoint error in pixels).
Observations of distorted cameras are first mapped to the pinhole image. A track that fails is reported
by id in the returned TriangulationReport and skipped; the rest completes. ModelError if the model is
invalid. The GIL is released while it runs.

progress: a callable progress(stage, done, total), e.g. ("triangulate lines", 120, 400), called now and
then while the step runs; None (default) logs a line per stage and the summary on the "plucker" logger
(logging.getLogger("plucker"), INFO: set up logging to see them). on_stage: a callable
on_stage(stage, model) with a copy of the model after the step, stage "triangulated" (plucker.view.StageRecorder
logs it on rerun's "stage" timeline). An exception raised by either is raised when the step returns.)doc");

  BindRefine(m);

  m.def("evaluate", &Evaluate, "reference"_a.none(), "estimate"_a, "frame"_a = "world", "align"_a = "cameras",
        "match"_a = "auto", "max_angle_deg"_a = 15.0, "max_distance"_a = 0.0, "tau"_a = std::vector<double>(),
        "reference_points"_a = nb::none(), "reference_mesh"_a = nb::none(), "surface_scale"_a = 1.0, "unit"_a = "model",
        "min_views"_a = 4, "surface_samples"_a = 0, "num_threads"_a = 0, R"doc(
Compares an estimated model with a reference, as `plucker evaluate --json` does (same options, same
defaults), and returns that document as a dict: the CLI's writer, parsed, so the keys, their order and
the numbers are the file's (plucker_version, frame, aligned, alignment_rms_center, lines {count,
reference_count, rms_qr, median_qr, ..., per_line [{id, d_qr, d_orth, d_euclid, angle_deg, distance,
endpoint_distance}], match, geometric}, points {..., per_point}, reprojection {...}, alignment, ...;
a number that is not finite is None with a sibling "<key>_reason").

frame:  "world" (as given, like the paper's Table 4) or "normalized" (the reference's camera centres'
        centroid at the origin, mean distance 1).
align:  "cameras" (default: the similarity that best maps the estimate's camera centres onto the
        reference's — the gauge of refined poses), "points" (by POINT3D_ID) or "none".
match:  "auto" (default: by LINE3D_ID when the maps share ids, else by geometry), "ids" or "geometric"
        (a least-cost one-to-one assignment by d_QR among pairs within max_angle_deg and max_distance
        (0: 0.2 S, S the scene scale) that overlap; then coverage at each tau (default S × 0.001, 0.005,
        0.01)).
Units: d_qr, d_orth in radians, angles in degrees, distances in the frame's units, reprojection in
pixels. ModelError for invalid models or a geometric match without lines.

Dense ground truth, as `plucker evaluate --reference-points/--reference-mesh` (LIMAP's protocol; keys
under lines.surface): reference_points a point cloud or reference_mesh a triangle mesh, a .ply or .obj
path, in the reference's world frame, coordinates multiplied by surface_scale; the estimate's lines seen
in at least min_views images; at each tau (in unit: "mm" or "m" for a model in metres, "model" for its
own units; default 1, 5, 10 mm) recall, precision, length precision, inliers, track-length bins and
per-line values; measured exactly (surface_samples 0) or at LIMAP's N midpoints. reference may be None
with a surface: the estimate is then not aligned and the dict holds only the surface part. ModelError
naming the file for a surface that does not read.)doc");

  m.def("simulate", &Simulate, nb::kw_only(), "scene"_a = "planes", "views"_a = 8, "lines"_a = 40, "points"_a = 200,
        "noise_px"_a = 0.5, "pose_noise_deg"_a = 0.0, "pose_noise_frac"_a = 0.0, "point_noise_frac"_a = 0.02,
        "camera_model"_a = "PINHOLE", "cameras"_a = 0, "width"_a = 0, "height"_a = 0, "focal"_a = 0.0,
        "max_line_track"_a = 0, "max_point_track"_a = 0, "seed"_a = 1, R"doc(
A simulated model pair, as `plucker simulate` writes it: returns (input, reference). reference is the
exact scene; input has noise_px of Gaussian noise on every keypoint and segment endpoint, perturbed
points (and poses with pose_noise_deg), and its line tracks carried by the segments' LINE3D_IDs only
(to be triangulated). scene "planes" (the paper's two walls), "box" or "volume". The options are
SimulationOptions' (plucker/simulation/model_simulation.h): pose_noise_frac moves the input camera centres
by 2× it, point_noise_frac offsets the input points (RMS 2× it), cameras = N > 0 shares N cameras among
the images, width/height/focal 0 take the scene's defaults, max_*_track = N > 0 keeps the N nearest
images of each track. ValueError names a bad option (as its CLI flag).)doc");

  m.def("line_track_views", &LineTrackViews, "model"_a, "line3D_id"_a, R"doc(
The views of one line track as the pipeline gives them to the triangulators: (cameras (N, 3, 4),
image_sizes (N, 2), observations (N, 2, 2) segment endpoints), with P = K·[R | t] and the endpoints
mapped to the pinhole image of distorted cameras. triangulate_line(*line_track_views(model, id), method)
returns what triangulate(model) computes for that track. The track comes from lines3D, else from the
segments naming the id.)doc");
  m.def("point_track_views", &PointTrackViews, "model"_a, "point3D_id"_a, R"doc(
The views of one point track as the pipeline gives them to the triangulators: (cameras (N, 3, 4),
image_sizes (N, 2), observations (N, 2) in the pinhole image). Pass them as
triangulate_point(cameras, observations, image_sizes, method).)doc");
}

}  // namespace plucker::python
