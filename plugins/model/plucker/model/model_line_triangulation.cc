#include "plucker/model/model_line_triangulation.h"

#include <algorithm>
#include <cmath>

#include "plucker/base/parallel_for.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace model {

namespace {

// Sets p1, p2 and error from the observations; false if any of them is not finite.
bool FitExtent(const std::vector<LineObservation>& views, colmap::Line3D* line) {
  const LineFit fit = FitLineToTrack(views, line->line);
  line->p1 = fit.p1;
  line->p2 = fit.p2;
  line->error = fit.mean_error_px;
  return line->p1.allFinite() && line->p2.allFinite() && std::isfinite(line->error);
}

}  // namespace

void UpdateLineExtents(colmap::Reconstruction* model) {
  const ImageProjections projections = MakeImageProjections(*model);
  std::vector<LineObservation> views;
  std::string error;
  for (auto& [id, line] : model->lines3D) {
    colmap::Line3D updated = line;
    if (LineTrackObservations(*model, projections, line, &views, &error) && FitExtent(views, &updated)) line = updated;
  }
}

std::map<colmap::line3D_t, std::vector<colmap::LineTrackElement>> LineTracksFromSegments(
    const colmap::Reconstruction& model) {
  std::map<colmap::line3D_t, std::vector<colmap::LineTrackElement>> tracks;
  for (const auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D()) tracks[segment.line3D_id].push_back({key.first, key.second});
  }
  return tracks;
}

namespace {

// Both overloads: `triangulate` is one of the registered methods, bound to its options.
template <typename Triangulate>
ModelLineTriangulationReport TriangulateTracks(const Triangulate& triangulate, colmap::Reconstruction* model,
                                               const std::function<void(int done, int total)>& progress,
                                               int num_threads) {
  ModelLineTriangulationReport report;
  const auto track_map = LineTracksFromSegments(*model);
  report.tracks = static_cast<int>(track_map.size());
  std::vector<std::pair<colmap::line3D_t, const std::vector<colmap::LineTrackElement>*>> tracks;
  tracks.reserve(track_map.size());
  for (const auto& [line3D_id, track] : track_map) tracks.push_back({line3D_id, &track});
  const ImageProjections projections = MakeImageProjections(*model);

  // Per track, in parallel: the line or the reason it was skipped. Reads the model only.
  struct TrackResult {
    bool ok = false;
    bool degenerate = false;  // skipped as kDegenerate
    colmap::Line3D line;
    std::string skipped;
    std::string note;  // the method departed from its own solution (result.note), naming the track
  };
  std::vector<TrackResult> results(tracks.size());
  ParallelFor(
      static_cast<int>(tracks.size()), num_threads,
      [&](int i) {
        const auto& [line3D_id, track] = tracks[i];
        TrackResult& out = results[i];
        const std::string name = "line track " + std::to_string(line3D_id);
        out.line.line3D_id = line3D_id;
        out.line.track = *track;
        thread_local std::vector<LineObservation> views;
        std::string error;
        if (!LineTrackObservations(*model, projections, out.line, &views, &error)) {
          out.skipped = error;
          return;
        }
        const LineTriangulation result = triangulate(views);
        out.degenerate = result.status == TriangulationStatus::kDegenerate;
        if (!result.ok()) {
          // View indices in the message are positions in the track: name the image instead.
          out.skipped = name + " (images " + std::to_string(track->front().image_id) + "…" +
                        std::to_string(track->back().image_id) + "): " + ToString(result.status) + ": " +
                        result.message;
          return;
        }
        if (!result.note.empty()) out.note = name + ": " + result.note;
        out.line.line = result.line;
        if (!FitExtent(views, &out.line)) {
          out.skipped = name + ": non-finite endpoints or error";
          return;
        }
        out.ok = true;
      },
      progress);

  // Assembled in id order, on this thread.
  std::map<colmap::line3D_t, colmap::Line3D> lines;
  for (TrackResult& result : results) {
    if (!result.ok) {
      if (result.degenerate) report.degenerate.push_back(result.line.line3D_id);
      report.skipped.push_back(std::move(result.skipped));
      continue;
    }
    if (!result.note.empty()) report.notes.push_back(std::move(result.note));
    lines.emplace_hint(lines.end(), result.line.line3D_id, std::move(result.line));
    ++report.triangulated;
  }
  model->lines3D = std::move(lines);
  return report;
}

}  // namespace

ModelLineTriangulationReport TriangulateModelLines(LineTriangulator triangulate, colmap::Reconstruction* model,
                                                   const std::function<void(int done, int total)>& progress,
                                                   int num_threads) {
  return TriangulateTracks(triangulate, model, progress, num_threads);
}

ModelLineTriangulationReport TriangulateModelLines(ConfigurableLineTriangulator triangulate,
                                                   const LineTriangulationOptions& options,
                                                   colmap::Reconstruction* model,
                                                   const std::function<void(int done, int total)>& progress,
                                                   int num_threads) {
  return TriangulateTracks(
      [triangulate, &options](const std::vector<LineObservation>& views) { return triangulate(views, options); }, model,
      progress, num_threads);
}

}  // namespace model
}  // namespace plucker
