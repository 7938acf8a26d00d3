#pragma once

#include <vector>

namespace plucker {
namespace evaluation {

// Optimal one-to-one assignment on a sparse bipartite graph: among all matchings of maximum size (as
// many pairs as the allowed edges permit), one of least total cost.
//
// Solved as a left-perfect assignment: every left vertex also gets a private "unmatched" column whose
// cost is one unit of a higher order (costs are pairs (unmatched count, cost) compared
// lexicographically, so no big-M constant spoils the precision of the real costs). Minimising that
// total first minimises the number of unmatched left vertices (i.e. maximises the matching) and then
// the cost. The assignment is the Hungarian method in its shortest-augmenting-path form: one row at a
// time, Dijkstra on reduced costs c − u − v over the sparse edges, stopping at the first free column,
// then the dual update. A search only visits the alternating paths around its row, so a sparse problem
// (a few candidate pairs per line) costs little more than its edges, whatever the size of its
// connected components. Deterministic: rows in ascending order, ties to the lower index.
struct AssignmentEdge {
  int left = 0;
  int right = 0;
  double cost = 0.0;  // finite, ≥ 0
};

// match_of_left[i] = the right vertex matched to left vertex i, or −1. Edges with a vertex outside
// [0, num_left) × [0, num_right) or a negative or non-finite cost are ignored; of parallel edges the
// cheapest counts.
std::vector<int> MinCostMaximumMatching(int num_left, int num_right, const std::vector<AssignmentEdge>& edges);

}  // namespace evaluation
}  // namespace plucker
