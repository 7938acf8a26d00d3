#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace plucker {

// An axis-aligned box [lo, hi] (lo ≤ hi componentwise; lo = hi for a point).
struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();

  void Extend(const Box3& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
  // Distance from x to the box (0 inside).
  double Distance(const Eigen::Vector3d& x) const { return (lo - x).cwiseMax(x - hi).cwiseMax(0.0).norm(); }
  // The parameters t ∈ [0, 1] of p + t·u inside the box grown by `margin` on every side (the slab
  // test): false if none. The box grown by τ holds every point within τ of the box, so a segment that
  // misses it has no point within τ of anything inside the box.
  bool Clip(const Eigen::Vector3d& p, const Eigen::Vector3d& u, double margin, double* t0, double* t1) const;
};

// A bounding-volume hierarchy over primitives given by their boxes (points, triangles, anything), for
// the queries of reference_surface.h. Built top-down: each node's primitives are split at the median of
// their box centres along the longest axis of those centres' bounds (std::nth_element), down to leaves
// of at most `leaf_size`, so the build costs O(N log N) and the depth is about log2(N / leaf_size).
// Nodes are stored depth first (a node's left child follows it); the tree keeps no primitive data,
// only their indices, in leaf order.
//
// The queries are templates, so the primitive tests inline:
//   Visit(enter, leaf)   depth first; enter(box) says whether to descend into a node, leaf(index) is
//                        called for each primitive of an entered leaf.
//   VisitNearestFirst(bound, limit, enter, leaf)
//                        as Visit, but the nodes in order of bound(box) (a priority queue), none whose
//                        bound exceeds `limit`, and enter asked again when a node comes off the queue (so
//                        it may depend on what the leaves visited so far found): the primitives nearest a
//                        query first.
//   Nearest(bound, distance, limit)
//                        the least distance(index) over all primitives, below `limit` (else `limit`),
//                        with `bound(box)` a lower bound of distance over anything inside the box; the
//                        nearer child (by its bound) is searched first and a node whose bound is not
//                        below the best so far is skipped, so the result is exact whenever the bound is
//                        a true lower bound.
//   Any(enter, accept)   true as soon as accept(index) holds for a primitive of an entered leaf.
// They are const and keep their stack on the call, so threads may query one tree at once.
class AabbTree {
 public:
  struct Node {
    Box3 box;
    uint32_t first = 0;  // leaf: first slot in order(); inner node: index of the right child
    uint32_t count = 0;  // leaf: number of primitives (> 0); inner node: 0 (left child = this + 1)
  };

  AabbTree() = default;
  // At most 2^32 − 1 primitives. Empty boxes list: an empty tree (queries find nothing).
  explicit AabbTree(const std::vector<Box3>& boxes, int leaf_size = 8);

  bool empty() const { return nodes_.empty(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }

  template <typename Enter, typename Leaf>
  void Visit(Enter&& enter, Leaf&& leaf) const {
    if (nodes_.empty()) return;
    uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!enter(node.box)) continue;
      if (node.count > 0) {
        for (uint32_t k = node.first; k < node.first + node.count; ++k) leaf(order_[k]);
        continue;
      }
      const uint32_t self = static_cast<uint32_t>(&node - nodes_.data());
      stack[top++] = node.first;  // right, popped after the left
      stack[top++] = self + 1;
    }
  }

  template <typename Bound, typename Enter, typename Leaf>
  void VisitNearestFirst(Bound&& bound, double limit, Enter&& enter, Leaf&& leaf) const {
    if (nodes_.empty() || !(bound(nodes_[0].box) <= limit)) return;
    std::vector<std::pair<double, uint32_t>> heap;  // a min-heap on the bound
    auto later = [](const std::pair<double, uint32_t>& a, const std::pair<double, uint32_t>& b) {
      return a.first > b.first;
    };
    heap.push_back({bound(nodes_[0].box), 0});
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const uint32_t index = heap.back().second;
      heap.pop_back();
      const Node& node = nodes_[index];
      if (!enter(node.box)) continue;
      if (node.count > 0) {
        for (uint32_t k = node.first; k < node.first + node.count; ++k) leaf(order_[k]);
        continue;
      }
      for (const uint32_t child : {index + 1, node.first}) {
        const double child_bound = bound(nodes_[child].box);
        if (!(child_bound <= limit)) continue;
        heap.push_back({child_bound, child});
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }

  template <typename Bound, typename Distance>
  double Nearest(Bound&& bound, Distance&& distance, double limit) const {
    double best = limit;
    if (nodes_.empty()) return best;
    std::pair<double, uint32_t> stack[kMaxDepth];
    int top = 0;
    stack[top++] = {bound(nodes_[0].box), 0};
    while (top > 0) {
      const auto [node_bound, index] = stack[--top];
      if (!(node_bound < best)) continue;
      const Node& node = nodes_[index];
      if (node.count > 0) {
        for (uint32_t k = node.first; k < node.first + node.count; ++k) best = std::min(best, distance(order_[k]));
        continue;
      }
      const uint32_t left = index + 1, right = node.first;
      const double left_bound = bound(nodes_[left].box), right_bound = bound(nodes_[right].box);
      // The nearer one on top of the stack: searched first.
      if (left_bound < right_bound) {
        stack[top++] = {right_bound, right};
        stack[top++] = {left_bound, left};
      } else {
        stack[top++] = {left_bound, left};
        stack[top++] = {right_bound, right};
      }
    }
    return best;
  }

  template <typename Enter, typename Accept>
  bool Any(Enter&& enter, Accept&& accept) const {
    bool found = false;
    if (nodes_.empty()) return false;
    uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0 && !found) {
      const Node& node = nodes_[stack[--top]];
      if (!enter(node.box)) continue;
      if (node.count > 0) {
        for (uint32_t k = node.first; k < node.first + node.count && !found; ++k) found = accept(order_[k]);
        continue;
      }
      const uint32_t self = static_cast<uint32_t>(&node - nodes_.data());
      stack[top++] = node.first;
      stack[top++] = self + 1;
    }
    return found;
  }

 private:
  // A depth-first stack holds at most one pending right child per level plus the current pair; the
  // median split bounds the depth by log2 of the primitive count (< 32), so 128 is ample.
  static constexpr int kMaxDepth = 128;

  struct Item {
    Eigen::Vector3d centre;
    uint32_t index;
  };
  // Builds the node for items[begin, end) and returns its index; its box is its children's.
  uint32_t Build(const std::vector<Box3>& boxes, std::vector<Item>* items, uint32_t begin, uint32_t end, int leaf_size);

  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
};

}  // namespace plucker
