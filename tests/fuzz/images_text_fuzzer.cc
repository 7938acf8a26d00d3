// libFuzzer harness: images.txt (ReadImagesText), on the base model's other files (fuzz_support.h).
#include "model_file_harness.h"
#include "plucker/colmap/io/reconstruction_io_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using plucker::colmap::Reconstruction;
  return plucker::fuzz::FuzzModelFile(
      "images.txt", data, size,
      [](const Reconstruction& base, Reconstruction* model) { model->cameras = base.cameras; },
      [](const std::string& path, Reconstruction* model) { return plucker::colmap::ReadImagesText(path, model); },
      [](const Reconstruction& model) { return plucker::colmap::ImagesText(model); },
      [](const Reconstruction& a, const Reconstruction& b) { return a.images == b.images; });
}
