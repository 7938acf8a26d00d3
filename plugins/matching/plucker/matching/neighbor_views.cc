#include "plucker/matching/neighbor_views.h"

#include <algorithm>
#include <map>
#include <set>

#include "plucker/base/upper_median.h"

namespace plucker {
namespace matching {

namespace {

using Scored = std::pair<double, int>;  // (score, view index)

// Best first; ties by index so that the order is the same everywhere.
void SortAndTruncate(std::vector<Scored>* scored, int keep) {
  std::sort(scored->begin(), scored->end(), [](const Scored& a, const Scored& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  if (static_cast<int>(scored->size()) > keep) scored->resize(keep);
}

std::vector<std::vector<Scored>> CoVisibility(const colmap::Reconstruction& model,
                                              const std::vector<MatchingView>& views) {
  std::map<colmap::image_t, int> index;
  for (size_t v = 0; v < views.size(); ++v) index[views[v].image_id] = static_cast<int>(v);
  std::vector<std::map<int, int>> shared(views.size());
  std::vector<int> seen;
  for (const auto& [id, point] : model.points3D) {
    seen.clear();
    for (const colmap::TrackElement& element : point.track) {
      const auto found = index.find(element.image_id);
      if (found != index.end()) seen.push_back(found->second);
    }
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (size_t a = 0; a < seen.size(); ++a) {
      for (size_t b = a + 1; b < seen.size(); ++b) {
        ++shared[seen[a]][seen[b]];
        ++shared[seen[b]][seen[a]];
      }
    }
  }
  std::vector<std::vector<Scored>> scored(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    for (const auto& [w, count] : shared[v]) scored[v].emplace_back(count, w);
  }
  return scored;
}

// Fraction of a grid of points in front of `from` (7×5 pixels × 4 depths) that `to` sees.
double FrustumOverlap(const MatchingView& from, const MatchingView& to, double typical_distance) {
  const Eigen::Matrix3d ray_from_pixel = from.R.transpose() * from.K.inverse();
  int inside = 0;
  int total = 0;
  for (int gx = 0; gx < 7; ++gx) {
    for (int gy = 0; gy < 5; ++gy) {
      const Eigen::Vector2d pixel(from.width * (gx + 0.5) / 7.0, from.height * (gy + 0.5) / 5.0);
      const Eigen::Vector3d ray = ray_from_pixel * pixel.homogeneous();
      for (double depth_factor : {0.5, 1.0, 2.0, 4.0}) {
        const Eigen::Vector3d X = from.center + depth_factor * typical_distance * ray;
        ++total;
        if (to.Depth(X) <= 0.0) continue;
        const Eigen::Vector2d x = to.Project(X);
        if (x.x() >= 0.0 && x.y() >= 0.0 && x.x() <= to.width && x.y() <= to.height) ++inside;
      }
    }
  }
  return static_cast<double>(inside) / total;
}

std::vector<std::vector<Scored>> FrustaOverlap(const std::vector<MatchingView>& views) {
  std::vector<std::vector<Scored>> scored(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    // The typical depth: the median distance to the other cameras (the scale of the capture).
    std::vector<double> distances;
    for (size_t w = 0; w < views.size(); ++w) {
      if (w != v) distances.push_back((views[w].center - views[v].center).norm());
    }
    if (distances.empty()) continue;
    const double typical = UpperMedian(std::move(distances));
    if (!(typical > 0.0)) continue;
    for (size_t w = 0; w < views.size(); ++w) {
      if (w == v) continue;
      const double overlap = FrustumOverlap(views[v], views[w], typical);
      if (overlap > 0.05) scored[v].emplace_back(overlap, static_cast<int>(w));
    }
  }
  return scored;
}

}  // namespace

NeighborViews FindNeighborViews(const colmap::Reconstruction& model, const std::vector<MatchingView>& views,
                                const LineMatchingOptions& options) {
  NeighborViews result;
  bool any_points = false;
  for (const auto& [id, point] : model.points3D) {
    if (point.track.size() >= 2) {
      any_points = true;
      break;
    }
  }
  std::vector<std::vector<Scored>> scored;
  if (any_points) {
    scored = CoVisibility(model, views);
    for (auto& list : scored) {
      list.erase(std::remove_if(list.begin(), list.end(),
                                [&](const Scored& s) { return s.first < options.min_shared_points; }),
                 list.end());
    }
    result.source = "co-visibility of the model's 3D points (up to " + std::to_string(options.num_neighbors) +
                    " neighbours sharing at least " + std::to_string(options.min_shared_points) + " points)";
  } else {
    result.from_points = false;
    scored = FrustaOverlap(views);
    result.source = "the model has no 3D points: neighbour views from overlapping viewing frusta (up to " +
                    std::to_string(options.num_neighbors) + " per image; this fallback costs n² in the images)";
  }
  result.neighbors.resize(views.size());
  std::set<std::pair<int, int>> pairs;
  for (size_t v = 0; v < views.size(); ++v) {
    SortAndTruncate(&scored[v], options.num_neighbors);
    for (const Scored& s : scored[v]) {
      result.neighbors[v].push_back(s.second);
      pairs.insert({std::min<int>(v, s.second), std::max<int>(v, s.second)});
    }
  }
  result.pairs.assign(pairs.begin(), pairs.end());
  return result;
}

}  // namespace matching
}  // namespace plucker
