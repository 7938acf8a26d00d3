#include "plucker/evaluation/min_cost_assignment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

namespace plucker {
namespace evaluation {

namespace {

// A cost in Z × R, ordered lexicographically: `unmatched` counts unmatched rows, `cost` the real cost.
struct Lex {
  int64_t unmatched = 0;
  double cost = 0.0;
};
Lex operator+(const Lex& a, const Lex& b) { return {a.unmatched + b.unmatched, a.cost + b.cost}; }
Lex operator-(const Lex& a, const Lex& b) { return {a.unmatched - b.unmatched, a.cost - b.cost}; }
bool operator<(const Lex& a, const Lex& b) {
  return a.unmatched != b.unmatched ? a.unmatched < b.unmatched : a.cost < b.cost;
}
// Reduced costs are ≥ 0 in exact arithmetic; rounding may leave −1e-17 in the real part.
Lex ClampNonNegative(Lex x) {
  if (x.unmatched < 0) x = Lex{};
  if (x.unmatched == 0 && x.cost < 0.0) x.cost = 0.0;
  return x;
}

class Hungarian {
 public:
  Hungarian(int rows, int columns, std::vector<std::vector<std::pair<int, double>>> adjacency)
      : rows_(rows),
        real_columns_(columns),
        adjacency_(std::move(adjacency)),
        row_potential_(rows),
        column_potential_(columns + rows),
        row_match_(rows, -1),
        column_match_(columns + rows, -1),
        distance_(columns + rows),
        reached_(columns + rows, 0),
        done_(columns + rows, 0),
        via_row_(columns + rows, -1) {}

  void AssignRow(int source) {
    using Item = std::pair<Lex, int>;  // (distance, column)
    auto greater = [](const Item& a, const Item& b) {
      return b.first < a.first || (!(a.first < b.first) && b.second < a.second);
    };
    std::priority_queue<Item, std::vector<Item>, decltype(greater)> queue(greater);
    touched_.clear();
    rows_seen_.clear();
    auto relax_from = [&](int row, const Lex& row_distance) {
      rows_seen_.push_back({row, row_distance});
      auto relax = [&](int column, const Lex& cost) {
        if (done_[column]) return;
        const Lex d = row_distance + ClampNonNegative(cost - row_potential_[row] - column_potential_[column]);
        if (reached_[column] && !(d < distance_[column])) return;
        if (!reached_[column]) touched_.push_back(column);
        reached_[column] = 1;
        distance_[column] = d;
        via_row_[column] = row;
        queue.push({d, column});
      };
      for (const auto& [column, cost] : adjacency_[row]) relax(column, Lex{0, cost});
      relax(real_columns_ + row, Lex{1, 0.0});  // this row's own "unmatched" column
    };
    relax_from(source, Lex{});
    int end = -1;
    Lex delta;
    while (!queue.empty()) {
      const auto [d, column] = queue.top();
      queue.pop();
      if (done_[column] || distance_[column] < d) continue;
      done_[column] = 1;
      if (column_match_[column] < 0) {
        end = column;
        delta = d;
        break;
      }
      relax_from(column_match_[column], d);
    }
    // Dual update: rows reached at distance r gain δ − r, finished columns at distance d lose δ − d.
    for (const auto& [row, r] : rows_seen_) row_potential_[row] = row_potential_[row] + (delta - r);
    for (int column : touched_) {
      if (done_[column]) column_potential_[column] = column_potential_[column] - (delta - distance_[column]);
    }
    // Augment along the path back to the source.
    for (int column = end;;) {
      const int row = via_row_[column];
      const int previous = row_match_[row];
      row_match_[row] = column;
      column_match_[column] = row;
      if (row == source) break;
      column = previous;
    }
    for (int column : touched_) reached_[column] = done_[column] = 0;
  }

  std::vector<int> RealMatches() const {
    std::vector<int> match(rows_, -1);
    for (int row = 0; row < rows_; ++row) {
      if (row_match_[row] >= 0 && row_match_[row] < real_columns_) match[row] = row_match_[row];
    }
    return match;
  }

 private:
  int rows_, real_columns_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;
  std::vector<Lex> row_potential_, column_potential_;
  std::vector<int> row_match_, column_match_;
  std::vector<Lex> distance_;
  std::vector<char> reached_, done_;
  std::vector<int> via_row_;
  std::vector<int> touched_;
  std::vector<std::pair<int, Lex>> rows_seen_;
};

}  // namespace

std::vector<int> MinCostMaximumMatching(int num_left, int num_right, const std::vector<AssignmentEdge>& edges) {
  if (num_left <= 0) return {};
  if (num_right <= 0) return std::vector<int>(num_left, -1);
  std::vector<std::vector<std::pair<int, double>>> adjacency(num_left);
  for (const AssignmentEdge& e : edges) {
    if (e.left < 0 || e.left >= num_left || e.right < 0 || e.right >= num_right) continue;
    if (!std::isfinite(e.cost) || e.cost < 0.0) continue;
    adjacency[e.left].push_back({e.right, e.cost});
  }
  for (auto& row : adjacency) {
    std::sort(row.begin(), row.end());
    // Parallel edges: the cheapest (first after sorting) stays.
    row.erase(std::unique(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
              row.end());
  }
  Hungarian hungarian(num_left, num_right, adjacency);
  for (int row = 0; row < num_left; ++row) {
    if (!adjacency[row].empty()) hungarian.AssignRow(row);  // a row without edges stays unmatched
  }
  return hungarian.RealMatches();
}

}  // namespace evaluation
}  // namespace plucker
