#pragma once

#include <utility>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace pipeline {

// What two models of one scene have in common, for aligning and comparing them. Two models made by
// different tools (COLMAP's mapper and VGG's reference, say) number their images and points
// independently, so equal ids prove nothing; these functions pair only what provably is the same thing.

// (reference IMAGE_ID, estimate IMAGE_ID) of the images with the same NAME in both models, in the
// reference's id order. Names are what COLMAP finds images by; ids are per database.
std::vector<std::pair<colmap::image_t, colmap::image_t>> ImagesByName(const colmap::Reconstruction& reference,
                                                                      const colmap::Reconstruction& estimate);

struct PointCorrespondences {
  std::vector<colmap::point3D_t> ids;  // POINT3D_IDs that name the same point in both models, ascending
  int unrelated = 0;                   // common POINT3D_IDs whose tracks name different observations
};

// A POINT3D_ID present in both models names the same point when the tracks share an observation: the
// same image (by NAME) and the same 2D position (within 1e-6 px). A side without a track (a reference
// imported with bare coordinates) cannot be checked and is trusted by id, as before this rule.
PointCorrespondences PointsById(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate);

}  // namespace pipeline
}  // namespace plucker
