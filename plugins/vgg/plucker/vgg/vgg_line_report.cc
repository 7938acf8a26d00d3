#include "plucker/vgg/vgg_line_report.h"

#include <cmath>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker::vgg {

std::vector<LineObservation> LineTrackObservations(const VggDataset& data, size_t track) {
  std::vector<LineObservation> views;
  for (size_t v = 0; v < data.views.size(); ++v) {
    const int id = data.line_tracks[track][v];
    if (id < 0) continue;
    const VggView& view = data.views[v];
    LineObservation obs;
    obs.P = view.P;
    obs.width = view.width;
    obs.height = view.height;
    const Eigen::Vector4d& s = view.segments[id];
    obs.points = {Eigen::Vector2d(s(0), s(1)), Eigen::Vector2d(s(2), s(3))};
    views.push_back(obs);
  }
  return views;
}

namespace {

// Sum of squared endpoint distances and their count for one track.
void AccumulateTrack(const std::vector<LineObservation>& views, const PluckerLine& line, double* sum, int* count) {
  for (const LineObservation& view : views) {
    const Eigen::Vector3d l = ProjectLine(view.P, line);
    for (const Eigen::Vector2d& x : view.points) {
      const double d = l.dot(x.homogeneous());
      *sum += d * d;
      ++*count;
    }
  }
}

}  // namespace

std::vector<LineReportRow> ReportLineReprojection(const VggDataset& data, const std::vector<std::string>& methods) {
  std::vector<LineReportRow> rows;
  for (const std::string& method : methods) {
    const LineTriangulator triangulate = FindLineTriangulator(method);
    LineReportRow row;
    row.method = method;
    double sum = 0.0;
    int count = 0;
    for (size_t r = 0; r < data.line_tracks.size(); ++r) {
      const std::vector<LineObservation> views = LineTrackObservations(data, r);
      if (views.size() < 2) continue;
      const LineTriangulation result = triangulate(views);
      if (!result.ok()) {
        ++row.failed;
        continue;
      }
      ++row.tracks;
      AccumulateTrack(views, result.line, &sum, &count);
    }
    row.rms_px = count > 0 ? std::sqrt(sum / count) : 0.0;
    rows.push_back(row);
  }
  if (data.reference_lines.size() == data.line_tracks.size()) {
    LineReportRow row;
    row.method = "reference";
    double sum = 0.0;
    int count = 0;
    for (size_t r = 0; r < data.line_tracks.size(); ++r) {
      const std::vector<LineObservation> views = LineTrackObservations(data, r);
      if (views.size() < 2) continue;
      const auto& s = data.reference_lines[r];
      ++row.tracks;
      AccumulateTrack(views, PluckerLine::FromPoints(Eigen::Vector3d(s.head<3>()), Eigen::Vector3d(s.tail<3>())), &sum,
                      &count);
    }
    row.rms_px = count > 0 ? std::sqrt(sum / count) : 0.0;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace plucker::vgg
