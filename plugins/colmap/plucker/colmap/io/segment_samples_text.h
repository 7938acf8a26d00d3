#pragma once

// lines2D_samples.txt, beside lines2D.txt: the edge samples of the 2D segments
// (LineSegment2D::samples: points of the segment's edge strictly between its endpoints, in order from
// p1), one row per segment that has any:
//   IMAGE_ID SEGMENT_ID NUM_SAMPLES X1 Y1 … XN YN
// Pixels as in lines2D.txt (COLMAP's origin, first pixel centre (0.5, 0.5)). Same conventions as the
// other line files: '#' comments, whitespace-separated fields, 17 significant digits, NaN/Inf refused.
// A separate file, so that lines2D.txt keeps its fixed seven columns for every reader, and a model
// without samples has no such file (ReadModel reads it when present; WriteModel writes it when some
// segment has samples, and drops a stale one otherwise).
//
// Reading (after lines2D.txt) refuses, naming the file and line: a segment that is not in lines2D, a
// segment listed twice, NUM_SAMPLES of 0, above kMaxSegmentSamples or not matching the row's fields.

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

constexpr const char kSegmentSamplesFileName[] = "lines2D_samples.txt";
// More than any detector writes (plucker: at most 32), small enough that one row stays a line of text.
constexpr uint64_t kMaxSegmentSamples = 10000;

// True if some segment of the model has samples (then WriteModel writes the file).
bool HasSegmentSamples(const Reconstruction& reconstruction);
std::string SegmentSamplesText(const Reconstruction& reconstruction);
// Sets the samples of the segments already in `*reconstruction`; on failure they are left as they were.
Status ReadSegmentSamplesText(const std::string& path, Reconstruction* reconstruction);

}  // namespace colmap
}  // namespace plucker
