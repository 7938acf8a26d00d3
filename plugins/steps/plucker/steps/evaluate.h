#pragma once

// Step: an estimated model against a reference (`plucker evaluate`, plucker.evaluate in Python, the last
// step of Run):
//
//   1. check   both models for computation (evaluation::CheckEvaluationInputs): values that would make
//              a metric NaN or Inf (a focal length of 0, a point at 1e300) are refused
//   2. match   LineMatching::kAuto resolved: by LINE3D_ID when the maps share ids (LineIdsShared), else
//              by geometry; a geometric match needs 3D lines on both sides
//   3. compare evaluation::EvaluateModel (lines, points, cameras, reprojection; and, when
//              options.surface is set, the lines against that dense ground truth: surface_evaluation.h)
//
// EvaluateAgainstSurface is the same without a reference model: the estimate checked (step 1), then
// measured against options.surface as it is (evaluation::EvaluateAgainstSurfaceOnly). ReadReferenceSurface
// reads that surface from a file (a cloud or a mesh, formats/surface_file.h).
//
// The models are read by the caller; nothing is printed or written (EvaluationJson makes the file).
#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/geometry/reference_surface.h"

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

// Without a reference model: options.surface must be set; the estimate is not aligned (it is taken to be
// in the surface's frame, as LIMAP takes its maps). A refused estimate: Refused::kEstimate, the message
// starting with "estimate: "; a failed comparison (a bad τ): Refused::kComparison.
Status EvaluateAgainstSurface(const colmap::Reconstruction& estimate, const evaluation::EvaluationOptions& options,
                              EvaluateReport* report);

// How a surface file is taken: its vertices as a point cloud (any faces ignored, and noted), or its
// triangles as a mesh (it must have faces).
enum class SurfaceAs { kPoints, kMesh };

// Reads a point cloud or mesh (formats::ReadSurfaceFile: .ply or .obj), multiplies its coordinates by
// `scale` (> 0; e.g. LIMAP's metres per asset unit for Hypersim meshes, 0.0254) and checks them for
// computation (evaluation::CheckSurfaceForComputation). Fails with a message naming the file; `notes`
// gets what the reader skipped.
Status ReadReferenceSurface(const std::string& path, SurfaceAs as, double scale, ReferenceSurface* surface,
                            std::vector<std::string>* notes);

}  // namespace steps
}  // namespace plucker
