#pragma once

#include <string>
#include <vector>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/vgg/vgg_dataset.h"

namespace plucker::vgg {

// A VGG set as plucker model directories: `input` (observations, line tracks to triangulate, points
// initialised by DLT) and `reference` (VGG's own 3D lines and points, with their tracks).
//
// VGG's cameras are general 3×4 matrices that a COLMAP camera cannot hold (skew; and mirrored image
// axes: det M < 0 while the scene is in front). The import is exact anyway, through two maps:
//  - the world is mirrored by D = diag(1, 1, −1) when the cameras are mirrored (the same for all views,
//    or the import fails), so that every P·D = λ·K·[R | t] with det K > 0 and R a rotation; the
//    reference points and lines are written in that mirrored frame;
//  - each view's skew is removed by the image affinity A = [1 s/fy 0; 0 1 0; 0 0 1]: K = A·K', K' a
//    PINHOLE calibration, and every observation of that view is mapped by A⁻¹ (u' = u − (s/fy)·v).
// Then the reference projected through the imported cameras lands exactly where VGG's matrices put it,
// after the same maps (tested to 1e-6 px).
// Pixels: VGG's coordinates have the first pixel's centre at (0, 0), COLMAP's at (0.5, 0.5) (the data
// show it: edges detected in the house images sit ~0.5 px right of and below VGG's segments), so the
// import adds kVggToColmapPixelShift to every 2D coordinate and to every camera's image (P ← T·P).
// A VGG segment that belongs to several line tracks is written once per track (copies get new
// SEGMENT_IDs after the view's own rows), since a plucker segment names one 3D line.
struct VggImport {
  colmap::Reconstruction input;
  colmap::Reconstruction reference;
  bool mirrored_world = false;
  std::vector<double> skew_over_fy;   // per view, the s/fy of A
  colmap::ImageMaps image_maps;       // the same, as A⁻¹ per image (model = A⁻¹·original), for image_maps.txt
  std::vector<std::string> warnings;  // observations left out, with the reason
};

// COLMAP pixel = VGG pixel + this, in x and in y.
constexpr double kVggToColmapPixelShift = 0.5;

bool ImportVgg(const VggDataset& data, VggImport* out, std::string* error);

}  // namespace plucker::vgg
