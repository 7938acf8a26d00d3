#include "plucker/evaluation/surface_evaluation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "plucker/base/parallel_for.h"
#include "plucker/colmap/scene/model_checks.h"

namespace plucker {
namespace evaluation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int DistinctImages(const colmap::Line3D& line) {
  std::set<colmap::image_t> images;
  for (const colmap::LineTrackElement& element : line.track) images.insert(element.image_id);
  return static_cast<int>(images.size());
}

// The shortest decimal that reads back to `value`, for messages.
std::string NumberText(double value) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value || !std::isfinite(value)) break;
  }
  return buffer;
}

}  // namespace

bool ParseSurfaceUnit(const std::string& name, SurfaceUnit* unit) {
  if (name == "model") *unit = SurfaceUnit::kModel;
  else if (name == "m") *unit = SurfaceUnit::kM;
  else if (name == "mm") *unit = SurfaceUnit::kMm;
  else return false;
  return true;
}

const char* SurfaceUnitName(SurfaceUnit unit) {
  switch (unit) {
    case SurfaceUnit::kModel: return "model";
    case SurfaceUnit::kM: return "m";
    case SurfaceUnit::kMm: return "mm";
  }
  return "model";
}

double ToModelLength(double length, SurfaceUnit unit) { return unit == SurfaceUnit::kMm ? length / 1000.0 : length; }

Status CheckSurfaceForComputation(const ReferenceSurface& surface) {
  const std::vector<Eigen::Vector3d>& vertices = surface.vertices();
  for (size_t v = 0; v < vertices.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (!(std::abs(vertices[v][k]) <= colmap::kMaxModelCoordinate)) {
        return Status::Error((surface.kind() == ReferenceSurface::Kind::kPoints ? "point " : "vertex ") +
                             std::to_string(v) + ": coordinate " + NumberText(vertices[v][k]) +
                             " is not finite or beyond ±1e100");
      }
    }
  }
  return Status::Ok();
}

bool EvaluateAgainstSurface(const colmap::Reconstruction& estimate, const ReferenceSurface& surface,
                            const SurfaceEvaluationOptions& options, SurfaceEvaluation* out, std::string* error) {
  SurfaceEvaluation e;
  e.kind = surface.kind();
  e.reference_size = surface.size();
  e.unit = options.unit;
  if (options.tau.empty()) {
    e.tau_model = {0.001, 0.005, 0.01};
    e.tau = options.unit == SurfaceUnit::kMm ? std::vector<double>{1, 5, 10} : e.tau_model;
  } else {
    e.tau = options.tau;
    for (double t : e.tau) {
      if (!(t > 0.0) || !std::isfinite(t)) {
        *error = "tau " + NumberText(t) + ": the distances must be positive and finite";
        return false;
      }
      e.tau_model.push_back(ToModelLength(t, options.unit));
    }
  }
  if (options.min_views < 0 || options.samples < 0) {
    *error = "min_views and samples must be at least 0";
    return false;
  }
  if (surface.empty()) {
    *error = "the reference surface is empty (no points or triangles)";
    return false;
  }
  e.samples = options.samples;
  e.min_views = options.min_views;
  const size_t taus = e.tau_model.size();

  std::vector<const colmap::Line3D*> lines;
  bool any_track = false;
  for (const auto& [id, line] : estimate.lines3D) {
    lines.push_back(&line);
    any_track = any_track || !line.track.empty();
  }
  e.min_views_applied = any_track || options.min_views <= 0;
  if (!e.min_views_applied) {
    e.min_views_not_applied =
        "no line of the estimate has a track (a map imported from another tool's file): every line is kept, as "
        "LIMAP keeps the lines of a file without tracks";
  }
  e.lines = static_cast<int>(lines.size());
  e.per_line.resize(lines.size());
  ParallelFor(static_cast<int>(lines.size()), options.num_threads, [&](int i) {
    const colmap::Line3D& line = *lines[i];
    SurfaceLine& value = e.per_line[i];
    value.id = line.line3D_id;
    value.views = DistinctImages(line);
    value.kept = !e.min_views_applied || value.views >= options.min_views;
    value.length = (line.p2 - line.p1).norm();
    value.distance = surface.SegmentDistance(line.p1, line.p2);
    value.within.resize(taus);
    for (size_t k = 0; k < taus; ++k) {
      if (options.samples > 0) {
        const int inside = surface.SamplesWithin(line.p1, line.p2, e.tau_model[k], options.samples);
        value.within[k] = value.length * (static_cast<double>(inside) / options.samples);
      } else {
        value.within[k] = surface.LengthWithin(line.p1, line.p2, e.tau_model[k]);
      }
    }
  });

  e.recall.assign(taus, 0.0);
  e.inliers.assign(taus, 0);
  const std::vector<int>& starts = TrackLengthBinStarts();
  for (size_t b = 0; b < starts.size(); ++b) {
    TrackLengthBin bin;
    bin.min_views = starts[b];
    bin.max_views = b + 1 < starts.size() ? starts[b + 1] - 1 : -1;
    bin.recall.assign(taus, 0.0);
    bin.inliers.assign(taus, 0);
    e.track_lengths.push_back(bin);
  }
  std::vector<double> distances;
  for (const SurfaceLine& value : e.per_line) {
    if (value.kept) {
      ++e.kept;
      e.kept_length += value.length;
      distances.push_back(value.distance);
      for (size_t k = 0; k < taus; ++k) {
        e.recall[k] += value.within[k];
        if (value.within[k] > 0.0) ++e.inliers[k];
      }
    }
    if (value.views < starts.front()) {
      ++e.fewer_than_2_views;
      continue;
    }
    size_t b = starts.size() - 1;
    while (value.views < starts[b]) --b;
    TrackLengthBin& bin = e.track_lengths[b];
    ++bin.lines;
    bin.length += value.length;
    for (size_t k = 0; k < taus; ++k) {
      bin.recall[k] += value.within[k];
      if (value.within[k] > 0.0) ++bin.inliers[k];
    }
  }
  for (size_t k = 0; k < taus; ++k) {
    e.precision.push_back(e.kept > 0 ? static_cast<double>(e.inliers[k]) / e.kept : kNaN);
    e.length_precision.push_back(e.kept_length > 0.0 ? e.recall[k] / e.kept_length : kNaN);
  }
  e.distance = Summarize(distances);
  e.evaluated = true;
  *out = std::move(e);
  return true;
}

}  // namespace evaluation
}  // namespace plucker
