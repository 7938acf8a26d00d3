#include "plucker/evaluation/model_correspondence.h"

#include <algorithm>
#include <map>
#include <string>

namespace plucker {
namespace evaluation {

namespace {

// The track's observations as (image NAME, POINT2D_IDX), sorted; elements naming no image are left out.
std::vector<std::pair<std::string, colmap::point2D_t>> Observations(const colmap::Reconstruction& model,
                                                                    const colmap::Point3D& point) {
  std::vector<std::pair<std::string, colmap::point2D_t>> out;
  out.reserve(point.track.size());
  for (const colmap::TrackElement& element : point.track) {
    const auto image = model.images.find(element.image_id);
    if (image != model.images.end()) out.emplace_back(image->second.name, element.point2D_idx);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool ShareObservation(const std::vector<std::pair<std::string, colmap::point2D_t>>& a,
                      const std::vector<std::pair<std::string, colmap::point2D_t>>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    if (*i < *j) ++i;
    else ++j;
  }
  return false;
}

}  // namespace

std::vector<std::pair<colmap::image_t, colmap::image_t>> ImagesByName(const colmap::Reconstruction& reference,
                                                                      const colmap::Reconstruction& estimate) {
  std::map<std::string, colmap::image_t> estimate_ids;
  for (const auto& [id, image] : estimate.images) estimate_ids.emplace(image.name, id);
  std::vector<std::pair<colmap::image_t, colmap::image_t>> pairs;
  for (const auto& [id, image] : reference.images) {
    const auto match = estimate_ids.find(image.name);
    if (match != estimate_ids.end()) pairs.emplace_back(id, match->second);
  }
  return pairs;
}

PointCorrespondences PointsById(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate) {
  PointCorrespondences out;
  std::vector<colmap::point3D_t> unchecked, agreeing;
  int checked = 0;
  for (const auto& [id, ref] : reference.points3D) {
    const auto est = estimate.points3D.find(id);
    if (est == estimate.points3D.end()) continue;
    if (ref.track.empty() || est->second.track.empty()) {
      unchecked.push_back(id);
      continue;
    }
    ++checked;
    if (ShareObservation(Observations(reference, ref), Observations(estimate, est->second))) agreeing.push_back(id);
  }
  const bool same_numbering = 2 * static_cast<int>(agreeing.size()) >= checked;
  if (!same_numbering) agreeing.clear();
  out.unrelated = checked - static_cast<int>(agreeing.size());
  out.ids = unchecked;
  out.ids.insert(out.ids.end(), agreeing.begin(), agreeing.end());
  std::sort(out.ids.begin(), out.ids.end());
  return out;
}

}  // namespace evaluation
}  // namespace plucker
