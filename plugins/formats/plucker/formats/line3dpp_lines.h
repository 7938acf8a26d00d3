#pragma once

// Line3D++'s text output (Line3D::save3DLinesAsTXT, "Line3D++__<parameters>.txt"), one 3D line per
// text line:
//   N  P1X P1Y P1Z P2X P2Y P2Z (× N)  M  CAM_ID SEG_ID X1 Y1 X2 Y2 (× M)
// N collinear 3D segments of one line (Line3D++ splits a line where its support has gaps), then the
// M 2D segments that support it: Line3D++'s view id, the segment's index in that view, and its
// endpoints in that view's pixels. Read as one plucker segment per 3D segment (ids 1, 2, ... in file
// order, track length M for each). The 2D supports are not kept: their view ids and pixel coordinates
// are Line3D++'s (its undistorted, possibly downscaled images), not a COLMAP model's.
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/line_map.h"

namespace plucker {
namespace formats {

Status ReadLine3DppText(const std::string& path, LineMapFile* map);

}  // namespace formats
}  // namespace plucker
