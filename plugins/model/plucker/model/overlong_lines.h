#pragma once

// Lines longer than the scene is wide, taken out of a line map. A 3D segment's extent comes from the
// rays of its segments' endpoints (model_views.h, FitLineToTrack); in a view that sees the line nearly
// end-on those rays run almost along it, so a fraction of a pixel moves the extent by metres. On
// Strecha's scenes map-lines kept 13 and 34 such lines (about 1 %), up to 37× and 9× the scene's
// diagonal, at ordinary reprojection errors. In a joint adjustment they are
// poorly conditioned blocks that stall Levenberg–Marquardt: on Herz-Jesus-P25 the principal point moved
// 0.3 px with them and 10.4 px (as without lines) once the 34 longer than half the scene were gone
// (docs/ceres.md). Length alone does not tell a bogus line from a long real one, though: on VGG's house
// the same rule drops two lines seen in 11 views each. So the rule is opt-in (map-lines
// --max-line-length). The rule from each line's conditioning (poorly_determined_lines.h) is what refine
// and run apply by default: it keeps such lines out of the cameras' solve instead of out of the map.
//
// The scene's diagonal is that of the box holding the middle 98 % of the 3D points along each axis
// (at least 10 points; else the camera centres'; 0 when neither spans anything, and then nothing is
// dropped).

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace model {

struct OverlongLinesReport {
  double scene_diagonal = 0.0;
  double limit = 0.0;  // max_fraction × scene_diagonal
  int lines_dropped = 0;
  int segments_freed = 0;
};

double SceneDiagonal(const colmap::Reconstruction& model);

// Drops every 3D line whose segment (p1, p2) is longer than `max_fraction` × SceneDiagonal; its
// segments get LINE3D_ID −1. `max_fraction` ≤ 0 drops nothing.
OverlongLinesReport DropOverlongLines(double max_fraction, colmap::Reconstruction* model);

}  // namespace model
}  // namespace plucker
