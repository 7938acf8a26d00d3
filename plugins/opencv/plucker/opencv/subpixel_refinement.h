#pragma once

// Sub-pixel refinement of a detected segment's line: moves the segment onto the steepest part of the
// edge it lies on. EDLines and FLD fit lines to chains of whole edge pixels, so an edge parallel to an
// image axis comes back on the nearest pixel centre (up to 0.5 px off) and FLD's staircase chains bias
// oblique edges by 0.2-0.3 px (line_detectors.h); lines near the image axes are the common case in
// buildings. Refinement brings both within ~0.1 px on the synthetic edges of
// tests/opencv/subpixel_refinement_test.cc.
//
// How: the edge's crossings of the pixel rows (columns) the segment spans, at most 200 of them
// (edge_profile.h: exact for an area-sampled straight edge, unbiased under a symmetric blur). A
// total-least-squares line through them replaces the segment's line; the endpoints are projected onto
// it. The segment is left as it was when fewer than 5 profiles give a crossing, or when the new line is
// more than 1 px from the old one at either endpoint (another edge, or texture, nearby).
//
// Points in plucker's pixel convention of `gray` (8-bit, one channel). Returns whether it moved the
// segment.

#include <opencv2/core.hpp>

#include "plucker/opencv/line_detectors.h"

namespace plucker::opencv {

bool RefineSegmentToSubpixel(const cv::Mat& gray, ImageSegment* segment);

}  // namespace plucker::opencv
