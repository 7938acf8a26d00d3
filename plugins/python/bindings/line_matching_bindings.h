#pragma once

// What match_lines (bind_matching.cc) and map_lines (bind_mapping.cc) share.
#include "arrays.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/line_match.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker::python {

using DescriptorArray = nb::ndarray<const uint8_t, nb::c_contig, nb::device::cpu>;

// An (S, 32) uint8 array, one row per segment in segments2D order, as the descriptors of `model`'s
// segments; ValueError naming the expected shape otherwise.
colmap::LineDescriptors DescriptorsOf(const colmap::Reconstruction& model, const DescriptorArray& array);

// The inverse: `descriptors` (which must hold every segment of `model`) as an (S, 32) uint8 array in
// segments2D order.
ArrayOut<uint8_t> DescriptorArrayOf(const colmap::Reconstruction& model, const colmap::LineDescriptors& descriptors);

// The accepted pairwise matches as an (M, 10) float64 array, the columns of line_matches.txt.
ArrayOut<double> MatchesArray(const colmap::LineMatches& matches);
inline constexpr const char* kMatchesDoc =
    "(M, 10) float64: IMAGE_ID1, SEGMENT_ID1, IMAGE_ID2, SEGMENT_ID2, SCORE, SUPPORT_VIEWS, OVERLAP, "
    "PLANE_ANGLE_DEG, DESCRIPTOR_DISTANCE (-1: none), LINE3D_ID (-1: in no track) -- line_matches.txt's columns.";

}  // namespace plucker::python
