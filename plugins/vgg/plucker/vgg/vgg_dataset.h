#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "plucker/types.h"

namespace plucker::vgg {

// An Oxford VGG multiview set (model house, corridor, Merton, ...), as published:
//   3D/<prefix>.###.P          3×4 camera of view ### (general: skew, arbitrary sign and scale)
//   2D/<prefix>.###.lines      segments "x0 y0 x1 y1 ..." (extra columns ignored), row = segment id
//   2D/<prefix>.###.corners    corners "x y", row = corner id
//   2D/<prefix>.nview-lines    row r = 3D line r; column v = segment id in view v, or * / -1
//   2D/<prefix>.nview-corners  the same for corners
//   3D/<prefix>.l3d, .p3d      reference segments "x0 y0 z0 x1 y1 z1" and points "x y z"
//   images/<prefix>.###.pgm    optional; gives the image size
// Views are numbered from 000. The other VGG sets (Merton College I–III, University Library, Wadham
// College) use a variant layout that is read too: camera matrices in 2D/, no file-name prefix
// (2D/001.P, 2D/nview-lines, 3D/l3d), views numbered from 001. Either way view v of the result is the
// v-th camera file. Pixel coordinates are VGG's (those of the P matrices).
struct VggView {
  Matrix34d P = Matrix34d::Zero();
  std::string camera_file;  // where P was read from (for messages)
  double width = 0.0;       // from the PGM header, else the extent of the view's features (≥ 1)
  double height = 0.0;
  std::string image_name;                 // "<prefix>.###.pgm"
  std::vector<Eigen::Vector4d> segments;  // x0 y0 x1 y1
  std::vector<Eigen::Vector2d> corners;
};

struct VggDataset {
  std::string prefix;  // "house", "bt"; for the variant layout, the directory's name
  std::vector<VggView> views;
  // tracks[r][v] = feature id in view v, or −1.
  std::vector<std::vector<int>> line_tracks;
  std::vector<std::vector<int>> point_tracks;
  std::vector<Eigen::Matrix<double, 6, 1>> reference_lines;  // x0 y0 z0 x1 y1 z1
  std::vector<Eigen::Vector3d> reference_points;
  std::string line_tracks_file;   // where the tracks were read from (for messages)
  std::string point_tracks_file;  // empty without an nview-corners file
};

// Numbers the reader accepts: pixel coordinates within ±kMaxVggPixel (far beyond any image, but small
// enough that sizes and distances stay exact), camera entries and 3D coordinates within
// ±kMaxVggMagnitude (their products — determinants, cross products — stay finite).
constexpr double kMaxVggPixel = 1e7;
constexpr double kMaxVggMagnitude = 1e100;
// The largest image side taken from a PGM header.
constexpr long long kMaxVggImageSide = 1 << 20;

// Reads the set in `directory` (which holds 2D/ and 3D/). The prefix is found from the *.nview-lines
// file. On failure returns nothing and sets `error` to a message naming the file and line: a missing or
// unreadable file, a field that is not a finite number or is out of range, a camera whose left 3×3
// block is singular (not a finite camera), a PGM header whose size is not positive, a track that names
// a segment or corner the view does not have.
std::optional<VggDataset> ReadVggDataset(const std::string& directory, std::string* error);

// Writes `data` in the standard layout under `directory`: 3D/<prefix>.###.P, 2D/<prefix>.###.lines and
// .corners, 2D/<prefix>.nview-lines and .nview-corners (−1 → '*'), 3D/<prefix>.l3d and .p3d (when
// non-empty), 17 significant digits; no images. ReadVggDataset reads it back exactly (sizes from the
// features). Used for tests and the fuzzers' seed corpus. False with `error` set on a write failure.
bool WriteVggDataset(const std::string& directory, const VggDataset& data, std::string* error);

}  // namespace plucker::vgg
