// libFuzzer harness: lines3D.txt (ReadLines3DText), on the base model's other files (fuzz_support.h).
#include "model_file_harness.h"
#include "plucker/colmap/io/line_io_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using plucker::colmap::Reconstruction;
  return plucker::fuzz::FuzzModelFile(
      "lines3D.txt", data, size,
      [](const Reconstruction& base, Reconstruction* model) {
        model->cameras = base.cameras;
        model->images = base.images;
        model->points3D = base.points3D;
        model->segments2D = base.segments2D;
      },
      [](const std::string& path, Reconstruction* model) { return plucker::colmap::ReadLines3DText(path, model); },
      [](const Reconstruction& model) { return plucker::colmap::Lines3DText(model); },
      [](const Reconstruction& a, const Reconstruction& b) { return a.lines3D == b.lines3D; });
}
