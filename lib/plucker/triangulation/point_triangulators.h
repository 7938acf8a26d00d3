#pragma once

#include <string>
#include <vector>

#include "plucker/base/registry.h"
#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// The point triangulation methods by name, for the command line (`--points NAME`) and the experiments:
//   trifocal        multiview optimal correction, banded O(M) solve (default; two-view at M = 2)
//   dlt             normalised homogeneous linear solution over all views
//   two-view        two-view optimal correction (exactly 2 views)
//   ml              Levenberg–Marquardt on the reprojection error over X from DLT (cross-check)
//   trifocal-dense  the paper's dense truncated-pseudoinverse version (O(M³) reference)
using PointTriangulator = PointTriangulation (*)(const std::vector<PointObservation>& views);

constexpr const char* kDefaultPointTriangulator = "trifocal";

// nullptr for an unknown name.
PointTriangulator FindPointTriangulator(const std::string& name);
// True for the methods that take exactly two views ("two-view"): callers with longer tracks choose the
// views (e.g. BestConditionedViewPair, point_two_view.h).
bool PointTriangulatorTakesExactlyTwoViews(PointTriangulator triangulate);
std::vector<std::string> PointTriangulatorNames();
// The registry behind FindPointTriangulator (Registry::Get names the known methods).
Registry<PointTriangulator>& PointTriangulators();

}  // namespace plucker
