#include "plucker/geometry/aabb_tree.h"

#include <algorithm>

namespace plucker {

bool Box3::Clip(const Eigen::Vector3d& p, const Eigen::Vector3d& u, double margin, double* t0, double* t1) const {
  double from = 0.0, to = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double low = lo[k] - margin, high = hi[k] + margin;
    if (u[k] == 0.0) {
      if (p[k] < low || p[k] > high) return false;
      continue;
    }
    double a = (low - p[k]) / u[k], b = (high - p[k]) / u[k];
    if (a > b) std::swap(a, b);
    from = std::max(from, a);
    to = std::min(to, b);
    if (from > to) return false;
  }
  *t0 = from;
  *t1 = to;
  return true;
}

AabbTree::AabbTree(const std::vector<Box3>& boxes, int leaf_size) {
  if (boxes.empty()) return;
  // The centres with their indices side by side, so that the splits sort contiguous memory.
  std::vector<Item> items(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) items[i] = {0.5 * (boxes[i].lo + boxes[i].hi), static_cast<uint32_t>(i)};
  nodes_.reserve(2 * (boxes.size() / std::max(1, leaf_size) + 1));
  Build(boxes, &items, 0, static_cast<uint32_t>(boxes.size()), std::max(1, leaf_size));
  order_.resize(items.size());
  for (size_t k = 0; k < items.size(); ++k) order_[k] = items[k].index;
}

uint32_t AabbTree::Build(const std::vector<Box3>& boxes, std::vector<Item>* items, uint32_t begin, uint32_t end,
                         int leaf_size) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Item* item = items->data();
  Eigen::Vector3d lo = item[begin].centre, hi = lo;
  for (uint32_t k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(item[k].centre);
    hi = hi.cwiseMax(item[k].centre);
  }
  const Eigen::Vector3d extent = hi - lo;
  if (end - begin <= static_cast<uint32_t>(leaf_size) || extent.maxCoeff() == 0.0) {
    // Small enough, or every centre at one place (no split separates them): a leaf.
    Box3 box = boxes[item[begin].index];
    for (uint32_t k = begin + 1; k < end; ++k) box.Extend(boxes[item[k].index]);
    nodes_[index] = {box, begin, end - begin};
    return index;
  }
  int axis = 0;
  extent.maxCoeff(&axis);
  const uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(item + begin, item + middle, item + end,
                   [axis](const Item& a, const Item& b) { return a.centre[axis] < b.centre[axis]; });
  const uint32_t left = Build(boxes, items, begin, middle, leaf_size);  // = index + 1
  const uint32_t right = Build(boxes, items, middle, end, leaf_size);
  Box3 box = nodes_[left].box;
  box.Extend(nodes_[right].box);
  nodes_[index] = {box, right, 0};
  return index;
}

}  // namespace plucker
