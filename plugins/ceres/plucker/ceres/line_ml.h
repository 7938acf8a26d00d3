#pragma once

// ML line triangulation (method `ml`): the per-line 4-DOF refinement of the reprojection error, from
// the OPTa solution, cameras fixed.
//
// Cost: ½ Σ over views and measured points of the signed perpendicular pixel distance of the point to
// the line's image (GeneralCameraLineCost), for the general 3×4 cameras of plucker/triangulation. With
// Gaussian noise on the measured points this is the maximum-likelihood line.
// Frame: the track's normalised frame of the foundation issue (algebraic_line_problem.h: camera-centre
// centroid at the origin, mean distance 1), then translated so that the initial line is at distance 1
// from the origin (LineAnchor), which keeps the orthonormal update away from its rank drops at m = 0 and
// d = 0; in raw world coordinates a line far from the origin would be badly conditioned.
// Solver: a dedicated 4-parameter Levenberg–Marquardt on the orthonormal representation (the update of
// OrthonormalLineManifold, U ← U·exp([δ₁₋₃]ₓ), θ ← θ + δ₄) with analytic Jacobians, accumulating the 4×4
// normal equations view by view — no ceres::Problem per line. Its trust-region bookkeeping and stopping
// rules are Ceres' (initial radius 1e4, diagonal damping, function / gradient / parameter tolerances), and
// it reaches the same minimum as Ceres' DENSE_QR solve of the GeneralCameraLineCost problem (to < 1e-12
// relative in cost on the paper's scene, tests/ceres/line_ml_test.cc). It uses no Ceres at all (it could
// move to lib/; it stays here beside the functor it reproduces and the registry the CLI uses).
// Guarantee: the returned line's cost is never higher than the starting (OPTa) line's: Levenberg–
// Marquardt only accepts steps that decrease it, and the start is returned if anything goes wrong.
// Two views: the start is the intersection of the two back-projected planes (TriangulateTwoViews).
// Collinear camera centres: the start is OPTa's, which is kept clear of the camera path
// (line_centre_guard.h); the reprojection error of a line through a centre is unbounded, so the
// refinement cannot move towards one.

#include <optional>
#include <string>
#include <vector>

#include "plucker/triangulation/line_triangulators.h"

namespace plucker {

struct LineMlOptions {
  // The start's options (degenerate tracks; see algebraic_line_problem.h and line_centre_guard.h).
  LineTriangulationOptions triangulation;
  // When set, the refinement starts from this world line instead of OPTa's solution (e.g. a prior, or
  // the true line in an experiment); the track's checks still run and must pass.
  std::optional<PluckerLine> start;
  int max_iterations = 50;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
};

struct LineMlResult {
  // The refined line (world frame), with the algebraic cost of the normalised frame like every other
  // method, so that results are comparable. `iterations` counts Levenberg–Marquardt iterations.
  LineTriangulation triangulation;
  LineTriangulation start;    // the OPTa (or two-view) solution it started from
  double initial_cost = 0.0;  // ½ Σ r², pixels²
  double final_cost = 0.0;
  int num_residuals = 0;
};

LineMlResult RefineLineMl(const std::vector<LineObservation>& views, const LineMlOptions& options = {});

// The same signatures as LineTriangulator and ConfigurableLineTriangulator (line_triangulators.h).
LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views);
LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views, const LineTriangulationOptions& options);

// Adds this plugin's methods ("ml") to the core's registry (LineTriangulators(), line_triangulators.h),
// once; the lookups below call it, so that they see the core's methods and these.
void RegisterCeresLineTriangulators();
// nullptr for an unknown name.
LineTriangulator FindLineTriangulatorWithCeres(const std::string& name);
ConfigurableLineTriangulator FindConfigurableLineTriangulatorWithCeres(const std::string& name);
std::vector<std::string> LineTriangulatorNamesWithCeres();

}  // namespace plucker
