#include "plucker/steps/line_map.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "plucker/base/steady_clock.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace steps {

namespace {

// The lines alone: refinement moves only lines (cameras, poses, points fixed), so the points' residuals
// would be constant terms; they are left out of the problem.
BundleAdjustmentSummary RefineLines(const LineMapOptions& options, colmap::Reconstruction* model) {
  colmap::Reconstruction lines_only;
  lines_only.cameras = model->cameras;
  lines_only.images = model->images;
  for (auto& [id, image] : lines_only.images) image.points2D.clear();
  lines_only.segments2D = model->segments2D;
  lines_only.lines3D = model->lines3D;
  BundleAdjustmentOptions ba;
  ba.constant_poses = true;
  ba.constant_intrinsics = true;
  ba.constant_points = true;
  ba.loss = options.loss;
  ba.loss_scale_px = options.loss_scale_px;
  ba.num_threads = options.num_threads;
  BundleAdjustmentSummary summary = AdjustBundle(ba, &lines_only);
  if (summary.ok) {
    model->lines3D = std::move(lines_only.lines3D);
    model::UpdateLineExtents(model);
  }
  return summary;
}

void Triangulate(ConfigurableLineTriangulator triangulate, const LineTriangulationOptions& options,
                 colmap::Reconstruction* model, model::ModelLineTriangulationReport* report,
                 std::vector<std::string>* warnings, const StageProgress& progress, const char* stage) {
  *report = model::TriangulateModelLines(triangulate, options, model, [&](int done, int total) {
    if (progress) progress(stage, done, total);
  });
  for (const std::string& skipped : report->skipped) warnings->push_back("skipped " + skipped);
}

}  // namespace

double LineReprojectionRms(const colmap::Reconstruction& model, int* endpoints) {
  double sum = 0.0;
  int count = 0;
  for (const auto& [id, line] : model.lines3D) {
    for (const colmap::LineTrackElement& e : line.track) {
      const colmap::Image& image = model.images.at(e.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      const colmap::LineSegment2D& s = model.segments2D.at({e.image_id, e.segment_id});
      const Eigen::Vector3d l = ProjectLine(model::PinholeProjection(camera, image), line.line);
      for (const Eigen::Vector2d* x : {&s.p1, &s.p2}) {
        const double d = l.dot(model::ToPinholeImage(camera, *x).homogeneous());
        sum += d * d;
        ++count;
      }
    }
  }
  if (endpoints) *endpoints = count;
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

std::string LineMapReport::Summary() const {
  std::string out = matching.Summary();
  char buffer[768];
  std::snprintf(buffer, sizeof(buffer),
                "line map: %d tracks triangulated (%d skipped); refined with the robust loss (RMS %.3f -> %.3f px); "
                "%d segments dropped (error above the threshold), %d tracks dissolved; retriangulated and refined\n"
                "  %d images, %.1f segments per image; %d lines from %d segments, line reprojection RMS %.3f px\n"
                "  time: matching %.2f s, triangulation %.2f s, refinement %.2f s\n",
                first_triangulation.triangulated, static_cast<int>(first_triangulation.skipped.size()),
                first_refinement.initial_rms_line_px, first_refinement.final_rms_line_px, outliers.segments_dropped,
                outliers.tracks_dropped, images, images ? static_cast<double>(segments) / images : 0.0, lines,
                line_segments, rms_px, seconds_matching, seconds_triangulation, seconds_refinement);
  out += buffer;
  if (unlike.segments_dropped > 0 || unlike.tracks_left_whole > 0 || unlike.segments_spared > 0) {
    std::snprintf(buffer, sizeof(buffer),
                  "  %d segments left their track as unlike the rest of it (descriptors, --descriptor-margin); %d "
                  "as unlike kept theirs, which the others' line fits; %d tracks kept theirs, too short without\n",
                  unlike.segments_dropped, unlike.segments_spared, unlike.tracks_left_whole);
    out += buffer;
  }
  if (overlong.lines_dropped > 0) {
    std::snprintf(buffer, sizeof(buffer),
                  "  %d lines longer than %.3g (of a scene %.3g across) dropped, %d segments freed "
                  "(--max-line-length)\n",
                  overlong.lines_dropped, overlong.limit, overlong.scene_diagonal, overlong.segments_freed);
    out += buffer;
  }
  if (poorly_determined_lines > 0) {
    std::snprintf(buffer, sizeof(buffer),
                  "  %d lines poorly determined by their views (sigma above %g of their depth per px): kept in the "
                  "map, kept out of the cameras' solve by refine and run\n",
                  poorly_determined_lines, max_line_sigma);
    out += buffer;
  }
  return out;
}

Status BuildLineMap(colmap::Reconstruction* model, const colmap::LineDescriptors* descriptors,
                    const LineMapOptions& options, LineMapReport* report, const StageProgress& progress,
                    const StageSnapshot& snapshot) {
  *report = LineMapReport();
  // Checked before the work: a bad name fails at once, not after matching.
  if (!FindConfigurableLineTriangulatorWithCeres(options.line_method)) {
    return Status::Error("unknown line triangulation method '" + options.line_method + "'");
  }
  colmap::Reconstruction work = *model;
  matching::LineMatchingOptions matching = options.matching;
  matching.num_threads = options.num_threads;
  double start = SteadySeconds();
  if (!matching::MatchModelLines(&work, descriptors, matching, &report->matching, [&](int done, int total) {
        if (progress) progress("match lines", done, total);
      })) {
    return Status::Error(report->matching.message);
  }
  report->warnings = report->matching.warnings;
  report->seconds_matching = SteadySeconds() - start;
  if (Status status = MapMatchedLines(&work, descriptors, options, report, progress, snapshot); !status.ok())
    return status;
  *model = std::move(work);
  return Status::Ok();
}

Status MapMatchedLines(colmap::Reconstruction* work_model, const colmap::LineDescriptors* descriptors,
                       const LineMapOptions& options, LineMapReport* report, const StageProgress& progress,
                       const StageSnapshot& snapshot) {
  const ConfigurableLineTriangulator triangulate = FindConfigurableLineTriangulatorWithCeres(options.line_method);
  if (!triangulate) {
    return Status::Error("unknown line triangulation method '" + options.line_method + "'");
  }
  colmap::Reconstruction& work = *work_model;
  if (snapshot) snapshot("matched", work);
  double start = SteadySeconds();
  Triangulate(triangulate, options.triangulation, &work, &report->first_triangulation, &report->warnings, progress,
              "triangulate lines");
  report->seconds_triangulation += SteadySeconds() - start;
  if (snapshot) snapshot("triangulated", work);
  start = SteadySeconds();
  if (progress) progress("refine lines", 0, 1);
  report->first_refinement = RefineLines(options, &work);
  if (progress) progress("refine lines", 1, 1);
  report->seconds_refinement += SteadySeconds() - start;
  if (!report->first_refinement.ok && !work.lines3D.empty()) {
    return Status::Error("line refinement failed: " + report->first_refinement.message);
  }

  report->outliers = model::DropLineOutliers(options.max_segment_error_px, options.matching.min_track_views, &work);
  if (descriptors) {
    report->unlike = model::DropUnlikeSegments(*descriptors, options.matching.purity_descriptor_margin,
                                               options.matching.min_track_views, &work);
  }
  start = SteadySeconds();
  Triangulate(triangulate, options.triangulation, &work, &report->triangulation, &report->warnings, progress,
              "retriangulate lines");
  report->seconds_triangulation += SteadySeconds() - start;
  start = SteadySeconds();
  if (progress) progress("refine lines again", 0, 1);
  report->refinement = RefineLines(options, &work);
  if (progress) progress("refine lines again", 1, 1);
  report->seconds_refinement += SteadySeconds() - start;
  if (!report->refinement.ok && !work.lines3D.empty()) {
    return Status::Error("line refinement failed: " + report->refinement.message);
  }

  report->overlong = model::DropOverlongLines(options.max_line_length_fraction, &work);
  // Tracks that could not be triangulated again leave the map (their segments are in no track).
  for (auto& [key, segment] : work.segments2D) {
    if (segment.HasLine3D() && work.lines3D.count(segment.line3D_id) == 0) segment.line3D_id = colmap::kInvalidLine3DId;
  }
  report->images = static_cast<int>(work.images.size());
  report->segments = static_cast<int>(work.segments2D.size());
  report->lines = static_cast<int>(work.lines3D.size());
  for (const auto& [id, line] : work.lines3D) report->line_segments += static_cast<int>(line.track.size());
  report->rms_px = LineReprojectionRms(work);
  report->max_line_sigma = BundleAdjustmentOptions().max_line_sigma;
  report->poorly_determined_lines =
      static_cast<int>(model::FindPoorlyDeterminedLines(work, report->max_line_sigma).size());
  if (snapshot) snapshot("refined", work);
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
