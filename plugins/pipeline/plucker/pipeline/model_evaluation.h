#pragma once

#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace pipeline {

// Compares an estimated model with a reference: lines matched by LINE3D_ID, points by POINT3D_ID.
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
// least 3 with distinct centres). With exact, shared poses this is the identity to rounding.

struct LineComparison {
  colmap::line3D_t id = 0;
  double d_qr = 0.0;
  double d_orth = 0.0;
  double d_euclid = 0.0;
  double angle_deg = 0.0;  // between the infinite lines' directions
  double distance = 0.0;   // between the infinite lines
  double endpoint_distance = 0.0;  // mean over the two endpoints, best pairing
};

struct PointComparison {
  colmap::point3D_t id = 0;
  double error = 0.0;  // |X_est − X_ref|
};

struct Summary {
  int count = 0;
  double rms = 0.0;
  double median = 0.0;
};

struct ModelEvaluation {
  EvaluationFrame frame = EvaluationFrame::kWorld;
  bool aligned = false;                // the estimate was aligned to the reference (see above)
  double alignment_rms_center = 0.0;   // RMS camera-centre distance after alignment (reference units)
  std::vector<LineComparison> lines;
  std::vector<PointComparison> points;
  int reference_lines = 0;   // lines in the reference (matched or not)
  int reference_points = 0;
  Summary qr, orth, euclid, angle_deg, distance, endpoint, point_error;
  // Reprojection RMS of the estimate against its own observations, pixels (pinhole image for lines).
  Summary points_reprojection_px;
  Summary lines_reprojection_px;
};

ModelEvaluation EvaluateModel(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                              EvaluationFrame frame, bool align = true);

// RMS and median of a set of values (count 0 when empty).
Summary Summarize(std::vector<double> values);

// Reprojection residuals of a model against its own observations: one value per observation (points:
// pixel distance; lines: perpendicular distance of each segment endpoint, pinhole image).
std::vector<double> PointReprojectionErrors(const colmap::Reconstruction& model);
std::vector<double> LineReprojectionErrors(const colmap::Reconstruction& model);

}  // namespace pipeline
}  // namespace plucker
