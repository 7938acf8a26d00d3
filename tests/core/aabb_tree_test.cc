#include "plucker/geometry/aabb_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

namespace plucker {
namespace {

using Eigen::Vector3d;

std::vector<Box3> RandomBoxes(std::mt19937_64* rng, int n, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.0, size);
  std::vector<Box3> boxes;
  for (int i = 0; i < n; ++i) {
    const Vector3d lo(u(*rng), u(*rng), u(*rng));
    boxes.push_back({lo, lo + Vector3d(s(*rng), s(*rng), s(*rng))});
  }
  return boxes;
}

bool Overlap(const Box3& a, const Box3& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

TEST(AabbTreeTest, EveryPrimitiveIsInOneLeafAndInsideEveryBoxAboveIt) {
  std::mt19937_64 rng(1);
  for (int n : {1, 7, 8, 9, 1000}) {
    const std::vector<Box3> boxes = RandomBoxes(&rng, n, 0.1);
    const AabbTree tree(boxes, 4);
    std::vector<int> seen(n, 0);
    // Walk with the path of boxes above.
    std::vector<std::pair<uint32_t, std::vector<Box3>>> stack = {{0, {}}};
    while (!stack.empty()) {
      auto [index, above] = stack.back();
      stack.pop_back();
      const AabbTree::Node& node = tree.nodes()[index];
      above.push_back(node.box);
      if (node.count > 0) {
        EXPECT_LE(node.count, 4u);
        for (uint32_t k = node.first; k < node.first + node.count; ++k) {
          const uint32_t i = tree.order()[k];
          ++seen[i];
          for (const Box3& box : above) {
            EXPECT_TRUE((box.lo.array() <= boxes[i].lo.array()).all() && (boxes[i].hi.array() <= box.hi.array()).all());
          }
        }
        continue;
      }
      stack.push_back({node.first, above});
      stack.push_back({index + 1, above});
    }
    for (int i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << i;
  }
  EXPECT_TRUE(AabbTree(std::vector<Box3>()).empty());
}

TEST(AabbTreeTest, VisitFindsWhatBruteForceFinds) {
  std::mt19937_64 rng(2);
  const std::vector<Box3> boxes = RandomBoxes(&rng, 3000, 0.05);
  const AabbTree tree(boxes);
  for (int query = 0; query < 200; ++query) {
    const Box3 q = RandomBoxes(&rng, 1, 0.3)[0];
    std::set<uint32_t> found, expected;
    tree.Visit([&](const Box3& box) { return Overlap(box, q); },
               [&](uint32_t i) {
                 if (Overlap(boxes[i], q)) found.insert(i);
               });
    for (uint32_t i = 0; i < boxes.size(); ++i) {
      if (Overlap(boxes[i], q)) expected.insert(i);
    }
    EXPECT_EQ(found, expected);
  }
}

TEST(AabbTreeTest, NearestAndAnyMatchBruteForce) {
  std::mt19937_64 rng(3);
  std::vector<Box3> points = RandomBoxes(&rng, 5000, 0.0);
  points.push_back(points[10]);  // a duplicate
  const AabbTree tree(points);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int query = 0; query < 300; ++query) {
    const Vector3d x(u(rng), u(rng), u(rng));
    double expected = std::numeric_limits<double>::infinity();
    for (const Box3& p : points) expected = std::min(expected, (p.lo - x).norm());
    const double nearest =
        tree.Nearest([&](const Box3& box) { return box.Distance(x); },
                     [&](uint32_t i) { return (points[i].lo - x).norm(); }, std::numeric_limits<double>::infinity());
    EXPECT_EQ(nearest, expected);
    for (double radius : {0.5 * expected, 1.01 * expected}) {
      const bool any = tree.Any([&](const Box3& box) { return box.Distance(x) <= radius; },
                                [&](uint32_t i) { return (points[i].lo - x).norm() <= radius; });
      EXPECT_EQ(any, expected <= radius);
    }
  }
  // All at one place: one leaf, still found.
  const AabbTree same(std::vector<Box3>(100, Box3{Vector3d::Ones(), Vector3d::Ones()}));
  EXPECT_EQ(same.nodes().size(), 1u);
  EXPECT_EQ(same.Nearest([&](const Box3& box) { return box.Distance(Vector3d::Zero()); },
                         [&](uint32_t) { return std::sqrt(3.0); }, 10.0),
            std::sqrt(3.0));
}

TEST(AabbTreeTest, VisitNearestFirstVisitsWhatBruteForceFindsInOrderOfTheBound) {
  std::mt19937_64 rng(4);
  const std::vector<Box3> points = RandomBoxes(&rng, 4000, 0.0);
  const AabbTree tree(points);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int query = 0; query < 100; ++query) {
    const Vector3d x(u(rng), u(rng), u(rng));
    const double radius = 0.3;
    std::vector<uint32_t> visited;
    std::vector<double> popped;  // the bounds of the nodes in the order they come off the queue
    tree.VisitNearestFirst([&](const Box3& box) { return box.Distance(x); }, radius,
                           [&](const Box3& box) {
                             popped.push_back(box.Distance(x));
                             return true;
                           },
                           [&](uint32_t i) { visited.push_back(i); });
    EXPECT_TRUE(std::is_sorted(popped.begin(), popped.end()));
    for (double bound : popped) EXPECT_LE(bound, radius);
    const std::set<uint32_t> found(visited.begin(), visited.end());
    EXPECT_EQ(found.size(), visited.size()) << "each primitive once";
    for (uint32_t i = 0; i < points.size(); ++i) {
      if ((points[i].lo - x).norm() <= radius) {
        EXPECT_TRUE(found.count(i)) << i;
      }
    }
  }
}

TEST(AabbTreeTest, ClipIsTheSlabTest) {
  const Box3 box{Vector3d(0, 0, 0), Vector3d(1, 1, 1)};
  double t0, t1;
  ASSERT_TRUE(box.Clip(Vector3d(-1, 0.5, 0.5), Vector3d(3, 0, 0), 0.0, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(t1, 2.0 / 3.0);
  ASSERT_TRUE(box.Clip(Vector3d(-1, 0.5, 0.5), Vector3d(3, 0, 0), 0.5, &t0, &t1));
  EXPECT_DOUBLE_EQ(t0, 0.5 / 3.0);
  EXPECT_DOUBLE_EQ(t1, 2.5 / 3.0);
  EXPECT_FALSE(box.Clip(Vector3d(-1, 1.2, 0.5), Vector3d(3, 0, 0), 0.1, &t0, &t1));
  EXPECT_TRUE(box.Clip(Vector3d(-1, 1.2, 0.5), Vector3d(3, 0, 0), 0.2, &t0, &t1));
  EXPECT_FALSE(box.Clip(Vector3d(-3, 0.5, 0.5), Vector3d(1, 0, 0), 0.5, &t0, &t1)) << "stops short";
  EXPECT_DOUBLE_EQ(box.Distance(Vector3d(4, 5, 0.5)), 5.0);
  EXPECT_DOUBLE_EQ(box.Distance(Vector3d(0.5, 0.5, 0.5)), 0.0);
}

}  // namespace
}  // namespace plucker
