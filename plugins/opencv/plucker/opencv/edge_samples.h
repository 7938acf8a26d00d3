#pragma once

// Interior samples of a detected segment's edge: points where the edge itself runs, strictly between
// the segment's endpoints, in order from p1 (colmap::LineSegment2D::samples).
//
// Why: a detector fits a straight segment, but in a camera whose distortion the model does not yet know
// exactly, the image of a straight 3D line is a curve, and its chord hides the curvature. The samples
// keep it: they are measured on the image, not on the segment, so they are evidence for the distortion
// (plumb-line calibration, used by the bundle adjustment when intrinsics are free: use_segment_samples
// in plucker/ceres/bundle_adjustment_options.h).
//
// How: the segment is cut into count + 1 equal parts and sample i (1 … count) summarises the edge
// crossings (edge_profile.h) of the rows (columns) within half a part of the fraction i / (count + 1)
// along it: their median offset from the segment's line is taken, the crossings more than 0.5 px from
// it are dropped, and the sample is the mean of the rest. A sample is left out (so a segment may have
// fewer than `count`) when fewer than 3 crossings, or fewer than half of its part's rows, remain, or
// when the median offset exceeds 3 px (another edge; the profile window reaches ~4 px).
//
// The endpoints go with them (PutEndpointsOnEdge): a detector's straight segment of a curved edge is
// its chord (fitted to whole-pixel chains, for EDLines and FLD), whose ends lie off the curve (0.3–1 px
// for a 200 px edge 2–3 px from straight), and in a bundle adjustment those ends pull the distortion
// towards none however good the samples are (tests/steps/edge_samples_adjustment_test.cc).
//
// Points in plucker's pixel convention of `gray` (8-bit, one channel), like the segment's.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "plucker/opencv/line_detectors.h"

namespace plucker::opencv {

// The largest number of samples per segment that detection accepts (LineDetectionOptions::edge_samples).
constexpr int kMaxEdgeSamples = 32;

std::vector<Eigen::Vector2d> SampleSegmentEdge(const cv::Mat& gray, const ImageSegment& segment, int count);

// Moves each endpoint along the segment's normal onto the edge where the segment ends: a quadratic in
// the position along the segment fitted to the offsets of all its edge crossings from its line (the
// crossings more than 3 px from their median left out, then those more than 0.5 px from the first fit),
// evaluated at the endpoint. An endpoint stays where it is when fewer than 3 of the kept crossings lie in
// its quarter of the segment or the move would exceed 1 px; fewer than 8 kept crossings in all move
// neither. Returns how many endpoints moved.
int PutEndpointsOnEdge(const cv::Mat& gray, ImageSegment* segment);

}  // namespace plucker::opencv
