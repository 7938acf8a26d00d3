#pragma once

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/line_match.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace evaluation {

// Line tracks built on one model of a set of images (say COLMAP's self-calibrated cameras) judged with
// another model of the same images (say VGG's exact cameras, with labelled reference segments): the
// estimate's segments, tracks and matches re-expressed in the reference's images, so that
// LabelSegmentsOnReference and ScoreLineTracks judge them with the reference's cameras, whatever
// cameras the tracks were built with. Judging with the estimate's own cameras would blur the "within
// 3 px of the label's line" rule by their error.
//
// Images are paired by NAME. Segments keep their SEGMENT_IDs and LINE3D_IDs; their endpoints, in the
// estimate's original image pixels (the estimate has no image maps: COLMAP's pixels are the image's),
// are mapped into the reference's model pixels by `reference_maps` (import-vgg's skew removal). The
// result is the reference's cameras and images (points dropped) with the transferred segments and no
// lines3D; `matches` (may be null) are re-keyed the same way into `transferred_matches`.
// Fails naming the image when an estimate image has no reference image of its name.
Status TransferTracksByImageName(const colmap::Reconstruction& reference, const colmap::ImageMaps& reference_maps,
                                 const colmap::Reconstruction& estimate, const colmap::LineMatches* matches,
                                 colmap::Reconstruction* transferred, colmap::LineMatches* transferred_matches);

}  // namespace evaluation
}  // namespace plucker
