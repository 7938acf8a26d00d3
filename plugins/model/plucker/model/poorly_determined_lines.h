#pragma once

// The lines of a model that their views leave poorly determined (plucker/triangulation/
// line_conditioning.h: the standard deviation of a line's least determined direction, per pixel of noise,
// relative to its depth). Measured at the model's current cameras, with each track's segment endpoints
// in the pinhole image (model_views.h) and the line's extent along its Plücker line (the stored p1, p2
// projected onto it; where they coincide, the extent its observations give, FitLineToTrack).
//
// What the numbers mean: at 0.01 a pixel of noise moves the line's worst-determined endpoint (or its
// depth) by 1 % of its distance from the cameras. On Strecha's castle-P30 and Herz-Jesus-P25, the lines
// above 0.01 were 130 of 1,730 and 287 of 3,190; above 0.05, 21 and 34 (docs/ceres.md).

#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/model_views.h"
#include "plucker/triangulation/line_conditioning.h"

namespace plucker {
namespace model {

// One line's conditioning at the model's cameras; relative_sigma is +∞ when its track references
// something the model does not hold.
LineConditioning ModelLineConditioning(const colmap::Reconstruction& model, const ImageProjections& projections,
                                       const colmap::Line3D& line);

// The ids (ascending) of the lines seen in at least two usable views whose relative_sigma exceeds
// `max_relative_sigma` (lines with fewer, or whose track is broken, are left to the adjuster, which
// reports them); none when `max_relative_sigma` is ≤ 0 or not finite.
std::vector<colmap::line3D_t> FindPoorlyDeterminedLines(const colmap::Reconstruction& model, double max_relative_sigma);

}  // namespace model
}  // namespace plucker
