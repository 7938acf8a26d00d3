#pragma once

#include <vector>

namespace plucker {
namespace pipeline {

// Optimal one-to-one assignment on a sparse bipartite graph: among all matchings of maximum size (as
// many pairs as the allowed edges permit), one of least total cost.
//
// Solved by successive shortest augmenting paths (Dijkstra on reduced costs with Johnson potentials,
// from all free left vertices at once), which yields for every k a least-cost matching of size k, and
// so a least-cost maximum matching when no augmenting path is left. Each connected component of the
// graph is solved on its own, so a sparse problem (a few candidate pairs per line) costs about
// (pairs in a component) × (its edges) · log, not the n³ of a dense Hungarian. Deterministic: ties go
// to the lower index.
struct AssignmentEdge {
  int left = 0;
  int right = 0;
  double cost = 0.0;  // finite, ≥ 0
};

// match_of_left[i] = the right vertex matched to left vertex i, or −1. Edges with a vertex outside
// [0, num_left) × [0, num_right) or a negative or non-finite cost are ignored.
std::vector<int> MinCostMaximumMatching(int num_left, int num_right, const std::vector<AssignmentEdge>& edges);

}  // namespace pipeline
}  // namespace plucker
