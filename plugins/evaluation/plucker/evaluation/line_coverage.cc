#include "plucker/evaluation/line_coverage.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "plucker/evaluation/segment_index.h"
#include "plucker/geometry/segment_geometry.h"

namespace plucker {
namespace evaluation {

namespace {

std::vector<SegmentIndex::Segment> Segments(const std::vector<MapLine>& lines) {
  std::vector<SegmentIndex::Segment> segments;
  segments.reserve(lines.size());
  for (const MapLine& l : lines) segments.push_back({l.p1, l.p2});
  return segments;
}

// Total length of the union of intervals (sorted in place).
double UnionLength(std::vector<std::pair<double, double>>* intervals) {
  std::sort(intervals->begin(), intervals->end());
  double total = 0.0, lo = 0.0, hi = -1.0;
  for (const auto& [a, b] : *intervals) {
    if (a > hi) {
      if (hi > lo) total += hi - lo;
      lo = a;
      hi = b;
    } else {
      hi = std::max(hi, b);
    }
  }
  if (hi > lo) total += hi - lo;
  return total;
}

void CoveredLengthsWithIndex(const std::vector<MapLine>& lines, const std::vector<MapLine>& by,
                             const SegmentIndex& index, double tau, std::vector<double>* covered,
                             std::vector<char>* touched) {
  covered->assign(lines.size(), 0.0);
  touched->assign(lines.size(), 0);
  std::vector<std::pair<double, double>> intervals;
  SegmentIndex::Query query(index);
  for (size_t i = 0; i < lines.size(); ++i) {
    const MapLine& a = lines[i];
    intervals.clear();
    for (int j : query.Candidates(a.p1, a.p2, tau)) {
      double t0, t1;
      if (ParametersWithin(a.p1, a.p2, by[j].p1, by[j].p2, tau, &t0, &t1)) intervals.emplace_back(t0, t1);
    }
    if (intervals.empty()) continue;
    (*touched)[i] = 1;
    (*covered)[i] = std::min(1.0, UnionLength(&intervals)) * (a.p2 - a.p1).norm();
  }
}

bool AllFinite(const std::vector<MapLine>& lines) {
  for (const MapLine& l : lines) {
    if (!l.p1.allFinite() || !l.p2.allFinite()) return false;
  }
  return true;
}

}  // namespace

void CoveredLengths(const std::vector<MapLine>& lines, const std::vector<MapLine>& by, double tau,
                    std::vector<double>* covered, std::vector<char>* touched) {
  std::vector<SegmentIndex::Segment> segments = Segments(by);
  const double cell = SegmentIndex::SuggestedCellSize(segments, tau);
  const SegmentIndex index(std::move(segments), cell);
  CoveredLengthsWithIndex(lines, by, index, tau, covered, touched);
}

bool ComputeLineCoverage(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                         const std::vector<double>& tau, LineCoverage* coverage, std::string* error) {
  if (tau.empty()) {
    *error = "coverage needs at least one distance τ";
    return false;
  }
  double tau_max = 0.0;
  for (double t : tau) {
    if (!(t > 0.0) || !std::isfinite(t)) {
      *error = "coverage distances τ must be positive and finite";
      return false;
    }
    tau_max = std::max(tau_max, t);
  }
  if (!AllFinite(reference) || !AllFinite(estimate)) {
    *error = "coverage: a segment has non-finite endpoints";
    return false;
  }
  LineCoverage result;
  result.tau = tau;
  for (const MapLine& l : reference) result.reference_length += (l.p2 - l.p1).norm();
  for (const MapLine& l : estimate) result.estimate_length += (l.p2 - l.p1).norm();
  // One index per side for all τ: a cell suited to the largest τ serves the smaller ones too.
  std::vector<SegmentIndex::Segment> reference_segments = Segments(reference), estimate_segments = Segments(estimate);
  const double reference_cell = SegmentIndex::SuggestedCellSize(reference_segments, tau_max);
  const double estimate_cell = SegmentIndex::SuggestedCellSize(estimate_segments, tau_max);
  const SegmentIndex reference_index(std::move(reference_segments), reference_cell);
  const SegmentIndex estimate_index(std::move(estimate_segments), estimate_cell);
  std::vector<double> covered;
  std::vector<char> touched;
  for (double t : tau) {
    CoveredLengthsWithIndex(reference, estimate, estimate_index, t, &covered, &touched);
    double recall = 0.0;
    for (double c : covered) recall += c;
    CoveredLengthsWithIndex(estimate, reference, reference_index, t, &covered, &touched);
    double precise = 0.0;
    int inliers = 0;
    for (size_t i = 0; i < covered.size(); ++i) {
      precise += covered[i];
      inliers += touched[i] ? 1 : 0;
    }
    result.recall.push_back(recall);
    result.recall_fraction.push_back(result.reference_length > 0.0 ? recall / result.reference_length : 0.0);
    result.precision.push_back(result.estimate_length > 0.0 ? precise / result.estimate_length : 0.0);
    result.inliers.push_back(inliers);
  }
  *coverage = std::move(result);
  return true;
}

}  // namespace evaluation
}  // namespace plucker
