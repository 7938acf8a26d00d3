#pragma once

// LBD descriptors (Zhang & Koch 2013) of given segments, through OpenCV contrib's
// cv::line_descriptor::BinaryDescriptor::compute on KeyLines built here from the segments.
//
// LBD describes the gradient in bands beside the segment in the frame of its direction, so a segment
// and its reverse get different descriptors. OpenCV's own detector orients every line with the darker
// side on its left (seen on screen, y down; the gradient points to the right of p1 → p2); OrientSegment
// does the same for any detector's segments, so that descriptors of one edge agree across images and
// across detectors, and lines2D.txt's p1 → p2 carries that orientation.
//
// KeyLines are built at octave 0 (the image given, no pyramid) with class_id = index, which is how
// compute associates its output rows with its input (it files lines by (class_id, octave) and writes
// row i for keyline i); the result is checked to keep that association, and compute is called on
// chunks small enough for its 16-bit line counter.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/opencv/line_detectors.h"

namespace plucker::opencv {

// Swaps p1 and p2 unless the image is darker on the left of p1 → p2 than on its right (the mean
// intensity difference across the segment, sampled 1.5 px to either side). Ties keep the order.
// Points in plucker's pixel convention of `gray` (8-bit, one channel).
void OrientSegment(const cv::Mat& gray, ImageSegment* segment);

// One descriptor per segment, in the order given. The image must be 8-bit with one channel and no
// side longer than 32767 px (LBD's indices are 16-bit). False with a message if OpenCV fails.
bool ComputeLbdDescriptors(const cv::Mat& gray, const std::vector<ImageSegment>& segments,
                           std::vector<colmap::LineDescriptor>* descriptors, std::string* error);

}  // namespace plucker::opencv
