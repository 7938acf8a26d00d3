#pragma once

#include <utility>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace evaluation {

// What two models of one scene have in common, for aligning and comparing them. Two models made by
// different tools (COLMAP's mapper and VGG's reference, say) number their images and points
// independently, so equal ids prove nothing; these functions pair only what provably is the same thing.

// (reference IMAGE_ID, estimate IMAGE_ID) of the images with the same NAME in both models, in the
// reference's id order. Names are what COLMAP finds images by; ids are per database.
std::vector<std::pair<colmap::image_t, colmap::image_t>> ImagesByName(const colmap::Reconstruction& reference,
                                                                      const colmap::Reconstruction& estimate);

struct PointCorrespondences {
  std::vector<colmap::point3D_t> ids;  // POINT3D_IDs that name the same point in both models, ascending
  int unrelated = 0;                   // common POINT3D_IDs not compared (see PointsById)
};

// A POINT3D_ID present in both models names the same point when the two tracks share an observation:
// the same image (by NAME) and the same POINT2D_IDX. Positions are not compared: a simulated input and
// its reference, or VGG's input and reference, observe the same keypoints at different (noisy, exact)
// positions. Because two independent numberings can share an (image, index) by chance, the models'
// numberings are taken to agree only when at least half of the common ids with tracks on both sides
// share an observation; otherwise no id is compared and all of them count as unrelated. A side without
// a track (a reference imported with bare coordinates) cannot be checked and is trusted by id.
PointCorrespondences PointsById(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate);

}  // namespace evaluation
}  // namespace plucker
