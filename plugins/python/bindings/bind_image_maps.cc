// read_image_maps(directory, model=None): a model's image_maps.txt (plucker/colmap/io/image_maps.h), the
// affine map from each original image's pixels to the model's. Bound for callers that draw on the
// original images, as `plucker overlay` does: the viewer (plucker.view) shows the house's PGM files
// under cameras whose pixels import-vgg de-skewed, and needs this map to put both in one frame. One
// reader for the file kind, the C++ one, so its bounds and messages are the CLI's.
#include "opaque_types.h"  // first: see there

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/map.h>

#include <filesystem>
#include <map>

#include "arrays.h"  // nb
#include "bindings.h"
#include "errors.h"
#include "plucker/colmap/io/image_maps.h"

namespace plucker::python {

namespace {

using namespace nb::literals;
using ModelFromOriginal = Eigen::Matrix<double, 2, 3>;

std::map<colmap::image_t, ModelFromOriginal> ReadImageMaps(const std::filesystem::path& directory,
                                                           const colmap::Reconstruction* model) {
  colmap::ImageMaps maps;
  ThrowIfError(model ? colmap::ReadImageMaps(directory.string(), *model, &maps)
                     : colmap::ReadImageMaps(directory.string(), &maps));
  std::map<colmap::image_t, ModelFromOriginal> out;
  for (const auto& [image_id, map] : maps) out[image_id] = map.model_from_original;
  return out;
}

}  // namespace

void BindImageMaps(nb::module_& m) {
  m.def("read_image_maps", &ReadImageMaps, "directory"_a, "model"_a.none() = nb::none(), R"doc(
The model directory's image_maps.txt as {image_id: (2, 3) array}, each the affine map from the original
image's pixels to the model's: model = A[:, :2]·original + A[:, 2] (import-vgg writes one per VGG view
to remove its skew). Images without a row use the identity; no file gives {}. With `model`, every
IMAGE_ID must be one of its images. ModelError naming the file and line for a malformed row.)doc");
}

}  // namespace plucker::python
