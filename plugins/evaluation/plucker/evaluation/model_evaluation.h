#pragma once

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/camera_comparison.h"
#include "plucker/evaluation/geometric_line_evaluation.h"
#include "plucker/evaluation/line_comparison.h"
#include "plucker/evaluation/model_alignment.h"
#include "plucker/evaluation/surface_evaluation.h"
#include "plucker/geometry/reference_surface.h"

namespace plucker {
namespace evaluation {

// Compares an estimated model with a reference: lines matched by LINE3D_ID or by geometry (when the two
// maps share no ids, geometric_line_evaluation.h), points by POINT3D_ID where the ids name the same
// observations (model_correspondence.h).
//
// Frames: the line metrics are not invariant to the world frame. kWorld computes them in the world
// frame as given (as the paper's Table 4 is); kNormalized first applies to both models the similarity
// that moves the centroid of the *reference* camera centres to the origin with mean distance 1, so that
// two reconstructions of the same scene compare alike wherever their origin was put. Distances (line
// distance, endpoint and point errors) are in the units of the chosen frame.
enum class EvaluationFrame { kWorld, kNormalized };

// Alignment: when the estimate's poses were refined, its world frame is only defined up to the gauge
// (a similarity), so by default the estimate's 3D structure is first mapped by the least-squares
// similarity (Umeyama) that takes its camera centres onto the reference's (images matched by id; at
// least 3 with distinct centres). With exact, shared poses this is the identity to rounding. Other
// choices (matched 3D points, none): model_alignment.h. All numbers are then in the reference's frame
// (kWorld) or its normalised version (kNormalized); the estimate's own frame is never used.

// How lines are paired. kAuto: by id when LineIdsShared (geometric_line_evaluation.h), else by geometry.
enum class LineMatching { kAuto, kIds, kGeometric };
// "auto", "ids", "geometric" (the --match values). False for anything else.
bool ParseLineMatching(const std::string& name, LineMatching* matching);
const char* LineMatchingName(LineMatching matching);

struct EvaluationOptions {
  EvaluationFrame frame = EvaluationFrame::kWorld;
  AlignmentMethod alignment = AlignmentMethod::kCameras;
  LineMatching matching = LineMatching::kIds;
  GeometricMatchOptions geometric;  // for kGeometric (and kAuto when it resolves to it)
  // Dense ground truth in the reference's world frame (issue 23): when set, the estimate's lines, aligned
  // as above, are also measured against it (surface_evaluation.h) into ModelEvaluation::surface. It is
  // always measured in the world frame (`frame` does not apply: τ is a length in the surface's units).
  // Not owned; must outlive the call.
  const ReferenceSurface* surface = nullptr;
  SurfaceEvaluationOptions surface_options;
};

struct PointComparison {
  colmap::point3D_t id = 0;
  double error = 0.0;  // |X_est − X_ref|
};

struct ModelEvaluation {
  EvaluationFrame frame = EvaluationFrame::kWorld;
  AlignmentMethod alignment = AlignmentMethod::kCameras;  // what was asked for
  bool aligned = false;                                   // the estimate was aligned to the reference (see above)
  std::string not_aligned;  // why an alignment asked for was not applied (Alignment::not_applied); "" otherwise
  double alignment_rms_center = 0.0;                // RMS camera-centre distance after alignment (reference units)
  int alignment_correspondences = 0;                // camera centres or points the alignment used
  double alignment_rms = 0.0;                       // their RMS distance after alignment (reference units)
  LineMatching line_matching = LineMatching::kIds;  // what was used (never kAuto)
  // kIds: `lines` and the line summaries. kGeometric: `geometric` (and `lines` empty).
  std::vector<LineComparison> lines;
  std::vector<PointComparison> points;
  int reference_lines = 0;  // lines in the reference (matched or not)
  int reference_points = 0;
  int unrelated_points = 0;  // common POINT3D_IDs naming different observations: not compared
  Summary qr, orth, euclid, angle_deg, distance, endpoint, point_error;
  // Reprojection RMS of the estimate against its own observations, pixels (pinhole image for lines).
  Summary points_reprojection_px;
  Summary lines_reprojection_px;
  GeometricLineEvaluation geometric;
  // The estimate's cameras against the reference's, images paired by NAME, after the same alignment
  // (the identity when none was applied); centre errors in the units of the frame (camera_comparison.h).
  CameraEvaluation cameras;
  int reference_images = 0;
  // Against EvaluationOptions::surface (surface.evaluated), after the same alignment.
  SurfaceEvaluation surface;
  // False for EvaluateAgainstSurfaceOnly: there was no reference model, only `surface` is filled.
  bool reference_model = true;
};

// False with a message when geometric matching cannot run (see EvaluateLinesGeometrically); by id
// it always succeeds. Both models must pass CheckEvaluationInputs (else values can be NaN or Inf: a
// focal length of 0, a point at 1e300); every value of the result is then finite.
bool EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                   const EvaluationOptions& options, ModelEvaluation* evaluation, std::string* error);
// The estimate against options.surface alone, without a reference model (`plucker evaluate
// --reference-points/--reference-mesh` without --reference): no alignment (the estimate is taken to be in
// the surface's frame, as LIMAP takes its maps), only `surface` filled, reference_model false. The
// estimate must pass colmap::CheckModelForComputation. False with a message as EvaluateAgainstSurface.
bool EvaluateAgainstSurfaceOnly(const colmap::Reconstruction& estimate, const EvaluationOptions& options,
                                ModelEvaluation* evaluation, std::string* error);
// Lines by id; alignment by cameras (align) or none.
ModelEvaluation EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                              EvaluationFrame frame, bool align = true);

// colmap::CheckModelForComputation on both models, the message prefixed by "reference: " or
// "estimate: ". Run it before EvaluateModel; refuse to evaluate otherwise.
Status CheckEvaluationInputs(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate);

// Reprojection residuals of a model against its own observations: one value per observation (points:
// pixel distance; lines: perpendicular distance of each segment endpoint, pinhole image).
std::vector<double> PointReprojectionErrors(const colmap::Reconstruction& model);
std::vector<double> LineReprojectionErrors(const colmap::Reconstruction& model);

}  // namespace evaluation
}  // namespace plucker
