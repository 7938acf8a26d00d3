#pragma once

// Step: refine a model in place with the Ceres bundle adjuster (plucker/ceres/bundle_adjuster.h).
//
// Stages (StageProgress): "refine", counting solver iterations out of options.max_iterations.
//
// Example:
//   BundleAdjustmentOptions options = steps::DefaultRefineOptions();  // poses and intrinsics held
//   options.constant_poses = false;                                   // --refine-poses
//   steps::RefineReport report;
//   Status status = steps::Refine(options, &model, &report);
//   if (!status.ok()) std::cerr << status.message() << "\n";   // refused or failed: model untouched
//   std::cerr << report.summary.Report();

#include <optional>
#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/camera_comparison.h"
#include "plucker/model/observation_filter.h"
#include "plucker/model/residual_scale.h"
#include "plucker/steps/stage_progress.h"

namespace plucker {
namespace steps {

// How far a refinement moved the cameras, in the model's own frame (the adjuster fixes the gauge by the
// first pose and one coordinate of a second, so the frame does not drift): per image, the centre shift
// (model units) and the rotation change (degrees), camera_comparison.h's measures between the poses
// before and after; per camera, the relative focal length change and the principal point shift.
struct CameraMotion {
  evaluation::CameraEvaluation poses;  // centre = shift, rotation_deg = rotation change
  double max_focal_change = 0.0;       // max over cameras of |f_after / f_before − 1| (each focal parameter)
  double max_principal_point_shift_px = 0.0;
  int cameras_changed = 0;  // cameras with any parameter changed
};

// The losses a refinement solved with, each kind's scale explicit (automatic resolved).
struct LossScaleReport {
  bool measured = false;  // some kind's scale came from the model's residuals (then `scales` holds them)
  model::ResidualScales scales;
  ResidualLoss point_loss;
  ResidualLoss line_loss;
};

// An automatic loss flattens at this many σ̂: 2 σ̂ is 3.5 σ for points and 3.1 σ for segments under
// Gaussian noise of σ per coordinate (model/residual_scale.h), beyond all but ~0.2 % of ordinary
// residuals, so these stay in the loss's quadratic part and only the outliers are discounted.
constexpr double kAutoLossSigmas = 2.0;

// `options` with every automatic loss decided (ResidualLoss, bundle_adjustment_options.h): the plain loss
// when the cameras are held, else Cauchy at max(scale_px, kAutoLossSigmas · σ̂ of its kind on
// `model`, model/residual_scale.h), measured on the model about to be solved (RefineWithFiltering
// measures again before its second pass).
BundleAdjustmentOptions ResolveLossScales(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model,
                                          LossScaleReport* report);

struct RefineReport {
  BundleAdjustmentSummary summary;
  LossScaleReport losses;
  CameraMotion motion;
  // Points and lines seen from fewer than two distinct centres, left as they were, one message each.
  std::vector<std::string> warnings;
  // RefineWithFiltering only: the first pass's summary and what the filter took out; `summary` is then
  // the second pass's, and `motion` goes from the input to the end.
  bool filtered = false;
  BundleAdjustmentSummary first_pass;
  model::ObservationFilterReport filter;
  // The points-first pass (PointsFirstApplies): its summary (points alone, no lines); `summary` is then
  // the joint pass's, which starts from the cameras this pass left and the lines re-fitted to them.
  bool points_first = false;
  BundleAdjustmentSummary points_first_pass;
  // The lines kept out of the cameras' solve as poorly determined (BundleAdjustmentOptions::
  // max_line_sigma, HoldOutPoorlyDeterminedLines), ascending ids; each was re-fitted alone afterwards
  // to the cameras that solve gave (its own maximum-likelihood problem, plucker/ceres/line_ml.h).
  std::vector<colmap::line3D_t> held_out_lines;
  double max_line_sigma = 0.0;  // the limit that chose them (0: HoldOutApplies was false)
  // Wall time of each part (s): the points-first pass and the lines' re-fit after it, the search for
  // poorly determined lines, the joint pass (`summary`, its analysis of the intrinsics included) and
  // the held-out lines' re-fit. Zero for a part that did not run.
  double seconds_points_first = 0.0;
  double seconds_line_refit = 0.0;
  double seconds_hold_out = 0.0;
  double seconds_joint = 0.0;
  double seconds_held_out_refit = 0.0;
};

// Images that a line observes need this many points of their own for the points-first pass: the pass
// solves each such pose (and the shared intrinsics) from its points alone, which must determine it.
constexpr int kPointsFirstMinPointsPerImage = 20;

// The points-first pass stops when an iteration changes the cost by less than this fraction (or at the
// caller's tolerance, if looser): its cameras are the joint pass's start, not the result, and the joint
// pass goes on at the caller's tolerance. On Herz-Jesus-P25 (2 threads, a map of 3,183 lines) the pass
// took 30 iterations (6.1 s) at 1e-6 and 9 (1.7 s) at 1e-4; the joint pass then took 15 and 17, and the
// cameras ended within 0.001 mm of each other (5.883 mm centre RMS against the truth) at final costs
// 1e-5 apart. On castle-P30: 9.7 → 7.7 s in all, 39.3 → 37.4 mm.
constexpr double kPointsFirstFunctionTolerance = 1e-4;

// Whether Refine solves with the points first (BundleAdjustmentOptions::points_first): the poses and
// some intrinsic are free, the model has points and lines, and every image that observes a line sees at
// least kPointsFirstMinPointsPerImage points. Why: started from a mapper's model, the joint problem can
// stall where the points alone do not. On Herz-Jesus-P25 (principal point freed, plain loss)
// Levenberg-Marquardt stopped after 13 iterations (5 of them rejected steps) with the principal point
// moved 0.3 px, at a cost 2.9 % above the one it reaches from the points-only cameras, where the
// principal point has moved ~7.5 px, as with the points alone, and the centres are 3x closer to the
// truth. 300 iterations at tolerance 1e-12 or Ceres' inner iterations do not get it out; leaving out
// the 34 lines longer than half the scene (extents from near end-on views) does, holding them
// constant does not (docs/ceres.md). The pass is the cure measured, not a diagnosis of the mechanism.
bool PointsFirstApplies(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model);

// Whether Refine keeps poorly determined lines out of the cameras' solve: the cameras move (poses or an
// intrinsic free), max_line_sigma > 0 and the model has lines. Which lines: model/poorly_determined_lines.h,
// measured on the model the joint pass starts from (after the points-first pass when that runs). Why:
// such a line fits its segments at any of a range of depths or directions, so it adds nothing to the
// cameras but a nearly flat block that slows Levenberg–Marquardt, and it can hold the cameras where a
// wrong depth fits best. On Strecha's scenes (default loss) the limit 0.01 holds out ~5 % and ~9 % of
// the mapped lines, changes the cameras by about 1 % and shortens the joint pass (docs/ceres.md, where
// the limit was chosen between 0.005 and 0.02).
bool HoldOutApplies(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model);

// The refinement step's defaults, the one set that `plucker refine` / `run` without flags, Python's
// BundleAdjustmentOptions() and refine(model), and RunOptions use: points and lines refined, poses and
// intrinsics held (constant_poses; refine_focal_length, refine_principal_point and
// refine_extra_params all off, so that each flag frees one kind: --refine-focal is
// refine_focal_length, --refine-intrinsics COLMAP's focal + extra parameters), the loss `auto`
// (ResidualLoss: Cauchy at a measured scale once the cameras move, plain while they are held), all
// cores, Ceres' tolerances of BundleAdjustmentOptions. (BundleAdjustmentOptions' own defaults are
// COLMAP's bundle adjuster's, everything refined: the adjuster as a library component.)
BundleAdjustmentOptions DefaultRefineOptions();

// Two passes with filtering between them (model/observation_filter.h): Refine, FilterObservations,
// Refine again from where the first pass left the model. The model is changed only when both passes
// succeed.
Status RefineWithFiltering(const BundleAdjustmentOptions& options, const model::ObservationFilterOptions& filter,
                           colmap::Reconstruction* model, RefineReport* report, const StageProgress& progress = {});
// RefineWithFiltering with `filter`, Refine without: what `refine` and `run` do for --filter-outliers.
Status RefineWithFiltering(const BundleAdjustmentOptions& options,
                           const std::optional<model::ObservationFilterOptions>& filter, colmap::Reconstruction* model,
                           RefineReport* report, const StageProgress& progress = {});

// Runs the adjuster (three passes when PointsFirstApplies: points alone, the lines re-fitted with the
// cameras held, then everything; one otherwise; with HoldOutApplies the poorly determined lines sit out
// the last and are re-fitted after it); afterwards the lines' extents follow their
// observations again (poses and lines moved). An error, with the model untouched, when the adjuster refuses the model
// or Ceres fails.
Status Refine(const BundleAdjustmentOptions& options, colmap::Reconstruction* model, RefineReport* report,
              const StageProgress& progress = {});

}  // namespace steps
}  // namespace plucker
