#pragma once

// Line maps in other tools' formats (OBJ, PLY, LIMAP's track files, Line3D++'s text output, VGG's
// .l3d in plugins/vgg). They live here, in plucker's own layer, not in plugins/colmap: none of them is
// a COLMAP format, and a line map read from one is only 3D segments, without the cameras and 2D tracks
// a COLMAP model is made of.
//
// Every reader fills a LineMapFile, checks what the format requires and returns a Status whose
// message names the file and the line (text) or byte offset (binary) at fault, like the COLMAP readers;
// it never reads a NaN or an infinity, nor a segment whose endpoints coincide (it has no direction).
// Coordinates are kept as read, in the file's own frame and units.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace formats {

struct LineMapSegment {
  colmap::line3D_t id = 0;  // the file's id where it has one, else 1, 2, ... in file order
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  int track_length = 0;  // 2D observations supporting it, where the format says (else 0)
  double error = -1.0;   // plucker's mean reprojection error in pixels where known, else −1
};

struct LineMapFile {
  std::vector<LineMapSegment> segments;
  std::vector<Eigen::Vector3d> points;  // 3D points, for formats that carry them beside the lines
  std::vector<std::string> notes;       // what was read but not kept, for the user
};

// The segments as a plucker model: lines3D only (unit Plücker line through P1, P2; no track, since
// none of these formats names observations in a COLMAP model's images), no cameras, images or points.
// Such a model can be evaluated (`evaluate --match geometric --align none`), rendered and exported.
// Fails on a repeated id.
Status LineMapModel(const LineMapFile& file, const std::string& path, colmap::Reconstruction* model);

// A model's 3D lines (ascending LINE3D_ID, track length = its track's size) and, if `with_points`, its
// 3D points (ascending POINT3D_ID).
LineMapFile LineMapOf(const colmap::Reconstruction& model, bool with_points);

}  // namespace formats
}  // namespace plucker
