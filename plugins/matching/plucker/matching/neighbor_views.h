#pragma once

#include <string>
#include <utility>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/matching_view.h"

namespace plucker {
namespace matching {

// Which images each image is matched with. Matching every pair costs n²; matching each image with a
// fixed number of neighbours costs n·k, which is what makes line matching linear in the images.
//
// With 3D points: neighbours are the images that share the most points with it (co-visibility, as
// Line3D++ and LIMAP choose them), at least `min_shared_points`, at most `num_neighbors`, ties by id.
// Without points (a model fresh from a pose source that kept no points): the images whose viewing
// frustum overlaps this one's the most — a fixed grid of rays of this image, sampled at depths around
// the typical distance to the other cameras, projected into the other image (fraction in front and
// inside). That fallback is O(n²) in the images and says so in `source`.
struct NeighborViews {
  // neighbors[v] = indices into the views (not IMAGE_IDs), best first.
  std::vector<std::vector<int>> neighbors;
  // The image pairs to match: (v, w) with v < w and w a neighbour of v or v of w; sorted.
  std::vector<std::pair<int, int>> pairs;
  bool from_points = true;
  std::string source;  // a sentence for the report
};

NeighborViews FindNeighborViews(const colmap::Reconstruction& model, const std::vector<MatchingView>& views,
                                const LineMatchingOptions& options);

}  // namespace matching
}  // namespace plucker
