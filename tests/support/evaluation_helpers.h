#pragma once

// Shorthands of the evaluation tests: a map line from two endpoints, and a model evaluation that must
// succeed under a given line matching.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/map_line.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/geometry/plucker_line.h"

namespace plucker::testing {

inline evaluation::MapLine MapSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  return {PluckerLine::FromPoints(p1, p2).Normalized(), p1, p2};
}

inline evaluation::ModelEvaluation EvaluateWithMatching(const colmap::Reconstruction& reference,
                                                        const colmap::Reconstruction& estimate,
                                                        evaluation::LineMatching matching) {
  evaluation::EvaluationOptions options;
  options.matching = matching;
  evaluation::ModelEvaluation evaluation;
  std::string error;
  EXPECT_TRUE(evaluation::EvaluateModel(reference, estimate, options, &evaluation, &error)) << error;
  return evaluation;
}

}  // namespace plucker::testing
