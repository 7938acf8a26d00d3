#pragma once

// The triangulation methods, shared by `triangulate` and `run`: --lines METHOD (the line registry with
// the Ceres plugin's `ml`) and --points METHOD (the point registry, or `none` to keep the input points).
#include "plucker/triangulation/algebraic_line_problem.h"

namespace CLI {
class App;
}

namespace plucker::cli {

struct TriangulateOptions;  // model_pipeline.h

void AddTriangulationOptions(CLI::App* app, TriangulateOptions* options);
// --min-line-plane-angle DEG: when a line track is degenerate (LineTriangulationOptions::min_plane_angle_deg).
// Part of AddTriangulationOptions; on its own for map-lines, whose line method is fixed.
void AddLineDegeneracyOption(CLI::App* app, LineTriangulationOptions* options);

}  // namespace plucker::cli
