#pragma once

// Edits of a model's line map for the evaluation tests: relabel its LINE3D_IDs by a random permutation
// (tracks follow, so the model stays valid) and add random segments with no track.
#include <Eigen/Core>
#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::testing {

// Returns new_id_of[old id]. The new ids are the old ids permuted (so an id match pairs wrong lines).
inline std::map<colmap::line3D_t, colmap::line3D_t> ShuffleLineIds(colmap::Reconstruction* model,
                                                                   std::mt19937_64* rng) {
  std::vector<colmap::line3D_t> ids;
  for (const auto& [id, line] : model->lines3D) ids.push_back(id);
  std::vector<colmap::line3D_t> permuted = ids;
  std::shuffle(permuted.begin(), permuted.end(), *rng);
  std::map<colmap::line3D_t, colmap::line3D_t> new_id_of;
  for (size_t i = 0; i < ids.size(); ++i) new_id_of[ids[i]] = permuted[i];
  std::map<colmap::line3D_t, colmap::Line3D> lines;
  for (auto& [id, line] : model->lines3D) {
    line.line3D_id = new_id_of[id];
    lines[line.line3D_id] = line;
  }
  model->lines3D = std::move(lines);
  for (auto& [key, segment] : model->segments2D) {
    const auto it = new_id_of.find(segment.line3D_id);
    if (it != new_id_of.end()) segment.line3D_id = it->second;
  }
  return new_id_of;
}

// Adds round(fraction × lines) segments, each with a uniform random
// midpoint in the map's bounding box, a uniform random direction and a length drawn from the map's own
// segment lengths. Ids follow the largest existing one. Returns the added ids.
inline std::set<colmap::line3D_t> AddRandomSegments(colmap::Reconstruction* model, double fraction,
                                                    std::mt19937_64* rng) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  std::vector<double> lengths;
  colmap::line3D_t next = 0;
  for (const auto& [id, line] : model->lines3D) {
    lo = lo.cwiseMin(line.p1).cwiseMin(line.p2);
    hi = hi.cwiseMax(line.p1).cwiseMax(line.p2);
    lengths.push_back((line.p2 - line.p1).norm());
    next = std::max(next, id + 1);
  }
  const int count = static_cast<int>(std::lround(fraction * model->lines3D.size()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::set<colmap::line3D_t> added;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d mid = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(*rng), u(*rng), u(*rng)));
    const Eigen::Vector3d dir = Eigen::Vector3d(g(*rng), g(*rng), g(*rng)).normalized();
    const double length = lengths[static_cast<size_t>(u(*rng) * lengths.size()) % lengths.size()];
    colmap::Line3D line;
    line.line3D_id = next;
    line.p1 = mid - 0.5 * length * dir;
    line.p2 = mid + 0.5 * length * dir;
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    line.error = -1.0;
    model->lines3D[next] = line;
    added.insert(next++);
  }
  return added;
}

}  // namespace plucker::testing
