#pragma once

// An independent computation of line coverage for the tests: each segment is sampled at the midpoints
// of cells of length ≤ `spacing`, and a sample counts when its distance to some segment of the other map
// (all pairs, no index) is at most τ. Its error against the exact covered length is at most half a cell
// per boundary of the covered set inside the segment (a cell is misjudged only if a boundary cuts it),
// so the bound below counts those boundaries from the pairwise intervals.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "plucker/evaluation/map_line.h"
#include "plucker/geometry/segment_geometry.h"

namespace plucker::testing {

struct SampledCoverage {
  double covered = 0.0;  // total sampled covered length
  double bound = 0.0;    // bound on |sampled − exact|
  int touched = 0;       // segments with a sample or an interval within τ
};

inline SampledCoverage SampleCoverage(const std::vector<evaluation::MapLine>& lines,
                                      const std::vector<evaluation::MapLine>& by, double tau, double spacing) {
  SampledCoverage result;
  for (const evaluation::MapLine& a : lines) {
    const double length = (a.p2 - a.p1).norm();
    const int cells = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    const double cell = length / cells;
    int inside = 0;
    for (int k = 0; k < cells; ++k) {
      const Eigen::Vector3d x = a.p1 + (a.p2 - a.p1) * ((k + 0.5) / cells);
      for (const evaluation::MapLine& b : by) {
        if (PointSegmentDistance(x, b.p1, b.p2) <= tau) {
          ++inside;
          break;
        }
      }
    }
    result.covered += inside * cell;
    // Boundaries of the union of the pairwise intervals inside (0, 1).
    std::vector<std::pair<double, double>> intervals;
    for (const evaluation::MapLine& b : by) {
      double t0, t1;
      if (ParametersWithin(a.p1, a.p2, b.p1, b.p2, tau, &t0, &t1)) intervals.emplace_back(t0, t1);
    }
    if (!intervals.empty() || inside > 0) ++result.touched;
    std::sort(intervals.begin(), intervals.end());
    int boundaries = 0;
    double hi = -1.0;
    for (const auto& [t0, t1] : intervals) {
      if (t0 > hi) {
        if (hi > 0.0 && hi < 1.0) ++boundaries;
        if (t0 > 0.0) ++boundaries;
        hi = t1;
      } else {
        hi = std::max(hi, t1);
      }
    }
    if (hi > 0.0 && hi < 1.0) ++boundaries;
    result.bound += 0.5 * cell * boundaries;
  }
  return result;
}

}  // namespace plucker::testing
