#include "plucker/model/observation_filter.h"

#include <algorithm>
#include <set>
#include <type_traits>
#include <vector>

#include "plucker/model/residual_scale.h"

namespace plucker {
namespace model {

namespace {

// σ̂ and the threshold of one kind, from its residuals.
void Threshold(const ObservationFilterOptions& options, std::vector<double> residuals,
               ObservationFilterKindReport* kind) {
  kind->observations = static_cast<int>(residuals.size());
  if (residuals.empty()) return;
  kind->sigma_px = RobustResidualScale(std::move(residuals));
  kind->threshold_px = std::max(options.min_threshold_px, options.sigma_multiple * kind->sigma_px);
}

// TrackElement or LineTrackElement: both name their image by image_id.
template <typename Element>
int DistinctImages(const std::vector<Element>& track) {
  std::set<colmap::image_t> images;
  for (const Element& e : track) images.insert(e.image_id);
  return static_cast<int>(images.size());
}

// One kind's filter over `tracks` (points3D or lines3D): every observation's residual once, the
// threshold from all of them, then the observations above it unassigned and the tracks left in fewer
// than two images removed. `residual(track, element)` and `unassign(element)` are the kind's.
template <typename Tracks, typename Residual, typename Unassign>
void FilterKind(const ObservationFilterOptions& options, Tracks* tracks, const Residual& residual,
                const Unassign& unassign, ObservationFilterKindReport* report) {
  std::vector<double> residuals;
  for (const auto& [id, feature] : *tracks) {
    for (const auto& e : feature.track) residuals.push_back(residual(feature, e));
  }
  Threshold(options, residuals, report);
  size_t next = 0;  // `residuals` in the same order as this walk
  for (auto it = tracks->begin(); it != tracks->end();) {
    auto& track = it->second.track;
    std::remove_reference_t<decltype(track)> kept;
    for (const auto& e : track) {
      if (residuals[next++] > report->threshold_px) {
        unassign(e);
        ++report->observations_removed;
      } else {
        kept.push_back(e);
      }
    }
    track = std::move(kept);
    if (DistinctImages(track) < 2) {
      for (const auto& e : track) unassign(e);
      ++report->tracks_removed;
      it = tracks->erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace

ObservationFilterReport FilterObservations(const ObservationFilterOptions& options, colmap::Reconstruction* model) {
  ObservationFilterReport report;
  const ImageProjections projections = MakeImageProjections(*model);
  FilterKind(
      options, &model->points3D,
      [&](const colmap::Point3D& point, const colmap::TrackElement& e) {
        return PointObservationResidual(projections, *model, point, e);
      },
      [&](const colmap::TrackElement& e) {
        colmap::Image& image = model->images.at(e.image_id);
        if (e.point2D_idx < image.points2D.size()) image.points2D[e.point2D_idx].point3D_id = colmap::kInvalidPoint3DId;
      },
      &report.points);
  FilterKind(
      options, &model->lines3D,
      [&](const colmap::Line3D& line, const colmap::LineTrackElement& e) {
        return SegmentObservationResidual(projections, *model, line, e);
      },
      [&](const colmap::LineTrackElement& e) {
        const auto segment = model->segments2D.find({e.image_id, e.segment_id});
        if (segment != model->segments2D.end()) segment->second.line3D_id = colmap::kInvalidLine3DId;
      },
      &report.lines);
  return report;
}

}  // namespace model
}  // namespace plucker
