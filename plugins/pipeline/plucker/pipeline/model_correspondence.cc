#include "plucker/pipeline/model_correspondence.h"

#include <map>
#include <string>

namespace plucker {
namespace pipeline {

namespace {

constexpr double kSameObservationPx = 1e-6;

struct Observation {
  const std::string* name = nullptr;
  Eigen::Vector2d xy;
};

// The track's observations that exist in the model (a dangling element is ignored, not trusted).
std::vector<Observation> Observations(const colmap::Reconstruction& model, const colmap::Point3D& point) {
  std::vector<Observation> out;
  out.reserve(point.track.size());
  for (const colmap::TrackElement& element : point.track) {
    const auto image = model.images.find(element.image_id);
    if (image == model.images.end() || element.point2D_idx >= image->second.points2D.size()) continue;
    out.push_back({&image->second.name, image->second.points2D[element.point2D_idx].xy});
  }
  return out;
}

bool ShareObservation(const std::vector<Observation>& a, const std::vector<Observation>& b) {
  for (const Observation& x : a) {
    for (const Observation& y : b) {
      if (*x.name == *y.name && (x.xy - y.xy).cwiseAbs().maxCoeff() <= kSameObservationPx) return true;
    }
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
  for (const auto& [id, ref] : reference.points3D) {
    const auto est = estimate.points3D.find(id);
    if (est == estimate.points3D.end()) continue;
    if (!ref.track.empty() && !est->second.track.empty() &&
        !ShareObservation(Observations(reference, ref), Observations(estimate, est->second))) {
      ++out.unrelated;
      continue;
    }
    out.ids.push_back(id);
  }
  return out;
}

}  // namespace pipeline
}  // namespace plucker
