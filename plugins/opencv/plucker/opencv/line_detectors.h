#pragma once

// The 2D line segment detectors plucker can use, by name (the --detector values): small functions
// behind one registry, so that adding a detector touches one list (line_detectors.cc).
//
//   lsd      cv::createLineSegmentDetector (imgproc): LSD, von Gioi et al. 2012, sub-pixel, a-contrario
//            validated.
//   fld      cv::ximgproc::createFastLineDetector (contrib): Lee et al. 2014, Canny edges + line fits.
//   edlines  cv::ximgproc::EdgeDrawing (contrib): EDLines, Akinlar & Topal 2011, edge chains + line fits,
//            NFA validated, without joining collinear pieces; the default.
//
// Why edlines by default (measured on VGG's model house, tests/opencv/vgg_house_detection_test.cc and
// tools/bench/bench_detection.cc): it finds the most of VGG's tracked segments (95 %, against 92 % for
// fld and 83 % for lsd), 25 of VGG's 26 lines in 3 or more views, VGG's tracks rebuilt from its
// segments reproject with 0.55 px RMS (VGG's own segments: 0.54), and it is among the fastest (10 ms
// per image). OpenCV's EdgeDrawing joins collinear pieces of an edge up to 6 px apart by default:
// that covered one more line (26) but the tracks reprojected with 0.66 px, so plucker does not join.
// LSD is the most accurate on clean step edges, but on the house's soft, wide edges it places many
// segments 2-3 px from where edge-based detectors (and VGG's own) put them, and covers only 23 of
// VGG's 26 lines in 3 or more views.
//
// Every detector takes an 8-bit single-channel image and returns segments in plucker's pixel
// convention of that image (pixel_convention.h: first pixel centre at (0.5, 0.5)); each one's own
// convention is converted in its function and tested on synthetic edges (tests/opencv/
// line_detectors_test.cc). Measured there on straight step edges rendered at known sub-pixel
// positions: LSD is within ~0.1 px, EDLines within ~0.06 px except for axis-aligned edges (those come
// back on the nearest pixel centre, up to 0.5 px), FLD is pixel-accurate (up to 0.5 px, and biased by
// ~0.2-0.3 px on oblique edges: its Canny chains are staircases); subpixel_refinement.h brings all
// three within 0.1 px there.
// Output order is the detector's own (deterministic for a given image); the caller filters and sorts.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace plucker::opencv {

struct ImageSegment {
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d p2 = Eigen::Vector2d::Zero();
  double Length() const { return (p2 - p1).norm(); }
};

// Each runs with its authors' / OpenCV's default parameters. The caller's length filter is applied
// afterwards and only filters: passing it to FLD's or EdgeDrawing's own length threshold would change
// which segments they build, not just which they return. (Neither returns segments shorter than ~10 px.)
using LineDetectorFunction = std::vector<ImageSegment> (*)(const cv::Mat& gray);

struct LineDetectorInfo {
  const char* name;
  const char* description;
  LineDetectorFunction detect;
};

constexpr const char* kDefaultLineDetector = "edlines";

// All detectors, in the order of the help text.
const std::vector<LineDetectorInfo>& LineDetectors();
// Null for an unknown name.
const LineDetectorInfo* FindLineDetector(const std::string& name);
// "lsd|fld|edlines", for help texts and messages.
std::string LineDetectorNames();

}  // namespace plucker::opencv
