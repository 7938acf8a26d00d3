#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_comparison.h"
#include "plucker/evaluation/line_coverage.h"

namespace plucker {
namespace evaluation {

// Evaluation of an estimated line map against a reference that shares no LINE3D_IDs with it: lines are
// paired by geometry (line_association.h), each pair is measured as an id-matched pair would be
// (line_comparison.h), and the coverage of each map by the other is reported (line_coverage.h).
//
// Everything is computed in the evaluation frame X' = scale·X + shift (model_evaluation.h: the world
// frame, or the reference-normalised one) on the estimate as aligned to the reference. The scene scale
// S (the unit of the defaults) is the RMS distance of the reference camera centres from their centroid
// in that frame, or, when the reference has fewer than two distinct camera centres, the RMS distance of
// its segment endpoints from their centroid. The association cost d_QR is computed in the scene frame
// (that centroid at the origin, S = 1), so that the pairing does not depend on the world frame.
//
// Defaults: max_angle_deg 15°, max_distance 0.2·S, τ = S × {0.001, 0.005, 0.01}. The gates are loose
// on purpose: the assignment, not the gate, picks the pair. On VGG's house and corridor, plucker's lines
// and VGG's reference lines for the same track differ by up to 11.1° and, over their overlap, by up to
// 0.13 (house, S = 2.6) and 0.40 (corridor, S = 2.8) scene units.
struct GeometricMatchOptions {
  double max_angle_deg = 15.0;
  double max_distance = 0.0;  // ≤ 0: kDefaultMaxDistanceFraction · S
  std::vector<double> tau;    // empty: S × kDefaultTauFractions
};
constexpr double kDefaultMaxDistanceFraction = 0.2;
constexpr double kDefaultTauFractions[] = {0.001, 0.005, 0.01};

struct LinePairComparison {
  colmap::line3D_t reference_id = 0;
  colmap::line3D_t estimate_id = 0;
  LineComparison metrics;      // metrics.id is the reference id
  double gate_distance = 0.0;  // the association's distance (line_association.h), evaluation frame
  double overlap = 0.0;        // share of the reference segment that the estimate's projection covers
};

struct GeometricLineEvaluation {
  double scene_scale = 0.0;  // S, evaluation frame units
  bool scale_from_cameras = false;
  double max_angle_deg = 0.0;
  double max_distance = 0.0;
  size_t allowed_pairs = 0;                                               // pairs that passed the gate
  std::vector<LinePairComparison> pairs;                                  // ascending reference id
  std::vector<colmap::line3D_t> unmatched_reference, unmatched_estimate;  // ascending
  Summary qr, orth, euclid, angle_deg, distance, endpoint;
  LineCoverage coverage;
};

// `estimate` is already aligned to the reference (its structure; poses are not used). False with a
// message when either map has no 3D lines, an option is invalid, or a line is not finite (named by id).
bool EvaluateLinesGeometrically(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                                double scale, const Eigen::Vector3d& shift, const GeometricMatchOptions& options,
                                GeometricLineEvaluation* evaluation, std::string* error);

// True when the two maps' LINE3D_IDs name the same lines, so that pairing by id is meaningful: they have
// ids in common, and each common id whose line has a track on both sides names the same observations
// there (the tracks share an (IMAGE_ID, SEGMENT_ID)), with at least one such id. Maps without tracks
// (imported from other tools) never qualify.
bool LineIdsShared(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate);

}  // namespace evaluation
}  // namespace plucker
