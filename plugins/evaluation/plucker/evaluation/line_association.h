#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/evaluation/map_line.h"

namespace plucker {
namespace evaluation {

// One-to-one association of estimated 3D lines with reference 3D lines that share no ids.
//
// A pair (reference r, estimate e) is allowed when
//  - the angle between their directions is at most `max_angle_deg`;
//  - e's segment, projected orthogonally onto r's line, overlaps r's segment by a positive length;
//  - the part of e whose projection falls inside r's segment lies within `max_distance` of r's line
//    (checked at the two ends of that part: the perpendicular distance is convex along a segment).
// Among the allowed pairs the association is a least-cost maximum matching (min_cost_assignment.h):
// as many pairs as possible, then the least total cost, with cost = d_QR of the two infinite lines
// (Wu et al., line_metrics.h) computed after X ↦ cost_scale·X + cost_shift. d_QR depends on the
// world frame; the evaluation passes the similarity that puts the reference scene's centroid at the
// origin at RMS distance 1, which makes the association independent of where the world origin and unit
// were put. Candidates come from a spatial index (segment_index.h), never from all pairs: every allowed
// pair has a point of e within max_distance of r's segment, which is the index's query.
struct LineAssociationOptions {
  double max_angle_deg = 15.0;
  double max_distance = 0.0;  // in the lines' units; must be > 0
  double cost_scale = 1.0;
  Eigen::Vector3d cost_shift = Eigen::Vector3d::Zero();
};

struct LinePair {
  int reference = -1;  // index into the reference lines
  int estimate = -1;   // index into the estimated lines
  double cost = 0.0;   // d_QR in the cost frame
  double angle_deg = 0.0;
  double distance = 0.0;  // the gate's distance (above), in the lines' units
  double overlap = 0.0;   // the overlap's length over the reference segment's length, in (0, 1]
};

struct LineAssociation {
  std::vector<LinePair> pairs;                               // ascending reference index
  std::vector<int> unmatched_reference, unmatched_estimate;  // ascending
  size_t allowed_pairs = 0;                                  // pairs that passed the gate (edges of the assignment)
};

// The gate above for one pair; fills angle_deg, distance and overlap (not cost) when it passes.
bool AllowedLinePair(const MapLine& reference, const MapLine& estimate, const LineAssociationOptions& options,
                     LinePair* pair);

// False (and a message naming the option or the line by side and index) for a non-positive or
// non-finite max_distance, an angle outside (0, 90], or a line with non-finite coordinates.
bool AssociateLines(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                    const LineAssociationOptions& options, LineAssociation* association, std::string* error);

}  // namespace evaluation
}  // namespace plucker
