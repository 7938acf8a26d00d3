#include "plucker/pipeline/model_line_triangulation.h"

#include <algorithm>
#include <cmath>

#include "plucker/pipeline/model_views.h"

namespace plucker {
namespace pipeline {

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
  std::vector<LineObservation> views;
  std::string error;
  for (auto& [id, line] : model->lines3D) {
    colmap::Line3D updated = line;
    if (LineTrackObservations(*model, line, &views, &error) && FitExtent(views, &updated)) line = updated;
  }
}

std::map<colmap::line3D_t, std::vector<colmap::LineTrackElement>> LineTracksFromSegments(const colmap::Reconstruction& model) {
  std::map<colmap::line3D_t, std::vector<colmap::LineTrackElement>> tracks;
  for (const auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D()) tracks[segment.line3D_id].push_back({key.first, key.second});
  }
  return tracks;
}

ModelLineTriangulationReport TriangulateModelLines(LineTriangulator triangulate, colmap::Reconstruction* model,
                                                   const std::function<void(int done, int total)>& progress) {
  ModelLineTriangulationReport report;
  const auto tracks = LineTracksFromSegments(*model);
  report.tracks = static_cast<int>(tracks.size());
  std::map<colmap::line3D_t, colmap::Line3D> lines;
  int done = 0;
  for (const auto& [line3D_id, track] : tracks) {
    if (progress && (++done % 256 == 0 || done == report.tracks)) progress(done, report.tracks);
    const std::string name = "line track " + std::to_string(line3D_id);
    colmap::Line3D line;
    line.line3D_id = line3D_id;
    line.track = track;
    std::vector<LineObservation> views;
    std::string error;
    if (!LineTrackObservations(*model, line, &views, &error)) {
      report.skipped.push_back(error);
      continue;
    }
    const LineTriangulation result = triangulate(views);
    if (result.status == TriangulationStatus::kDegenerate) report.degenerate.push_back(line3D_id);
    if (!result.ok()) {
      // View indices in the message are positions in the track: name the image instead.
      report.skipped.push_back(name + " (images " + std::to_string(track.front().image_id) + "…" +
                               std::to_string(track.back().image_id) + "): " + ToString(result.status) +
                               ": " + result.message);
      continue;
    }
    if (!result.note.empty()) report.notes.push_back(name + ": " + result.note);
    line.line = result.line;
    if (!FitExtent(views, &line)) {
      report.skipped.push_back(name + ": non-finite endpoints or error");
      continue;
    }
    lines[line3D_id] = line;
    ++report.triangulated;
  }
  model->lines3D = std::move(lines);
  return report;
}

}  // namespace pipeline
}  // namespace plucker
