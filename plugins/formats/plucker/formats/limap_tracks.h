#pragma once

// LIMAP's line tracks file (`alltracks.txt`, written by limap/util/io.py save_txt_linetracks after
// line triangulation; only tracks seen in ≥ 4 images are kept there):
//   N                                    the number of tracks
//   then per track, five lines:
//   TRACK_ID N_LINES N_IMAGES            N_LINES 2D supports in N_IMAGES distinct images
//   SX SY SZ                             the 3D segment's start
//   EX EY EZ                             and end
//   IMAGE_ID ... (N_LINES)               LIMAP's image id of each support
//   LINE_ID ...  (N_LINES)               the support's index among that image's 2D segments
// Read as one segment per track, id = TRACK_ID, track length = N_LINES. The 2D supports are not kept:
// they name LIMAP's own image and segment numbering (the segment coordinates are in its
// all_2d_segs.npy), not a COLMAP model's. LIMAP's `.obj` export is read by line_map_obj.h.
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/line_map.h"

namespace plucker {
namespace formats {

Status ReadLimapTracks(const std::string& path, LineMapFile* map);

}  // namespace formats
}  // namespace plucker
