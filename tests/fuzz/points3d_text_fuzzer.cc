// libFuzzer harness: points3D.txt (ReadPoints3DText), on the base model's other files (fuzz_support.h).
#include "model_file_harness.h"
#include "plucker/colmap/io/reconstruction_io_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using plucker::colmap::Reconstruction;
  return plucker::fuzz::FuzzModelFile(
      "points3D.txt", data, size,
      [](const Reconstruction& base, Reconstruction* model) {
        model->cameras = base.cameras;
        model->images = base.images;
      },
      [](const std::string& path, Reconstruction* model) { return plucker::colmap::ReadPoints3DText(path, model); },
      [](const Reconstruction& model) { return plucker::colmap::Points3DText(model); },
      [](const Reconstruction& a, const Reconstruction& b) { return a.points3D == b.points3D; });
}
