#pragma once

#include <string>
#include <vector>

#include "plucker/evaluation/map_line.h"

namespace plucker {
namespace evaluation {

// Coverage of one line map by another, as the line-mapping literature reports it (LIMAP's R_τ / P_τ):
// for a distance τ,
//   recall    R_τ = total length of the reference segments' parts that lie within τ of some estimated
//                   segment (in the lines' units; recall_fraction divides by the total reference length),
//   precision P_τ = the share of the estimated segments' length that lies within τ of some reference
//                   segment,
//   inliers   N_τ = the number of estimated segments with any point within τ of a reference segment.
// "Within τ of a segment" is the Euclidean distance to the segment (not to its infinite line).
//
// Not sampled: the part of a segment a within τ of a segment b is one interval of a's parameter
// (segment_geometry.h, exact up to rounding), a segment's covered part is the union of those intervals
// over the segments that the spatial index puts near it, and its length is summed exactly. (The tests
// check this against dense sampling, whose error is at most one sample spacing per interval end.)
// Zero-length segments have no length: they count for N_τ, not for R_τ or P_τ.
struct LineCoverage {
  std::vector<double> tau;
  std::vector<double> recall;           // R_τ, lengths
  std::vector<double> recall_fraction;  // R_τ / total reference length
  std::vector<double> precision;        // P_τ in [0, 1]
  std::vector<int> inliers;             // N_τ
  double reference_length = 0.0;
  double estimate_length = 0.0;
};

// The covered length of every line of `lines` by `by` at distance τ, and whether any of its points is
// within τ. `covered[i]` ≤ length of line i.
void CoveredLengths(const std::vector<MapLine>& lines, const std::vector<MapLine>& by, double tau,
                    std::vector<double>* covered, std::vector<char>* touched);

// False (and a message) for an empty or non-positive/non-finite τ, or non-finite coordinates.
bool ComputeLineCoverage(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                         const std::vector<double>& tau, LineCoverage* coverage, std::string* error);

}  // namespace evaluation
}  // namespace plucker
