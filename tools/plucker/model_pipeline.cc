#include "model_pipeline.h"

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "plucker/base/counted.h"
#include "plucker/base/steady_clock.h"

namespace plucker::cli {

namespace fs = std::filesystem;

namespace {

bool Say(const Status& status, const char* command) {
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool Keep(const Status& status, std::string* error) {
  if (!status.ok()) *error = status.message();
  return status.ok();
}

// At most `limit` of `lines`, then how many more there are.
void PrintSome(const std::vector<std::string>& lines, const char* command, const char* prefix, size_t limit = 10) {
  for (size_t i = 0; i < lines.size() && i < limit; ++i)
    std::cerr << "plucker " << command << ": " << prefix << lines[i] << "\n";
  if (lines.size() > limit) {
    std::cerr << "plucker " << command << ": ... and " << lines.size() - limit << " more like these\n";
  }
}

}  // namespace

bool CheckOutputDirectory(const std::string& output, const std::vector<std::string>& inputs, bool overwrite,
                          std::string* error) {
  return Keep(steps::CheckOutputDirectory(output, inputs, overwrite), error);
}

bool LockOutputOrSay(const std::string& output, colmap::DirectoryLock* lock, const char* command) {
  return Say(colmap::DirectoryLock::Acquire(output, lock), command);
}

bool CheckOutputFile(const std::string& option, const std::string& output, const std::vector<std::string>& inputs,
                     bool overwrite, std::string* error) {
  return Keep(steps::CheckOutputFile(option, output, inputs, overwrite), error);
}

bool MakeDirectories(const std::string& path, std::string* error) { return Keep(steps::MakeDirectories(path), error); }

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command) {
  return Say(colmap::ReadModel(dir, model), command);
}

bool CheckImagesDirectoryOrSay(const std::string& dir, const char* command) {
  return Say(steps::CheckImagesDirectory(dir), command);
}

bool ReadInputOrSay(const std::string& dir, InputChecks checks, colmap::ModelFormat output_format, ModelInput* input,
                    const char* command) {
  return Say(steps::ReadInput(dir, checks, output_format, input), command);
}

bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command, const colmap::ImageMaps& maps,
                     const std::vector<colmap::FileContents>& extra_files, const colmap::LineDescriptors* descriptors) {
  return Say(steps::WriteModel(dir, model, format, maps, extra_files, descriptors), command);
}

bool ReadSegmentCompanionsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                                steps::SegmentCompanions* companions, const char* command) {
  return Say(steps::ReadSegmentCompanions(dir, model, companions), command);
}

bool ReadLineDescriptorsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                              colmap::LineDescriptors* descriptors, bool* found, const char* command) {
  return Say(steps::ReadLineDescriptors(dir, model, descriptors, found), command);
}

Progress::Progress(bool quiet)
    : quiet_(quiet), terminal_(::isatty(::fileno(stderr)) == 1), start_(SteadySeconds()), last_line_(start_) {}

void Progress::Update(const std::string& stage, int done, int total) {
  if (quiet_) return;
  if (terminal_) {
    std::fprintf(stderr, "\r%s %d/%d  %.1f s   ", stage.c_str(), done, total, SteadySeconds() - start_);
    std::fflush(stderr);
    shown_ = true;
    return;
  }
  // A log file gets whole lines: one when the stage ends, and one every kLogInterval seconds meanwhile.
  constexpr double kLogInterval = 10.0;
  const double now = SteadySeconds();
  if (done < total && now - last_line_ < kLogInterval) return;
  std::fprintf(stderr, "%s %d/%d  %.1f s\n", stage.c_str(), done, total, now - start_);
  last_line_ = now;
}

void Progress::Done() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
  last_line_ = SteadySeconds();
}

steps::StageProgress Progress::AsStageProgress() {
  return [this](const std::string& stage, int done, int total) {
    if (stage != stage_) Done();  // one line per stage
    stage_ = stage;
    Update(stage, done, total);
  };
}

void PrintTriangulation(const steps::TriangulateReport& report, bool quiet, const char* command) {
  if (report.points_done) {
    for (const std::string& skipped : report.points.skipped)
      std::cerr << "plucker " << command << ": removed " << skipped << "\n";
    PrintSome(report.points.notes, command, "");
  }
  if (report.lines_done) {
    for (const std::string& skipped : report.lines.skipped)
      std::cerr << "plucker " << command << ": skipped " << skipped << "\n";
    PrintSome(report.lines.notes, command, "", 5);
  }
  if (!quiet) std::cerr << report.Summary();
}

bool TriangulateStep(const TriangulateOptions& options, colmap::Reconstruction* model, const char* command) {
  Progress progress(options.quiet);
  steps::TriangulateReport report;
  const Status status = steps::Triangulate(options, model, &report, progress.AsStageProgress());
  progress.Done();
  if (!Say(status, command)) return false;
  PrintTriangulation(report, options.quiet, command);
  return true;
}

void PrintRefinement(const steps::RefineReport& report, bool quiet, const char* command) {
  for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
  if (quiet) return;
  std::cerr << report.summary.Report();
  if (report.losses.measured) {  // --loss auto: the scales it measured and chose
    const auto print = [](const char* kind, const ResidualLoss& loss, const model::KindResidualScale& scale) {
      if (scale.observations == 0) return;
      std::fprintf(stderr, "  %s loss (auto): %s at %.3f px (residual scale %.3f px over %d observations)\n", kind,
                   loss.loss == RobustLoss::kCauchy ? "cauchy" : "none", loss.scale_px, scale.sigma_px,
                   scale.observations);
    };
    print("points", report.losses.point_loss, report.losses.scales.points);
    print("lines", report.losses.line_loss, report.losses.scales.lines);
  }
  if (report.points_first) {  // the summary above is the joint pass's, started where this one ended
    const BundleAdjustmentSummary& first = report.points_first_pass;
    std::fprintf(stderr,
                 "  points first: cost %.6e -> %.6e in %d iterations, %.3f s; the lines re-fitted to those cameras, "
                 "then the joint pass above\n",
                 first.initial_cost, first.final_cost, first.iterations, first.time_seconds);
  }
  if (!report.held_out_lines.empty()) {
    std::fprintf(stderr,
                 "  %s poorly determined by their views (sigma above %g of their depth per px) kept out of the "
                 "cameras' solve, then re-fitted to its cameras\n",
                 Counted(static_cast<int>(report.held_out_lines.size()), "line").c_str(), report.max_line_sigma);
  }
  if (report.points_first || report.max_line_sigma > 0.0) {  // several parts: each one's time
    std::string parts;
    char part[96];
    const auto add = [&](const char* name, double seconds) {
      std::snprintf(part, sizeof(part), "%s%s %.2f s", parts.empty() ? "" : ", ", name, seconds);
      parts += part;
    };
    if (report.points_first) add("points first", report.seconds_points_first);
    if (report.points_first) add("lines re-fitted", report.seconds_line_refit);
    if (report.max_line_sigma > 0.0) add("poorly determined lines found", report.seconds_hold_out);
    add("joint pass", report.seconds_joint);
    if (!report.held_out_lines.empty()) add("held-out lines re-fitted", report.seconds_held_out_refit);
    std::fprintf(stderr, "  time: %s\n", parts.c_str());
  }
  // How far the cameras moved, when they could (the summary says cost and RMS only).
  if (report.filtered) {
    const auto print = [](const char* kind, const model::ObservationFilterKindReport& f) {
      if (f.observations == 0) return;
      std::fprintf(stderr,
                   "  filtered between passes, %s: sigma %.3f px, threshold %.3f px: %d of %d observations out, %d %s "
                   "removed\n",
                   kind, f.sigma_px, f.threshold_px, f.observations_removed, f.observations, f.tracks_removed, kind);
    };
    print("points", report.filter.points);
    print("lines", report.filter.lines);
  }
  const steps::CameraMotion& m = report.motion;
  if (m.poses.max_center > 0.0 || m.poses.max_rotation_deg > 0.0) {
    std::fprintf(stderr,
                 "  poses moved: centre median %.3e max %.3e (model units), rotation median %.4f max %.4f deg\n",
                 m.poses.center.median, m.poses.max_center, m.poses.rotation_deg.median, m.poses.max_rotation_deg);
  }
  if (m.cameras_changed > 0) {
    std::fprintf(stderr, "  intrinsics moved (%s): focal length up to %.3f %%, principal point up to %.2f px\n",
                 Counted(m.cameras_changed, "camera").c_str(), 100.0 * m.max_focal_change,
                 m.max_principal_point_shift_px);
  }
}

bool RefineStep(const BundleAdjustmentOptions& options, const std::optional<model::ObservationFilterOptions>& filter,
                bool quiet, colmap::Reconstruction* model, const char* command) {
  Progress progress(quiet);
  steps::RefineReport report;
  const Status status = steps::RefineWithFiltering(options, filter, model, &report, progress.AsStageProgress());
  progress.Done();
  if (!Say(status, command)) return false;
  PrintRefinement(report, quiet, command);
  return true;
}

namespace {

// The lines against a reference surface (lines.surface of the JSON).
void PrintSurfaceEvaluation(const evaluation::SurfaceEvaluation& s) {
  const bool points = s.kind == ReferenceSurface::Kind::kPoints;
  std::printf("  surface %s of %zu %s: %d of %d lines kept (", points ? "cloud" : "mesh", s.reference_size,
              points ? "points" : "triangles", s.kept, s.lines);
  if (s.min_views_applied) std::printf("seen in at least %d images", s.min_views);
  else std::printf("no tracks: every line");
  std::printf(
      "), length %.6g; %s\n", s.kept_length,
      s.samples > 0 ? ("sampled at " + std::to_string(s.samples) + " midpoints per line").c_str() : "measured exactly");
  if (s.distance.count > 0) {
    std::printf("          distance of a line to the surface: median %.3e  RMS %.3e\n", s.distance.median,
                s.distance.rms);
  }
  const char* unit = evaluation::SurfaceUnitName(s.unit);
  for (size_t k = 0; k < s.tau.size(); ++k) {
    std::printf("  surface tau %.4g %s: recall %.6g (%.1f %% of the kept length)  precision %.1f %% (%d of %d lines)\n",
                s.tau[k], s.unit == evaluation::SurfaceUnit::kModel ? "(model units)" : unit, s.recall[k],
                100.0 * (s.kept_length > 0.0 ? s.length_precision[k] : 0.0),
                100.0 * (s.kept > 0 ? s.precision[k] : 0.0), s.inliers[k], s.kept);
  }
  std::string bins;
  for (const evaluation::TrackLengthBin& bin : s.track_lengths) {
    bins += (bins.empty() ? "" : ", ") +
            (bin.max_views < 0                ? ">=" + std::to_string(bin.min_views)
             : bin.max_views == bin.min_views ? std::to_string(bin.min_views)
                                              : std::to_string(bin.min_views) + "-" + std::to_string(bin.max_views)) +
            ": " + std::to_string(bin.lines);
  }
  std::printf("          lines by track length (views): %s; fewer than 2: %d\n", bins.c_str(), s.fewer_than_2_views);
}

}  // namespace

void PrintEvaluation(const evaluation::ModelEvaluation& e) {
  if (!e.reference_model) {
    std::printf("evaluation against a reference surface (world frame, estimate not aligned: no reference model)\n");
    PrintSurfaceEvaluation(e.surface);
    return;
  }
  const std::string aligned =
      !e.not_aligned.empty() ? ", NOT aligned (--align " + std::string(evaluation::AlignmentMethodName(e.alignment)) +
                                   "): " + e.not_aligned + "; compared as given"
      : !e.aligned                                          ? ""
      : e.alignment == evaluation::AlignmentMethod::kPoints ? ", estimate aligned to the reference points"
                                                            : ", estimate aligned to the reference cameras";
  std::printf("evaluation (%s frame%s)\n", e.frame == evaluation::EvaluationFrame::kWorld ? "world" : "normalized",
              aligned.c_str());
  if (e.line_matching == evaluation::LineMatching::kGeometric) {
    const evaluation::GeometricLineEvaluation& g = e.geometric;
    std::printf(
        "  lines   matched by geometry: %zu pairs; unmatched %zu of %zu reference, %zu of %zu estimated "
        "(gates %.3g deg, %.3e; scene scale %.4g from %s)\n",
        g.pairs.size(), g.unmatched_reference.size(), g.unmatched_reference.size() + g.pairs.size(),
        g.unmatched_estimate.size(), g.unmatched_estimate.size() + g.pairs.size(), g.max_angle_deg, g.max_distance,
        g.scene_scale, g.scale_from_cameras ? "cameras" : "segments");
    std::printf(
        "          RMS d_QR %.3e  d_o %.3e  d_E %.3e  median angle %.4f deg  RMS distance %.3e  RMS endpoint %.3e\n",
        g.qr.rms, g.orth.rms, g.euclid.rms, g.angle_deg.median, g.distance.rms, g.endpoint.rms);
    for (size_t k = 0; k < g.coverage.tau.size(); ++k) {
      // Recall is the share of the reference's length covered; the length itself goes in parentheses.
      std::printf(
          "  coverage tau %.3e: recall %.1f %% (%.4g of the reference's length %.4g)  precision %.1f %%  inliers %d of "
          "%zu\n",
          g.coverage.tau[k], 100.0 * g.coverage.recall_fraction[k], g.coverage.recall[k], g.coverage.reference_length,
          100.0 * g.coverage.precision[k], g.coverage.inliers[k], g.unmatched_estimate.size() + g.pairs.size());
    }
  } else {
    std::printf(
        "  lines   %d of %d matched by LINE3D_ID: RMS d_QR %.3e  d_o %.3e  d_E %.3e  median angle %.4f deg  "
        "RMS distance %.3e  RMS endpoint %.3e\n",
        e.qr.count, e.reference_lines, e.qr.rms, e.orth.rms, e.euclid.rms, e.angle_deg.median, e.distance.rms,
        e.endpoint.rms);
  }
  if (e.point_error.count > 0) {
    std::printf("  points  %d of %d matched: RMS 3D error %.3e  median %.3e\n", e.point_error.count, e.reference_points,
                e.point_error.rms, e.point_error.median);
  } else {
    std::printf("  points  0 of %d matched\n", e.reference_points);
  }
  if (e.unrelated_points > 0) {
    std::printf(
        "          %d common POINT3D_IDs name different observations (the models numbered their points "
        "apart): not compared\n",
        e.unrelated_points);
  }
  std::printf("  reprojection RMS: points %.4f px (%d obs), lines %.4f px (%d endpoints)\n",
              e.points_reprojection_px.rms, e.points_reprojection_px.count, e.lines_reprojection_px.rms,
              e.lines_reprojection_px.count);
  PrintCameraErrors(e);
  if (e.surface.evaluated) PrintSurfaceEvaluation(e.surface);
}

void PrintCameraErrors(const evaluation::ModelEvaluation& e) {
  const evaluation::CameraEvaluation& c = e.cameras;
  if (c.center.count == 0) {
    std::printf("  cameras 0 of %d matched by name\n", e.reference_images);
    return;
  }
  std::printf(
      "  cameras %d of %d matched by name: centre RMS %.3e  median %.3e  max %.3e; rotation median %.4f deg"
      "  max %.4f deg\n",
      c.center.count, e.reference_images, c.center.rms, c.center.median, c.max_center, c.rotation_deg.median,
      c.max_rotation_deg);
}

}  // namespace plucker::cli
