// libFuzzer harness: cameras.bin (ReadCamerasBinary), on its own.
#include "model_file_harness.h"
#include "plucker/colmap/io/reconstruction_io_binary.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using plucker::colmap::Reconstruction;
  return plucker::fuzz::FuzzModelFile(
      "cameras.bin", data, size,
      [](const Reconstruction& base, Reconstruction* model) {
        (void)base;
        (void)model;
      },
      [](const std::string& path, Reconstruction* model) { return plucker::colmap::ReadCamerasBinary(path, model); },
      [](const Reconstruction& model) { return plucker::colmap::CamerasBinary(model); },
      [](const Reconstruction& a, const Reconstruction& b) { return a.cameras == b.cameras; });
}
