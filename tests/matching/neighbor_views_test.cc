#include "plucker/matching/neighbor_views.h"

#include <gtest/gtest.h>

#include <set>

#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SimulateDetections;
using testing::Views;

// Shared points of two images, counted directly from the images' keypoints.
int SharedPoints(const colmap::Reconstruction& model, colmap::image_t a, colmap::image_t b) {
  std::set<colmap::point3D_t> in_a;
  for (const colmap::Point2D& p : model.images.at(a).points2D) {
    if (p.HasPoint3D()) in_a.insert(p.point3D_id);
  }
  std::set<colmap::point3D_t> shared;
  for (const colmap::Point2D& p : model.images.at(b).points2D) {
    if (p.HasPoint3D() && in_a.count(p.point3D_id)) shared.insert(p.point3D_id);
  }
  return static_cast<int>(shared.size());
}

TEST(NeighborViewsTest, CoVisibilityPicksTheImagesSharingMostPoints) {
  simulation::SimulationOptions scene = Scene("box", 16, 10);
  scene.points = 2000;
  const simulation::SimulatedDetections sim = SimulateDetections(scene, CleanDetections());
  const std::vector<MatchingView> views = Views(sim.model);
  LineMatchingOptions options;
  options.num_neighbors = 4;
  const NeighborViews neighbors = FindNeighborViews(sim.model, views, options);
  EXPECT_TRUE(neighbors.from_points);
  ASSERT_EQ(neighbors.neighbors.size(), views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    ASSERT_EQ(neighbors.neighbors[v].size(), 4u);
    // Every chosen neighbour shares at least as many points as every image not chosen.
    int worst_chosen = 1 << 30;
    for (int w : neighbors.neighbors[v]) {
      worst_chosen = std::min(worst_chosen, SharedPoints(sim.model, views[v].image_id, views[w].image_id));
    }
    for (size_t w = 0; w < views.size(); ++w) {
      if (w == v || std::count(neighbors.neighbors[v].begin(), neighbors.neighbors[v].end(), static_cast<int>(w)))
        continue;
      EXPECT_LE(SharedPoints(sim.model, views[v].image_id, views[w].image_id), worst_chosen);
    }
  }
  // Pairs: each neighbour relation once, v < w; at most n·k.
  EXPECT_LE(neighbors.pairs.size(), views.size() * 4);
  for (const auto& [v, w] : neighbors.pairs) EXPECT_LT(v, w);
  EXPECT_TRUE(std::is_sorted(neighbors.pairs.begin(), neighbors.pairs.end()));
}

// Without points the frusta decide, and the source says so. On the ring the nearest cameras overlap
// most: an image's first neighbour is one of the two adjacent on the ring.
TEST(NeighborViewsTest, WithoutPointsTheViewingFrustaDecide) {
  simulation::SimulatedDetections sim = SimulateDetections(Scene("box", 12, 10), CleanDetections());
  sim.model.points3D.clear();
  for (auto& [id, image] : sim.model.images) image.points2D.clear();
  const std::vector<MatchingView> views = Views(sim.model);
  LineMatchingOptions options;
  options.num_neighbors = 3;
  const NeighborViews neighbors = FindNeighborViews(sim.model, views, options);
  EXPECT_FALSE(neighbors.from_points);
  EXPECT_NE(neighbors.source.find("no 3D points"), std::string::npos);
  const int n = static_cast<int>(views.size());
  for (int v = 0; v < n; ++v) {
    ASSERT_FALSE(neighbors.neighbors[v].empty());
    const int first = neighbors.neighbors[v][0];
    EXPECT_TRUE(first == (v + 1) % n || first == (v + n - 1) % n) << "image " << v << " first neighbour " << first;
  }
}

}  // namespace
}  // namespace plucker::matching
