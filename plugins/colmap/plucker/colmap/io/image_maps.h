#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

// `image_maps.txt`, an optional file beside a model: per image, the affine map from the original
// image's pixels to the model's pixels, for models whose cameras needed one to be held by COLMAP
// (import-vgg removes each VGG view's skew this way). Rows:
//   IMAGE_ID A11 A12 A13 A21 A22 A23        model pixel = [A11 A12; A21 A22]·original + (A13, A23)
// Images without a row use the identity. Tools that draw on the original images (overlay) use it.
struct ImageMap {
  Eigen::Matrix<double, 2, 3> model_from_original = Eigen::Matrix<double, 2, 3>::Identity();
  Eigen::Vector2d ModelToOriginal(const Eigen::Vector2d& model) const {
    return model_from_original.leftCols<2>().inverse() * (model - model_from_original.col(2));
  }
};

using ImageMaps = std::map<image_t, ImageMap>;

constexpr const char* kImageMapsFileName = "image_maps.txt";

// Missing file: empty maps, ok. Malformed rows (not exactly an id and six finite numbers, a map that is
// not invertible, a repeated id): an error naming the file and line.
Status ReadImageMaps(const std::string& directory, ImageMaps* maps);
// The same, and every IMAGE_ID must be an image of `model` (else an error naming the file and line).
Status ReadImageMaps(const std::string& directory, const Reconstruction& model, ImageMaps* maps);
// The file's contents (17 significant digits, round trip exact); write it with a model as one unit
// (reconstruction_io.h) or alone with WriteImageMaps.
std::string ImageMapsText(const ImageMaps& maps);
Status WriteImageMaps(const std::string& directory, const ImageMaps& maps);

}  // namespace colmap
}  // namespace plucker
