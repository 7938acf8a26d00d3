#pragma once

// Track members that do not look like the rest of their track (issue 20): the appearance test that a
// line map applies after its lines' refinement (steps/line_map.h, step 4).
//
// A track's members are compared by their LBD descriptors (colmap/scene/line_descriptor.h: 256 bits,
// Hamming distance). Each member's distance is to its nearest fellow member in another image — the
// nearest, not the median, because the images of one edge from views far apart look less alike, and a
// true member's nearest fellow is usually the next view's. A member whose distance exceeds the median
// of its track's by more than a margin is unlike the rest: on VGG's house these are mostly the other
// edge of a window frame or a plate, 3–5 px from the track's edge in narrow-baseline views, which the
// geometry cannot tell apart but whose surroundings in the image differ (docs/line_matching.md).
//
// Appearance alone is not enough to drop a member: the edge of a long line seen from views far apart
// (the house's ridge) changes its surroundings too. A member unlike the rest leaves only when the
// geometry does not vouch for it either: its leave-one-out residual — how far its endpoints lie from the
// line the track's other images fix — is above the median of its track's members'.
#include <utility>
#include <vector>

#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace model {

using SegmentKey = std::pair<colmap::image_t, colmap::segment_t>;

// The Hamming distance from `member`'s descriptor to the nearest descriptor of the other members of
// `track` in other images; -1 when `member` has no descriptor or no such member has one.
int NearestOtherImageDistance(const colmap::LineDescriptors& descriptors, const std::vector<SegmentKey>& track,
                              const SegmentKey& member);

// `member`'s segment residual (residual_scale.h: the larger distance of its endpoints, pinhole image)
// against the line that LINa triangulates from the members of `track` in the other images; NaN when those
// do not fix a line (fewer than two images, degenerate planes) or `member` is not in the model.
double LeaveOneOutResidual(const colmap::Reconstruction& model, const ImageProjections& projections,
                           const std::vector<SegmentKey>& track, const SegmentKey& member);

struct UnlikeSegmentsReport {
  int segments_dropped = 0;   // members unlike the rest of their track: LINE3D_ID −1
  int tracks_left_whole = 0;  // tracks with such members that would have kept fewer than min_views images
  int segments_spared = 0;    // members as unlike, kept because their track's geometry vouches for them
};

// For every track (the segments sharing a LINE3D_ID; lines3D is not read) with at least three members
// that have descriptors: the members whose NearestOtherImageDistance exceeds the track's median of them
// (UpperMedian) by more than `margin_bits` and whose LeaveOneOutResidual is above the UpperMedian of the
// track's (or unknown) leave it (LINE3D_ID −1), unless that would leave the track in
// fewer than `min_views` images — then the track is left whole, since a line of the map is worth more than
// its doubtful member (the earlier geometric drop, model_line_outliers.h, judges short tracks). Segments
// without a descriptor are never dropped. `margin_bits` ≤ 0: nothing is dropped.
UnlikeSegmentsReport DropUnlikeSegments(const colmap::LineDescriptors& descriptors, int margin_bits, int min_views,
                                        colmap::Reconstruction* model);

}  // namespace model
}  // namespace plucker
