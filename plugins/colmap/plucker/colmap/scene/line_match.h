#pragma once

#include <cstdint>
#include <vector>

#include "plucker/colmap/scene/image.h"
#include "plucker/colmap/scene/line_track.h"

namespace plucker {
namespace colmap {

// An accepted pairwise correspondence between two 2D segments of different images (a row of
// line_matches.txt, written by `plucker match-lines`): segment `segment_id1` of image `image_id1` and
// segment `segment_id2` of image `image_id2` are images of the same 3D line. image_id1 < image_id2.
//
//  score               the third-view support: Σ over the other views that see the pair's
//                      two-view 3D line of the best supporting segment's similarity (0…1 each)
//  support_views       how many of those views hold a supporting segment
//  overlap             the symmetric epipolar overlap ratio of the two segments (0…1)
//  plane_angle_deg     the smallest angle between a viewing ray of one segment's endpoints and the
//                      other segment's back-projected plane, in degrees (how well the pair triangulates)
//  descriptor_distance Hamming distance of the two LBD descriptors (0…256), −1 without descriptors
//  line3D_id           the track both segments ended up in, kInvalidLine3DId (−1 in the file) when the
//                      track builder refused the match or the track was dropped (too few views)
struct LineMatch {
  image_t image_id1 = 0;
  segment_t segment_id1 = 0;
  image_t image_id2 = 0;
  segment_t segment_id2 = 0;
  double score = 0.0;
  int support_views = 0;
  double overlap = 0.0;
  double plane_angle_deg = 0.0;
  int descriptor_distance = -1;
  line3D_t line3D_id = kInvalidLine3DId;

  bool operator==(const LineMatch& other) const {
    return image_id1 == other.image_id1 && segment_id1 == other.segment_id1 && image_id2 == other.image_id2 &&
           segment_id2 == other.segment_id2 && score == other.score && support_views == other.support_views &&
           overlap == other.overlap && plane_angle_deg == other.plane_angle_deg &&
           descriptor_distance == other.descriptor_distance && line3D_id == other.line3D_id;
  }
};

using LineMatches = std::vector<LineMatch>;

}  // namespace colmap
}  // namespace plucker
