#include "plucker/pipeline/min_cost_assignment.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace plucker {
namespace pipeline {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// One connected component, vertices renumbered: left 0..L-1, right 0..R-1, adjacency of the left side.
struct Component {
  std::vector<int> left_ids, right_ids;  // original ids
  std::vector<std::vector<std::pair<int, double>>> adjacency;  // left → (right, cost)
};

// Successive shortest paths on one component. match_left[i] = right or −1.
std::vector<int> SolveComponent(const Component& c) {
  const int L = static_cast<int>(c.left_ids.size()), R = static_cast<int>(c.right_ids.size());
  std::vector<int> match_left(L, -1), match_right(R, -1);
  // Potentials: free left vertices keep potential 0 (their only incoming residual arc is from the
  // source), so every reduced arc cost c + π(u) − π(v) stays ≥ 0 after each update π += d.
  std::vector<double> pot_left(L, 0.0), pot_right(R, 0.0);
  std::vector<double> dist_left(L), dist_right(R);
  std::vector<int> parent_right(R);  // the left vertex a right vertex was reached from
  using Item = std::pair<double, int>;  // (distance, node): node < L left, else right (node − L)
  for (;;) {
    std::fill(dist_left.begin(), dist_left.end(), kInfinity);
    std::fill(dist_right.begin(), dist_right.end(), kInfinity);
    std::fill(parent_right.begin(), parent_right.end(), -1);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int u = 0; u < L; ++u) {
      if (match_left[u] < 0) {
        dist_left[u] = 0.0;
        queue.push({0.0, u});
      }
    }
    while (!queue.empty()) {
      const auto [d, node] = queue.top();
      queue.pop();
      if (node < L) {
        if (d > dist_left[node]) continue;
        for (const auto& [v, cost] : c.adjacency[node]) {
          if (match_left[node] == v) continue;  // the matched arc runs right → left only
          const double reduced = std::max(0.0, cost + pot_left[node] - pot_right[v]);
          if (d + reduced < dist_right[v]) {
            dist_right[v] = d + reduced;
            parent_right[v] = node;
            queue.push({dist_right[v], L + v});
          }
        }
      } else {
        const int v = node - L;
        if (d > dist_right[v]) continue;
        const int u = match_right[v];
        if (u < 0) continue;  // free: a path end, nothing beyond
        // Arc v → u of cost −c(u, v): reduced −c + π(v) − π(u) = 0 on a matched arc at optimum; clamp.
        double cost = 0.0;
        for (const auto& [w, edge_cost] : c.adjacency[u]) {
          if (w == v) cost = edge_cost;
        }
        const double reduced = std::max(0.0, -cost + pot_right[v] - pot_left[u]);
        if (d + reduced < dist_left[u]) {
          dist_left[u] = d + reduced;
          queue.push({dist_left[u], u});
        }
      }
    }
    // The shortest augmenting path ends at the free right vertex of least true distance d + π(v).
    int best = -1;
    double best_distance = kInfinity;
    for (int v = 0; v < R; ++v) {
      if (match_right[v] >= 0 || dist_right[v] == kInfinity) continue;
      const double true_distance = dist_right[v] + pot_right[v];
      if (true_distance < best_distance) {
        best_distance = true_distance;
        best = v;
      }
    }
    if (best < 0) break;
    for (int u = 0; u < L; ++u) {
      if (dist_left[u] < kInfinity) pot_left[u] += dist_left[u];
    }
    for (int v = 0; v < R; ++v) {
      if (dist_right[v] < kInfinity) pot_right[v] += dist_right[v];
    }
    // Augment: flip the path from `best` back to its free left start.
    for (int v = best; v >= 0;) {
      const int u = parent_right[v];
      const int previous = match_left[u];
      match_left[u] = v;
      match_right[v] = u;
      v = previous;
    }
  }
  return match_left;
}

}  // namespace

std::vector<int> MinCostMaximumMatching(int num_left, int num_right, const std::vector<AssignmentEdge>& edges) {
  std::vector<int> match(std::max(num_left, 0), -1);
  if (num_left <= 0 || num_right <= 0) return match;
  std::vector<AssignmentEdge> valid;
  valid.reserve(edges.size());
  for (const AssignmentEdge& e : edges) {
    if (e.left < 0 || e.left >= num_left || e.right < 0 || e.right >= num_right) continue;
    if (!std::isfinite(e.cost) || e.cost < 0.0) continue;
    valid.push_back(e);
  }
  // Components by union–find over left ids 0..L-1 and right ids L..L+R-1.
  std::vector<int> parent(num_left + num_right);
  std::iota(parent.begin(), parent.end(), 0);
  for (const AssignmentEdge& e : valid) {
    const int a = Find(parent, e.left), b = Find(parent, num_left + e.right);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> component_of(num_left + num_right, -1);
  std::vector<Component> components;
  std::vector<int> local(num_left + num_right, -1);  // index within its component
  auto component = [&](int vertex) -> Component& {
    const int root = Find(parent, vertex);
    if (component_of[root] < 0) {
      component_of[root] = static_cast<int>(components.size());
      components.emplace_back();
    }
    return components[component_of[root]];
  };
  std::vector<std::vector<std::pair<int, double>>> by_left(num_left);
  for (const AssignmentEdge& e : valid) by_left[e.left].push_back({e.right, e.cost});
  for (int u = 0; u < num_left; ++u) {
    if (by_left[u].empty()) continue;
    std::sort(by_left[u].begin(), by_left[u].end());
    Component& c = component(u);
    local[u] = static_cast<int>(c.left_ids.size());
    c.left_ids.push_back(u);
    c.adjacency.emplace_back();
  }
  std::vector<char> right_used(num_right, 0);
  for (const AssignmentEdge& e : valid) right_used[e.right] = 1;
  for (int v = 0; v < num_right; ++v) {
    if (!right_used[v]) continue;
    Component& c = component(num_left + v);
    local[num_left + v] = static_cast<int>(c.right_ids.size());
    c.right_ids.push_back(v);
  }
  for (int u = 0; u < num_left; ++u) {
    if (by_left[u].empty()) continue;
    Component& c = component(u);
    auto& adjacency = c.adjacency[local[u]];
    for (const auto& [v, cost] : by_left[u]) {
      // Parallel edges: keep the cheapest.
      if (!adjacency.empty() && adjacency.back().first == local[num_left + v]) continue;
      adjacency.push_back({local[num_left + v], cost});
    }
  }
  for (const Component& c : components) {
    const std::vector<int> local_match = SolveComponent(c);
    for (size_t i = 0; i < local_match.size(); ++i) {
      if (local_match[i] >= 0) match[c.left_ids[i]] = c.right_ids[local_match[i]];
    }
  }
  return match;
}

}  // namespace pipeline
}  // namespace plucker
