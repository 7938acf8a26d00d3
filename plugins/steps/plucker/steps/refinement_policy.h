#pragma once

// Policy of the pipeline (Run, run.h): whether a refinement would move anything, so that `plucker run`
// can skip one that would not (it cost ~40 % of a run) and say why.
//
// The rule: with poses and intrinsics constant the problem is block diagonal — every point and every
// line is its own small least-squares problem — so points and lines that are already at their own
// reprojection-error minimum stay there. The caller says whether they are (`points_at_optimum`,
// `lines_at_optimum`: fresh from `trifocal` / `ml`, which minimise the same errors to a tighter
// tolerance). Points count as optimal only under undistorted (pinhole-family) cameras: trifocal
// minimises the error in the pinhole image, the point residual is measured in the distorted one. Any
// robust loss or length weighting changes the minimum, so then refinement is not a no-op.

#include <string>

#include "plucker/ceres/bundle_adjustment_options.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace steps {

// Why a solve with `options` would leave `model` where it is, or "" if it might move something.
std::string NoOpRefinementReason(const BundleAdjustmentOptions& options, const colmap::Reconstruction& model,
                                 bool points_at_optimum, bool lines_at_optimum);

}  // namespace steps
}  // namespace plucker
