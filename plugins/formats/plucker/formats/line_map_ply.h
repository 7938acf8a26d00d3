#pragma once

// PLY (Turk 1994) with an `edge` element, as MeshLab reads line sets:
//   element vertex V   property double x, y, z; property uchar red, green, blue
//   element edge E     property int vertex1, vertex2 (0-based vertex indices);
//                      property uint line3d_id, property uint track_length, property double error
// Written by plucker as ASCII: vertices 2k and 2k+1 are the endpoints of the k-th 3D segment (ascending
// LINE3D_ID), coloured orange; with points, the 3D points follow as vertices of their own colour. The
// edge carries the LINE3D_ID (ids above 2^32 − 1 do not fit a PLY uint and are refused), the track
// length and plucker's reprojection error (−1 when unknown).
//
// Read: ASCII and binary_little_endian, any element order, any extra elements or properties (skipped,
// lists too); `vertex` needs x, y, z and `edge` needs vertex1, vertex2; line3d_id, track_length and
// error are taken when present (ids 1, 2, ... otherwise). Vertices on no edge are returned as points.
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/line_map.h"

namespace plucker {
namespace formats {

// Fails (the message says why) on a segment id above 2^32 − 1.
Status LineMapPly(const LineMapFile& map, std::string* contents);
Status ReadLineMapPly(const std::string& path, LineMapFile* map);

}  // namespace formats
}  // namespace plucker
