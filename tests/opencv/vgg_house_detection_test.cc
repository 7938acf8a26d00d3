// Line detection on VGG's model house: how many of VGG's own segments a detector finds. This bounds
// what line matching can achieve on the house: a VGG line that no detected segment lies on in enough
// views cannot become a track.
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "plucker/ceres/line_ml.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_views.h"
#include "plucker/opencv/model_line_detection.h"
#include "plucker/vgg/vgg_dataset.h"
#include "plucker/vgg/vgg_import.h"
#include "support/angles.h"

namespace plucker::opencv {
namespace {

using plucker::testing::kPi;

// "A detected segment lies on a VGG segment": directions within 3°, and the part of the detected
// segment that overlaps the VGG segment (projected on its axis) is within 2 px of the VGG segment's
// line at both ends and at least half as long as the shorter of the two segments.
bool LiesOn(const Eigen::Vector2d& d1, const Eigen::Vector2d& d2, const Eigen::Vector2d& v1,
            const Eigen::Vector2d& v2) {
  const double v_length = (v2 - v1).norm(), d_length = (d2 - d1).norm();
  if (v_length <= 0.0 || d_length <= 0.0) return false;
  const Eigen::Vector2d axis = (v2 - v1) / v_length;
  const Eigen::Vector2d dir = (d2 - d1) / d_length;
  if (std::abs(axis.x() * dir.y() - axis.y() * dir.x()) > std::sin(3.0 * kPi / 180.0)) return false;
  const double t1 = axis.dot(d1 - v1), t2 = axis.dot(d2 - v1);
  const double lo = std::max(0.0, std::min(t1, t2)), hi = std::min(v_length, std::max(t1, t2));
  if (hi - lo < 0.5 * std::min(v_length, d_length)) return false;
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  for (double t : {lo, hi}) {
    const Eigen::Vector2d p = d1 + dir * ((t - t1) / (t2 - t1)) * d_length;  // the detected segment at t
    if (std::abs(normal.dot(p - v1)) > 2.0) return false;
  }
  return true;
}

struct Coverage {
  double segments_per_image = 0.0;
  double all = 0.0;          // fraction of VGG's segments (every row of every view) covered
  double tracked = 0.0;      // fraction of the segments in VGG's line tracks covered
  int lines_in_2_views = 0;  // merged reference lines with covered segments in >= 2 / >= 3 views
  int lines_in_3_views = 0;
  int reference_lines = 0;
  double mean_normal_offset = 0.0;  // mean offset detected − VGG along +x (near-vertical) / +y (near-horizontal)
};

class VggHouseDetection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    if (!std::filesystem::exists(dir_ + "/images")) {
      GTEST_SKIP() << "VGG model house not found at " << dir_ << " (../shared is absent)";
    }
    std::string error;
    auto data = vgg::ReadVggDataset(dir_, &error);
    ASSERT_TRUE(data) << error;
    data_ = *data;
    // What `plucker import-vgg` writes as DIR/input (the same library call).
    ASSERT_TRUE(vgg::ImportVgg(data_, &imported_, &error)) << error;
  }

  Coverage Measure(const ModelLines& lines) const {
    const colmap::Reconstruction& input = imported_.input;
    Coverage c;
    c.segments_per_image = static_cast<double>(lines.segments2D.size()) / input.images.size();
    // covered[(view, row)]
    std::set<std::pair<size_t, int>> covered;
    size_t total = 0;
    double offset_sum = 0.0;
    int offsets = 0;
    for (size_t v = 0; v < data_.views.size(); ++v) {
      const colmap::image_t image_id = static_cast<colmap::image_t>(v + 1);
      for (int row = 0; row < static_cast<int>(data_.views[v].segments.size()); ++row) {
        // VGG's own rows (import-vgg's copies for segments in several tracks come after them).
        const colmap::LineSegment2D& vgg = input.segments2D.at({image_id, static_cast<colmap::segment_t>(row)});
        ++total;
        for (auto it = lines.segments2D.lower_bound({image_id, 0});
             it != lines.segments2D.end() && it->first.first == image_id; ++it) {
          if (!LiesOn(it->second.p1, it->second.p2, vgg.p1, vgg.p2)) continue;
          if (covered.insert({v, row}).second) {
            // VGG's pixel convention, seen from ours: the offset of near-axis segments along +x or +y.
            const Eigen::Vector2d axis = (vgg.p2 - vgg.p1).normalized();
            Eigen::Vector2d n(-axis.y(), axis.x());
            if (std::abs(n.x()) > 0.995 || std::abs(n.y()) > 0.995) {
              if (n.x() + n.y() < 0.0) n = -n;
              offset_sum += n.dot(0.5 * (it->second.p1 + it->second.p2) - vgg.p1);
              ++offsets;
            }
          }
        }
      }
    }
    c.all = static_cast<double>(covered.size()) / total;
    c.mean_normal_offset = offsets > 0 ? offset_sum / offsets : 0.0;
    // Tracks: VGG's rows of nview-lines, merged where two rows share a segment (26 lines on the house).
    const size_t rows = data_.line_tracks.size();
    std::vector<size_t> parent(rows);
    for (size_t r = 0; r < rows; ++r) parent[r] = r;
    auto find = [&](size_t r) {
      while (parent[r] != r) r = parent[r] = parent[parent[r]];
      return r;
    };
    std::map<std::pair<size_t, int>, size_t> owner;
    for (size_t r = 0; r < rows; ++r) {
      for (size_t v = 0; v < data_.line_tracks[r].size(); ++v) {
        const int s = data_.line_tracks[r][v];
        if (s < 0) continue;
        const auto [it, inserted] = owner.emplace(std::make_pair(v, s), r);
        if (!inserted) parent[find(r)] = find(it->second);
      }
    }
    std::map<size_t, std::set<size_t>> views_covered, views_seen;
    size_t tracked_total = 0, tracked_covered = 0;
    for (const auto& [view_row, r] : owner) {
      const size_t line = find(r);
      views_seen[line].insert(view_row.first);
      ++tracked_total;
      if (covered.count(view_row)) {
        ++tracked_covered;
        views_covered[line].insert(view_row.first);
      }
    }
    c.tracked = static_cast<double>(tracked_covered) / tracked_total;
    c.reference_lines = static_cast<int>(views_seen.size());
    for (const auto& [line, views] : views_covered) {
      c.lines_in_2_views += views.size() >= 2;
      c.lines_in_3_views += views.size() >= 3;
    }
    return c;
  }

  // VGG's line tracks (rows of nview-lines, not merged) rebuilt from detected segments: per row and view
  // the longest detected segment lying on VGG's segment (each detected segment in one track at most),
  // triangulated with `ml`. Returns the RMS of the endpoints' distances to their reprojected lines
  // (pixels, pinhole image) and the number of lines triangulated.
  double TrackRms(const colmap::Reconstruction& with_segments, int* lines) const {
    colmap::Reconstruction model = with_segments;
    model.lines3D.clear();
    for (auto& [key, segment] : model.segments2D) segment.line3D_id = colmap::kInvalidLine3DId;
    for (size_t r = 0; r < data_.line_tracks.size(); ++r) {
      for (size_t v = 0; v < data_.line_tracks[r].size(); ++v) {
        const int row = data_.line_tracks[r][v];
        if (row < 0) continue;
        const colmap::image_t image_id = static_cast<colmap::image_t>(v + 1);
        const colmap::LineSegment2D& vgg =
            imported_.input.segments2D.at({image_id, static_cast<colmap::segment_t>(row)});
        colmap::LineSegment2D* best = nullptr;
        for (auto it = model.segments2D.lower_bound({image_id, 0});
             it != model.segments2D.end() && it->first.first == image_id; ++it) {
          colmap::LineSegment2D& d = it->second;
          if (d.HasLine3D() || !LiesOn(d.p1, d.p2, vgg.p1, vgg.p2)) continue;
          if (best == nullptr || (d.p2 - d.p1).norm() > (best->p2 - best->p1).norm()) best = &d;
        }
        if (best != nullptr) best->line3D_id = r + 1;
      }
    }
    model::TriangulateModelLines(FindLineTriangulatorWithCeres("ml"), &model);
    double sum = 0.0;
    int endpoints = 0;
    for (const auto& [id, line] : model.lines3D) {
      std::vector<LineObservation> views;
      std::string error;
      EXPECT_TRUE(model::LineTrackObservations(model, line, &views, &error)) << error;
      const model::LineFit fit = model::FitLineToTrack(views, line.line);
      sum += fit.rms_error_px * fit.rms_error_px * fit.endpoints;
      endpoints += fit.endpoints;
    }
    *lines = static_cast<int>(model.lines3D.size());
    return endpoints > 0 ? std::sqrt(sum / endpoints) : 0.0;
  }

  std::string dir_;
  vgg::VggDataset data_;
  vgg::VggImport imported_;
};

// Per detector at the defaults (min length 20 px, all segments, full resolution). Prints the table
// recorded in plugins/opencv/README.md. The requirement asserted, for the default detector, is the matcher's: at
// least 24 of VGG's 26 lines must be recoverable, i.e. covered in at least 3 views (the matcher keeps
// tracks of >= 3 views). (LSD covers 23: see line_detectors.h.)
TEST_F(VggHouseDetection, CoverageOfVggsSegmentsPerDetector) {
  std::ostringstream table;
  table << std::fixed << std::setprecision(3);
  table << "detector  segments/image  VGG segments covered  tracked covered  lines >=2 views  lines >=3 views  "
           "offset px\n";
  for (const LineDetectorInfo& detector : LineDetectors()) {
    LineDetectionOptions options;
    options.detector = detector.name;
    options.compute_descriptors = false;
    ModelLines lines;
    LineDetectionReport report;
    const Status status =
        DetectModelLines(imported_.input, dir_ + "/images", imported_.image_maps, options, &lines, &report);
    ASSERT_TRUE(status.ok()) << status.message();
    ASSERT_EQ(report.images_detected, 10);
    const Coverage c = Measure(lines);
    table << std::setw(8) << detector.name << "  " << std::setw(14) << std::setprecision(1) << c.segments_per_image
          << "  " << std::setw(20) << std::setprecision(3) << c.all << "  " << std::setw(15) << c.tracked << "  "
          << std::setw(12) << c.lines_in_2_views << "/" << c.reference_lines << "  " << std::setw(12)
          << c.lines_in_3_views << "/" << c.reference_lines << "  " << std::setw(9) << c.mean_normal_offset << "\n";
    EXPECT_EQ(c.reference_lines, 26);
    if (std::string(detector.name) == kDefaultLineDetector) {
      EXPECT_GE(c.lines_in_3_views, 24) << detector.name;
    }
    EXPECT_GE(c.lines_in_2_views, 24) << detector.name;
    RecordProperty(std::string(detector.name) + "_coverage", std::to_string(c.all));
  }
  std::cout << table.str();
}

// How consistent the detected segments are across views: VGG's line tracks rebuilt from them and
// triangulated (cameras fixed) reproject with an RMS close to VGG's own segments' — the bound the
// issue sets for the final map (0.6 px) is met by the default detector before any refinement.
TEST_F(VggHouseDetection, DetectedSegmentsOfVggsTracksTriangulateConsistently) {
  std::ostringstream table;
  table << std::fixed << std::setprecision(3);
  int vgg_lines = 0;
  const double vgg_rms = TrackRms(imported_.input, &vgg_lines);
  table << "VGG's own segments: " << vgg_lines << " lines, RMS " << vgg_rms << " px\n";
  EXPECT_EQ(vgg_lines, 30);
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (bool subpixel : {false, true}) {
      LineDetectionOptions options;
      options.detector = detector.name;
      options.subpixel = subpixel;
      options.compute_descriptors = false;
      ModelLines lines;
      LineDetectionReport report;
      ASSERT_TRUE(
          DetectModelLines(imported_.input, dir_ + "/images", imported_.image_maps, options, &lines, &report).ok());
      colmap::Reconstruction model = imported_.input;
      model.segments2D = lines.segments2D;
      int triangulated = 0;
      const double rms = TrackRms(model, &triangulated);
      table << std::setw(8) << detector.name << (subpixel ? " --subpixel" : "           ") << ": " << triangulated
            << " lines, RMS " << rms << " px\n";
      if (std::string(detector.name) == kDefaultLineDetector && !subpixel) {
        EXPECT_GE(triangulated, 28);
        EXPECT_LE(rms, 0.6);
      }
    }
  }
  std::cout << table.str();
}

}  // namespace
}  // namespace plucker::opencv
