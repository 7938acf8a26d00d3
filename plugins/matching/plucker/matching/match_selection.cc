#include "plucker/matching/match_selection.h"
#include "plucker/base/math_constants.h"

#include <algorithm>
#include <cmath>

namespace plucker {
namespace matching {

namespace {

// True when candidate x ranks before y.
bool RanksBefore(const LineCandidate& x, int ix, const LineCandidate& y, int iy, const LineMatchingOptions& options) {
  const double rx = MatchStrength(x, options), ry = MatchStrength(y, options);
  if (rx != ry) return rx > ry;
  if (x.overlap != y.overlap) return x.overlap > y.overlap;
  if (x.descriptor_distance != y.descriptor_distance) return x.descriptor_distance < y.descriptor_distance;
  return ix < iy;
}

struct SideResult {
  int winner = -1;  // candidate index
  bool unique = true;
};

// For one segment's candidates (`list`, indices into candidates), the winner and whether it is unique.
// `other_segment(c)` is the candidate's segment on the other side, `other_view` its view.
template <typename OtherSegment>
SideResult RankSide(const std::vector<int>& list, const std::vector<LineCandidate>& candidates,
                    const MatchingView& other_view, OtherSegment other_segment, const LineMatchingOptions& options) {
  SideResult result;
  for (int c : list) {
    if (result.winner < 0 || RanksBefore(candidates[c], c, candidates[result.winner], result.winner, options))
      result.winner = c;
  }
  if (result.winner < 0 || options.uniqueness_margin <= 0.0) return result;
  const MatchingSegment& winner_segment = other_view.segments[other_segment(candidates[result.winner])];
  const double limit = (1.0 - options.uniqueness_margin) * MatchStrength(candidates[result.winner], options);
  for (int c : list) {
    if (c == result.winner) continue;
    const MatchingSegment& s = other_view.segments[other_segment(candidates[c])];
    if (SegmentsCollinear(s, winner_segment, options.collinear_angle_deg, options.collinear_distance_px)) continue;
    if (MatchStrength(candidates[c], options) > limit) {
      result.unique = false;
      break;
    }
  }
  return result;
}

}  // namespace

void SelectionStats::Add(const SelectionStats& other) {
  rejected_support += other.rejected_support;
  rejected_descriptor += other.rejected_descriptor;
  rejected_not_mutual += other.rejected_not_mutual;
  rejected_margin += other.rejected_margin;
  accepted += other.accepted;
}

double MatchStrength(const LineCandidate& c, const LineMatchingOptions& options) {
  double strength = options.use_third_view ? c.score : 1.0;
  if (options.weight_by_overlap || !options.use_third_view) strength *= c.overlap;
  if (options.descriptor_scale > 0.0 && c.descriptor_distance >= 0)
    strength *= std::exp(-c.descriptor_distance / options.descriptor_scale);
  return strength;
}

bool SegmentsCollinear(const MatchingSegment& s, const MatchingSegment& t, double angle_deg, double distance_px) {
  if (std::abs(s.direction.dot(t.direction)) < std::cos(angle_deg * kDegToRad)) return false;
  for (const Eigen::Vector2d* x : {&t.x1, &t.x2}) {
    if (std::abs(s.line.dot(x->homogeneous())) > distance_px) return false;
  }
  for (const Eigen::Vector2d* x : {&s.x1, &s.x2}) {
    if (std::abs(t.line.dot(x->homogeneous())) > distance_px) return false;
  }
  return true;
}

std::vector<int> SelectMatches(const MatchingView& v, const MatchingView& w,
                               const std::vector<LineCandidate>& candidates, const LineMatchingOptions& options,
                               SelectionStats* stats) {
  SelectionStats local;
  std::vector<std::vector<int>> by_a(v.segments.size()), by_b(w.segments.size());
  for (size_t c = 0; c < candidates.size(); ++c) {
    const LineCandidate& candidate = candidates[c];
    if (candidate.support_views < options.min_support_views) {
      ++local.rejected_support;
      continue;
    }
    if (options.max_descriptor_distance >= 0 && candidate.descriptor_distance > options.max_descriptor_distance) {
      ++local.rejected_descriptor;
      continue;
    }
    by_a[candidate.a].push_back(static_cast<int>(c));
    by_b[candidate.b].push_back(static_cast<int>(c));
  }
  auto a_of = [](const LineCandidate& c) { return c.a; };
  auto b_of = [](const LineCandidate& c) { return c.b; };
  std::vector<SideResult> best_a(v.segments.size()), best_b(w.segments.size());
  for (size_t a = 0; a < by_a.size(); ++a) best_a[a] = RankSide(by_a[a], candidates, w, b_of, options);
  for (size_t b = 0; b < by_b.size(); ++b) best_b[b] = RankSide(by_b[b], candidates, v, a_of, options);

  std::vector<int> accepted;
  for (size_t a = 0; a < by_a.size(); ++a) {
    for (int c : by_a[a]) {
      const LineCandidate& candidate = candidates[c];
      const SideResult& side_a = best_a[candidate.a];
      const SideResult& side_b = best_b[candidate.b];
      // First for a, or collinear with a's first in w; and first for b, or collinear with b's first in v.
      const bool first_for_a =
          side_a.winner == c || SegmentsCollinear(w.segments[candidate.b], w.segments[candidates[side_a.winner].b],
                                                  options.collinear_angle_deg, options.collinear_distance_px);
      const bool first_for_b =
          side_b.winner == c || SegmentsCollinear(v.segments[candidate.a], v.segments[candidates[side_b.winner].a],
                                                  options.collinear_angle_deg, options.collinear_distance_px);
      if (options.mutual_best && (!first_for_a || !first_for_b)) {
        ++local.rejected_not_mutual;
        continue;
      }
      if (!options.mutual_best && side_a.winner != c) {
        // Without the mutual rule, each segment still takes only its own best.
        ++local.rejected_not_mutual;
        continue;
      }
      if (!side_a.unique || !side_b.unique) {
        ++local.rejected_margin;
        continue;
      }
      accepted.push_back(c);
      ++local.accepted;
    }
  }
  std::sort(accepted.begin(), accepted.end());
  stats->Add(local);
  return accepted;
}

}  // namespace matching
}  // namespace plucker
