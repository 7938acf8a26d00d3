#pragma once

// plucker's line files, written beside a COLMAP model (text only, same conventions as COLMAP's text
// files: '#' comments, whitespace-separated fields, 17 significant digits, NaN/Inf rejected).
//
// lines2D.txt, one row per 2D segment:
//   IMAGE_ID SEGMENT_ID X1 Y1 X2 Y2 LINE3D_ID
// Endpoints in pixels with COLMAP's origin (upper-left image corner, first pixel centre (0.5, 0.5));
// SEGMENT_ID unique within its image; LINE3D_ID = -1 for a segment in no track.
//
// lines3D.txt, one row per 3D line (world frame):
//   LINE3D_ID MX MY MZ DX DY DZ P1X P1Y P1Z P2X P2Y P2Z ERROR TRACK[] as (IMAGE_ID SEGMENT_ID)
// (M; D) are unit-norm Plücker coordinates, moment then direction (plucker/geometry/plucker_line.h);
// P1, P2 the 3D segment endpoints; ERROR the mean endpoint-to-line reprojection distance in pixels.
// A line's track is the set of segments whose LINE3D_ID is its id, and TRACK[] must list exactly those.
//
// Read lines2D (needs the images) before lines3D (needs the segments). Errors name the file and line.

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

Status ReadLines2DText(const std::string& path, Reconstruction* reconstruction);
// Also checks that every segment with a LINE3D_ID is in that line's track.
Status ReadLines3DText(const std::string& path, Reconstruction* reconstruction);

std::string Lines2DText(const Reconstruction& reconstruction);
std::string Lines3DText(const Reconstruction& reconstruction);

// How far |(M; D)| may be from 1 and M·D from 0 in a file. plucker writes them exact to ~1e-16; the
// slack admits files from tools that print ~7 significant digits. Values are kept as read (no
// re-normalisation), so files round-trip bit-exactly.
constexpr double kPluckerTolerance = 1e-6;

}  // namespace colmap
}  // namespace plucker
