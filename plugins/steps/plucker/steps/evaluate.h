#pragma once

// Step: an estimated model against a reference (`plucker evaluate`, plucker.evaluate in Python, the last
// step of Run):
//
//   1. check   both models for computation (evaluation::CheckEvaluationInputs): values that would make
//              a metric NaN or Inf (a focal length of 0, a point at 1e300) are refused
//   2. match   LineMatching::kAuto resolved: by LINE3D_ID when the maps share ids (LineIdsShared), else
//              by geometry; a geometric match needs 3D lines on both sides
//   3. compare evaluation::EvaluateModel (lines, points, cameras, reprojection)
//
// The models are read by the caller; nothing is printed or written (EvaluationJson makes the file).

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/model_evaluation.h"

namespace plucker {
namespace steps {

struct EvaluateReport {
  // Which input was refused, for a caller that names its inputs (a directory, a Python argument). The
  // Status then says why: for a refused input it starts with "reference: " or "estimate: " (step 1) or
  // reads "the reference has no 3D lines ..." (step 2).
  enum class Refused { kNothing, kReference, kEstimate, kComparison };
  Refused refused = Refused::kNothing;
  evaluation::ModelEvaluation evaluation;  // evaluation.line_matching: what kAuto resolved to
};

Status Evaluate(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                const evaluation::EvaluationOptions& options, EvaluateReport* report);

}  // namespace steps
}  // namespace plucker
