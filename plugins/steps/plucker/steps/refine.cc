#include "plucker/steps/refine.h"

#include <ceres/iteration_callback.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "plucker/base/parallel_for.h"
#include "plucker/base/steady_clock.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_views.h"
#include "plucker/model/poorly_determined_lines.h"
#include "plucker/model/residual_scale.h"

namespace plucker {
namespace steps {

BundleAdjustmentOptions DefaultRefineOptions() {
  BundleAdjustmentOptions options;
  options.constant_poses = true;
  options.refine_focal_length = false;
  options.refine_principal_point = false;
  options.refine_extra_params = false;
  SetSharedLoss(AutomaticLoss(), &options);  // `auto` (ResidualLoss): plain while the cameras are held
  return options;
}

namespace {

// Solver iterations as StageProgress calls.
class IterationProgress : public ceres::IterationCallback {
 public:
  IterationProgress(const StageProgress& progress, int max_iterations)
      : progress_(progress), max_iterations_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    progress_("refine", summary.iteration, max_iterations_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const StageProgress& progress_;
  int max_iterations_;
};

// The cameras and poses of a model, without its points and lines (what CameraMotion compares).
colmap::Reconstruction CamerasAndPoses(const colmap::Reconstruction& model) {
  colmap::Reconstruction poses;
  poses.cameras = model.cameras;
  for (const auto& [id, image] : model.images) {
    colmap::Image copy;
    copy.image_id = image.image_id;
    copy.name = image.name;
    copy.camera_id = image.camera_id;
    copy.cam_from_world = image.cam_from_world;
    poses.images.emplace(id, std::move(copy));
  }
  return poses;
}

CameraMotion MotionBetween(const colmap::Reconstruction& before, const colmap::Reconstruction& after) {
  CameraMotion motion;
  motion.poses = evaluation::CompareCameras(before, after, Eigen::Matrix4d::Identity());
  for (const auto& [id, camera] : after.cameras) {
    const colmap::Camera& old = before.cameras.at(id);
    if (old.params != camera.params) ++motion.cameras_changed;
    // COLMAP's parameter layout: the focal length(s) first, then the principal point, then the extras.
    const size_t num_focal = static_cast<size_t>(colmap::CameraModelNumFocalParams(camera.model_id));
    if (old.params.size() != camera.params.size() || camera.params.size() < num_focal + 2) continue;
    for (size_t i = 0; i < num_focal; ++i) {
      if (old.params[i] != 0.0) {
        motion.max_focal_change = std::max(motion.max_focal_change, std::abs(camera.params[i] / old.params[i] - 1.0));
      }
    }
    const double shift = std::hypot(camera.params[num_focal] - old.params[num_focal],
                                    camera.params[num_focal + 1] - old.params[num_focal + 1]);
    motion.max_principal_point_shift_px = std::max(motion.max_principal_point_shift_px, shift);
  }
  return motion;
}

// A kind's automatic loss made explicit (ResidualLoss): the plain loss when `plain`, else its
// scale_px raised to kAutoLossSigmas · σ̂ (a kind without observations keeps its floor).
ResidualLoss ResolvedLoss(ResidualLoss loss, bool plain, const model::KindResidualScale& scale) {
  if (!loss.automatic) return loss;
  loss.automatic = false;
  if (plain) return ResidualLoss{RobustLoss::kNone, loss.scale_px, false};
  if (std::isfinite(scale.sigma_px)) loss.scale_px = std::max(loss.scale_px, kAutoLossSigmas * scale.sigma_px);
  return loss;
}

}  // namespace

BundleAdjustmentOptions ResolveLossScales(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model,
                                          LossScaleReport* report) {
  *report = LossScaleReport();
  BundleAdjustmentOptions resolved = options;
  const ResidualLoss point = PointLoss(options);
  const ResidualLoss line = LineLoss(options);
  const bool plain = AutomaticLossIsPlain(options);
  if ((point.automatic || line.automatic) && !plain) {
    report->measured = true;
    report->scales = model::MeasureResidualScales(model);
  }
  resolved.point_loss = report->point_loss = ResolvedLoss(point, plain, report->scales.points);
  resolved.line_loss = report->line_loss = ResolvedLoss(line, plain, report->scales.lines);
  return resolved;
}

bool PointsFirstApplies(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model) {
  if (!options.points_first || options.constant_poses || HoldsAllIntrinsics(options) || model.points3D.empty() ||
      model.lines3D.empty()) {
    return false;
  }
  std::map<colmap::image_t, int> points_seen;
  for (const auto& [id, point] : model.points3D) {
    for (const colmap::TrackElement& element : point.track) ++points_seen[element.image_id];
  }
  for (const auto& [id, line] : model.lines3D) {
    for (const colmap::LineTrackElement& element : line.track) {
      if (points_seen[element.image_id] < kPointsFirstMinPointsPerImage) return false;
    }
  }
  return true;
}

bool HoldOutApplies(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model) {
  return (!options.constant_poses || !HoldsAllIntrinsics(options)) && options.max_line_sigma > 0.0 &&
         !model.lines3D.empty();
}

namespace {

// The poorly determined lines taken out of `model` (their segments keep their LINE3D_IDs, in no track the
// adjuster reads) and returned. None when that would leave the model with neither points nor lines.
std::map<colmap::line3D_t, colmap::Line3D> HoldOutPoorlyDeterminedLines(double max_line_sigma,
                                                                        colmap::Reconstruction* model) {
  std::map<colmap::line3D_t, colmap::Line3D> held;
  const std::vector<colmap::line3D_t> ids = model::FindPoorlyDeterminedLines(*model, max_line_sigma);
  if (model->points3D.empty() && ids.size() == model->lines3D.size()) return held;
  for (colmap::line3D_t id : ids) {
    auto node = model->lines3D.extract(id);
    held.insert(std::move(node));
  }
  return held;
}

// Each line of `lines` re-fitted alone to the model's cameras (held): the maximum-likelihood line of its
// segments in the pinhole image (plucker/ceres/line_ml.h), started from where it is, under the plain
// loss, as the adjuster would solve it with everything else held; in parallel over lines. A line whose
// re-fit fails (e.g. fewer than two distinct centres) stays as it was.
void RefitLines(const colmap::Reconstruction& model, std::vector<colmap::Line3D*> lines, int num_threads) {
  const model::ImageProjections projections = model::MakeImageProjections(model);
  ParallelFor(static_cast<int>(lines.size()), num_threads, [&](int i) {
    colmap::Line3D& line = *lines[static_cast<size_t>(i)];
    std::vector<LineObservation> views;
    std::string error;
    if (!model::LineTrackObservations(model, projections, line, &views, &error)) return;
    LineMlOptions ml;
    ml.start = line.line;
    // No degeneracy check: it judges a start of its own (OPTa's), and this line is the start. A line
    // whose planes nearly coincide only moves where the data say.
    ml.triangulation.min_plane_angle_deg = 0.0;
    const LineMlResult refitted = RefineLineMl(views, ml);
    if (refitted.triangulation.ok()) line.line = refitted.triangulation.line;
  });
}

// Puts the held-out lines back, each re-fitted to the model's (now solved) cameras.
void RefitHeldOutLines(std::map<colmap::line3D_t, colmap::Line3D> held, int num_threads,
                       colmap::Reconstruction* model) {
  if (held.empty()) return;
  std::vector<colmap::Line3D*> lines;
  for (auto& [id, line] : held) lines.push_back(&line);
  RefitLines(*model, std::move(lines), num_threads);
  model->lines3D.merge(held);
}

// The points-first pass and the lines' re-fit (PointsFirstApplies) on `model`: the points alone move the
// cameras, then each line is re-fitted to them with everything else held (each line its own problem,
// under the plain loss, as the automatic loss would choose with the cameras held).
Status SolvePointsFirst(const BundleAdjustmentOptions& options, colmap::Reconstruction* model, RefineReport* report) {
  colmap::Reconstruction points_only = *model;
  points_only.lines3D.clear();  // their segments stay, in no track the adjuster reads
  report->points_first = true;
  double start = SteadySeconds();
  BundleAdjustmentOptions first = options;
  first.analyse_intrinsics = false;  // its cameras are not the result
  first.function_tolerance = std::max(options.function_tolerance, kPointsFirstFunctionTolerance);
  report->points_first_pass = AdjustBundle(first, &points_only);
  report->seconds_points_first = SteadySeconds() - start;
  if (!report->points_first_pass.ok) {
    return Status::Error("refinement failed (points-first pass): " + report->points_first_pass.message);
  }
  model->cameras = points_only.cameras;
  for (auto& [id, image] : model->images) image.cam_from_world = points_only.images.at(id).cam_from_world;
  model->points3D = std::move(points_only.points3D);
  start = SteadySeconds();
  std::vector<colmap::Line3D*> lines;
  for (auto& [id, line] : model->lines3D) lines.push_back(&line);
  RefitLines(*model, std::move(lines), options.num_threads);
  report->seconds_line_refit = SteadySeconds() - start;
  return Status::Ok();
}

// The passes (PointsFirstApplies, HoldOutApplies) on a copy of `model`, which is replaced only when every
// pass succeeds: the points-first pass and the lines' re-fit, then the joint pass without the poorly
// determined lines, then their re-fit. An error only from the points-first pass; the joint pass's outcome
// is report->summary.
Status SolveInPasses(const BundleAdjustmentOptions& options, bool points_first, colmap::Reconstruction* model,
                     RefineReport* report) {
  colmap::Reconstruction work = *model;
  if (points_first) {
    if (Status status = SolvePointsFirst(options, &work, report); !status.ok()) return status;
  }
  std::map<colmap::line3D_t, colmap::Line3D> held;
  double start = SteadySeconds();
  if (HoldOutApplies(options, work)) {
    report->max_line_sigma = options.max_line_sigma;
    held = HoldOutPoorlyDeterminedLines(options.max_line_sigma, &work);
  }
  for (const auto& [id, line] : held) report->held_out_lines.push_back(id);
  report->seconds_hold_out = SteadySeconds() - start;
  start = SteadySeconds();
  report->summary = AdjustBundle(options, &work);
  report->seconds_joint = SteadySeconds() - start;
  if (!report->summary.ok) return Status::Ok();
  start = SteadySeconds();
  RefitHeldOutLines(std::move(held), options.num_threads, &work);
  report->seconds_held_out_refit = SteadySeconds() - start;
  *model = std::move(work);
  return Status::Ok();
}

}  // namespace

Status Refine(const BundleAdjustmentOptions& options_in, colmap::Reconstruction* model, RefineReport* report,
              const StageProgress& progress) {
  *report = RefineReport();
  BundleAdjustmentOptions options = ResolveLossScales(options_in, *model, &report->losses);
  IterationProgress iterations(progress, options.max_iterations);
  if (progress) options.callbacks.push_back(&iterations);
  const colmap::Reconstruction before = CamerasAndPoses(*model);
  const bool points_first = PointsFirstApplies(options, *model);
  if (points_first || HoldOutApplies(options, *model)) {
    if (Status status = SolveInPasses(options, points_first, model, report); !status.ok()) return status;
  } else {
    const double start = SteadySeconds();
    report->summary = AdjustBundle(options, model);
    report->seconds_joint = SteadySeconds() - start;
  }
  const BundleAdjustmentSummary& summary = report->summary;
  if (!summary.ok) return Status::Error("refinement failed: " + summary.message);
  for (colmap::point3D_t id : summary.unobservable_points) {
    report->warnings.push_back("point " + std::to_string(id) +
                               " is unobservable (fewer than two distinct centres); left as is");
  }
  for (colmap::line3D_t id : summary.unobservable_lines) {
    report->warnings.push_back("line " + std::to_string(id) +
                               " is unobservable (fewer than two distinct centres); left as is");
  }
  model::UpdateLineExtents(model);
  report->motion = MotionBetween(before, *model);
  return Status::Ok();
}

Status RefineWithFiltering(const BundleAdjustmentOptions& options, const model::ObservationFilterOptions& filter,
                           colmap::Reconstruction* model, RefineReport* report, const StageProgress& progress) {
  *report = RefineReport();
  colmap::Reconstruction work = *model;
  RefineReport first;
  if (Status status = Refine(options, &work, &first, progress); !status.ok()) return status;
  const model::ObservationFilterReport filtered = model::FilterObservations(filter, &work);
  RefineReport second;
  if (Status status = Refine(options, &work, &second, progress); !status.ok()) {
    return Status::Error(status.message() + " (second pass, after filtering)");
  }
  *report = std::move(second);
  report->filtered = true;
  report->first_pass = std::move(first.summary);
  report->filter = filtered;
  report->motion = MotionBetween(CamerasAndPoses(*model), work);
  *model = std::move(work);
  return Status::Ok();
}

Status RefineWithFiltering(const BundleAdjustmentOptions& options,
                           const std::optional<model::ObservationFilterOptions>& filter, colmap::Reconstruction* model,
                           RefineReport* report, const StageProgress& progress) {
  return filter ? RefineWithFiltering(options, *filter, model, report, progress)
                : Refine(options, model, report, progress);
}

}  // namespace steps
}  // namespace plucker
