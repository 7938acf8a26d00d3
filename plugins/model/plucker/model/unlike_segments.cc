#include "plucker/model/unlike_segments.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "plucker/base/upper_median.h"
#include "plucker/model/model_views.h"
#include "plucker/model/residual_scale.h"
#include "plucker/triangulation/line_lina.h"

namespace plucker {
namespace model {

namespace {

const colmap::LineDescriptor* Find(const colmap::LineDescriptors& descriptors, const SegmentKey& key) {
  const auto image = descriptors.find(key.first);
  if (image == descriptors.end()) return nullptr;
  const auto found = image->second.find(key.second);
  return found == image->second.end() ? nullptr : &found->second;
}

}  // namespace

double LeaveOneOutResidual(const colmap::Reconstruction& model, const ImageProjections& projections,
                           const std::vector<SegmentKey>& track, const SegmentKey& member) {
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  colmap::Line3D others;
  for (const SegmentKey& key : track) {
    if (key.first != member.first) others.track.push_back({key.first, key.second});
  }
  std::vector<LineObservation> views;
  std::string error;
  // (SegmentObservationResidual counts a member the model does not hold 0: here it is unknown.)
  if (others.track.empty() || projections.count(member.first) == 0 || model.segments2D.count(member) == 0 ||
      !LineTrackObservations(model, projections, others, &views, &error))
    return unknown;
  const LineTriangulation without = TriangulateLineLina(views);
  if (without.status != TriangulationStatus::kOk) return unknown;
  others.line = without.line;
  return SegmentObservationResidual(projections, model, others, {member.first, member.second});
}

int NearestOtherImageDistance(const colmap::LineDescriptors& descriptors, const std::vector<SegmentKey>& track,
                              const SegmentKey& member) {
  const colmap::LineDescriptor* own = Find(descriptors, member);
  if (!own) return -1;
  int nearest = -1;
  for (const SegmentKey& other : track) {
    const colmap::LineDescriptor* d = other.first == member.first ? nullptr : Find(descriptors, other);
    if (!d) continue;
    const int distance = colmap::HammingDistance(*own, *d);
    if (nearest < 0 || distance < nearest) nearest = distance;
  }
  return nearest;
}

UnlikeSegmentsReport DropUnlikeSegments(const colmap::LineDescriptors& descriptors, int margin_bits, int min_views,
                                        colmap::Reconstruction* model) {
  UnlikeSegmentsReport report;
  if (margin_bits <= 0) return report;
  const ImageProjections projections = MakeImageProjections(*model);
  std::map<colmap::line3D_t, std::vector<SegmentKey>> tracks;
  for (const auto& [key, segment] : model->segments2D) {
    if (segment.HasLine3D()) tracks[segment.line3D_id].push_back(key);
  }
  for (const auto& [id, track] : tracks) {
    std::vector<int> distance(track.size());
    std::vector<double> known;
    for (size_t i = 0; i < track.size(); ++i) {
      distance[i] = NearestOtherImageDistance(descriptors, track, track[i]);
      if (distance[i] >= 0) known.push_back(distance[i]);
    }
    if (known.size() < 3) continue;
    const double limit = UpperMedian(std::move(known)) + margin_bits;
    std::set<colmap::image_t> images;
    std::vector<size_t> unlike;
    for (size_t i = 0; i < track.size(); ++i) {
      if (distance[i] > limit) {
        unlike.push_back(i);
      } else {
        images.insert(track[i].first);
      }
    }
    if (unlike.empty()) continue;
    // The geometry's word: a member that the line of the track's other images misses by no more than
    // the median member's miss stays, however unlike it looks (a long edge seen from far apart changes
    // its surroundings).
    std::vector<double> residual(track.size());
    std::vector<double> finite;
    for (size_t i = 0; i < track.size(); ++i) {
      residual[i] = LeaveOneOutResidual(*model, projections, track, track[i]);
      if (std::isfinite(residual[i])) finite.push_back(residual[i]);
    }
    const double typical = finite.empty() ? 0.0 : UpperMedian(std::move(finite));
    std::vector<size_t> dropped;
    for (size_t i : unlike) {
      if (residual[i] <= typical) {
        images.insert(track[i].first);
        ++report.segments_spared;
      } else {
        dropped.push_back(i);  // NaN (the others fix no line) too: the geometry cannot vouch for it
      }
    }
    unlike.swap(dropped);
    if (unlike.empty()) continue;
    if (static_cast<int>(images.size()) < min_views) {
      ++report.tracks_left_whole;
      continue;
    }
    for (size_t i : unlike) model->segments2D.at(track[i]).line3D_id = colmap::kInvalidLine3DId;
    report.segments_dropped += static_cast<int>(unlike.size());
  }
  return report;
}

}  // namespace model
}  // namespace plucker
