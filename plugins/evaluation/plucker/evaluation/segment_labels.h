#pragma once

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace evaluation {

// Ground truth for scoring line tracks: which reference 3D line (a "label") each detected segment is an
// image of, and the labels' 3D lines (world frame).
struct SegmentLabels {
  std::map<std::pair<colmap::image_t, colmap::segment_t>, int> label;
  // Per label, its 3D line(s): one, or several when duplicate reference rows were merged into one label.
  std::map<int, std::vector<PluckerLine>> lines;
  // Per label, the images where the reference annotates it (has a segment of it); empty for labels from
  // a simulation's truth, which annotates every view.
  std::map<int, std::set<colmap::image_t>> annotated_images;
};

// Labels from a simulation's truth (simulated_detections.h): label = the truth line's id.
SegmentLabels LabelsFromTruth(const std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::line3D_t>& truth,
                              const std::map<colmap::line3D_t, colmap::Line3D>& lines);

// Labels of detected segments from a reference with annotated tracks (e.g. VGG's segments and n-view
// line matches imported by import-vgg: `reference_segments` holds the annotated segments with their
// LINE3D_IDs, `reference_lines` the reference 3D lines by the same ids).
//  - Reference tracks that share a segment (the same image and endpoints, as VGG's duplicate rows do)
//    are merged into one label; labels are numbered 0, 1, … in the order of their smallest LINE3D_ID.
//  - A detected segment lies on a reference segment of its image when the directions differ by at most
//    `max_angle_deg`, the part of it over the reference segment (along the reference's axis) is at least
//    `min_overlap` of the shorter of the two, and that part is within `max_distance_px` of the reference
//    segment's line at both ends; it takes the label of the reference segment it lies on (the nearest,
//    when several do). The same rule as tests/opencv/vgg_house_detection_test.cc's coverage.
// Distances are in the model's pixels (no undistortion: for the VGG sets the cameras are pinhole).
struct LabelingOptions {
  double max_distance_px = 2.0;
  double max_angle_deg = 3.0;
  double min_overlap = 0.5;
};
SegmentLabels LabelSegmentsOnReference(const colmap::Reconstruction& reference_segments,
                                       const std::map<colmap::line3D_t, colmap::Line3D>& reference_lines,
                                       const colmap::Reconstruction& detected, const LabelingOptions& options = {});

}  // namespace evaluation
}  // namespace plucker
