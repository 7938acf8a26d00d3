#pragma once

#include <string>

#include "plucker/geometry/plucker_line.h"

namespace plucker {

// Outcome of triangulating one track. Never a silent NaN: anything but kOk carries a message that names
// the offending view (by its index in the input) or the reason.
enum class TriangulationStatus {
  kOk,          // `line` is valid.
  kDegenerate,  // the input does not determine a line (coincident centres, a view that saw a point, ...).
  kFailed,      // the input is invalid (too few views, NaN/Inf) or the solver did not converge.
};

const char* ToString(TriangulationStatus status);

struct LineTriangulation {
  TriangulationStatus status = TriangulationStatus::kFailed;
  std::string message;
  // World-frame line, unit norm. Valid only when status == kOk.
  PluckerLine line;
  // LᵀAL in the track's normalised frame (see algebraic_line_problem.h), where L is the normalised-frame
  // line at unit norm. Comparable between methods on the same track.
  double algebraic_cost = 0.0;
  // mᵀd/|L|² of the normalised-frame solution.
  double klein_residual = 0.0;
  // OPTa only: primal cost minus a certified lower bound on the optimum (line_opta.h: λ_min(A − α*K), or
  // the bound a Cholesky test proves), relative to trace(A). ≥ 0 by weak duality.
  double duality_gap = 0.0;
  int iterations = 0;
  // Set (with status kOk) when the method's own solution was not used and says why, e.g. when the
  // algebraic optimum was the camera path itself (collinear camera centres, line_centre_guard.h).
  std::string note;

  bool ok() const { return status == TriangulationStatus::kOk; }
};

}  // namespace plucker
