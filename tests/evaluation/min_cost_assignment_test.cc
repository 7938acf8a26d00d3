#include "plucker/evaluation/min_cost_assignment.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>
#include <set>

namespace plucker::evaluation {
namespace {

struct Best {
  int size = 0;
  double cost = 0.0;
};

// Exhaustive search over all matchings: the largest size, then the least cost.
Best BruteForce(int num_left, int num_right, const std::vector<AssignmentEdge>& edges) {
  std::vector<std::vector<std::pair<int, double>>> adjacency(num_left);
  for (const auto& e : edges) adjacency[e.left].push_back({e.right, e.cost});
  Best best;
  best.cost = std::numeric_limits<double>::infinity();
  std::vector<char> used(num_right, 0);
  std::function<void(int, int, double)> recurse = [&](int u, int size, double cost) {
    if (u == num_left) {
      if (size > best.size || (size == best.size && cost < best.cost)) best = {size, cost};
      return;
    }
    recurse(u + 1, size, cost);  // u unmatched
    for (const auto& [v, c] : adjacency[u]) {
      if (used[v]) continue;
      used[v] = 1;
      recurse(u + 1, size + 1, cost + c);
      used[v] = 0;
    }
  };
  recurse(0, 0, 0.0);
  if (best.size == 0) best.cost = 0.0;
  return best;
}

Best Evaluate(const std::vector<int>& match, const std::vector<AssignmentEdge>& edges, int num_right) {
  Best result;
  std::set<int> rights;
  for (size_t u = 0; u < match.size(); ++u) {
    if (match[u] < 0) continue;
    EXPECT_TRUE(rights.insert(match[u]).second) << "right vertex " << match[u] << " matched twice";
    EXPECT_LT(match[u], num_right);
    double cost = std::numeric_limits<double>::infinity();
    for (const auto& e : edges) {
      if (e.left == static_cast<int>(u) && e.right == match[u]) cost = std::min(cost, e.cost);
    }
    EXPECT_TRUE(std::isfinite(cost)) << "matched pair (" << u << ", " << match[u] << ") is not an edge";
    ++result.size;
    result.cost += cost;
  }
  return result;
}

TEST(MinCostAssignmentTest, PrefersTheCheaperOfTwoCompetitorsForOneRightVertex) {
  // Left 0 and 1 both want right 0; matching left 0 first (cost 5) would be wrong.
  const std::vector<int> match = MinCostMaximumMatching(2, 1, {{0, 0, 5.0}, {1, 0, 1.0}});
  EXPECT_EQ(match, (std::vector<int>{-1, 0}));
}

TEST(MinCostAssignmentTest, MaximumSizeBeforeCost) {
  // The cheap pair (0,0) would block (1,0); the maximum matching is {(0,1), (1,0)}.
  const std::vector<int> match = MinCostMaximumMatching(2, 2, {{0, 0, 0.1}, {0, 1, 3.0}, {1, 0, 2.0}});
  EXPECT_EQ(match, (std::vector<int>{1, 0}));
}

TEST(MinCostAssignmentTest, EqualsExhaustiveSearchOnRandomSparseProblems) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> cost(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int L = 1 + static_cast<int>(rng() % 7), R = 1 + static_cast<int>(rng() % 7);
    const double density = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    std::vector<AssignmentEdge> edges;
    for (int u = 0; u < L; ++u) {
      for (int v = 0; v < R; ++v) {
        if (std::uniform_real_distribution<double>(0, 1)(rng) < density) {
          // Some integer costs to make ties (the sizes and costs must still be optimal).
          edges.push_back({u, v, trial % 3 == 0 ? std::floor(4.0 * cost(rng)) : cost(rng)});
        }
      }
    }
    const Best expected = BruteForce(L, R, edges);
    const Best got = Evaluate(MinCostMaximumMatching(L, R, edges), edges, R);
    ASSERT_EQ(got.size, expected.size) << "trial " << trial;
    ASSERT_NEAR(got.cost, expected.cost, 1e-12) << "trial " << trial;
  }
}

TEST(MinCostAssignmentTest, IgnoresInvalidEdgesAndIsDeterministic) {
  const std::vector<AssignmentEdge> edges = {{0, 0, -1.0}, {0, 1, NAN}, {5, 0, 1.0}, {0, 7, 1.0}, {1, 1, 0.5}};
  EXPECT_EQ(MinCostMaximumMatching(2, 2, edges), (std::vector<int>{-1, 1}));
  EXPECT_EQ(MinCostMaximumMatching(0, 3, edges), std::vector<int>{});
  // Equal costs: the same answer every time.
  const std::vector<AssignmentEdge> ties = {{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}};
  const std::vector<int> first = MinCostMaximumMatching(2, 2, ties);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(MinCostMaximumMatching(2, 2, ties), first);
}

}  // namespace
}  // namespace plucker::evaluation
