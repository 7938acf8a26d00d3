// libFuzzer harness: lines2D_samples.txt (ReadSegmentSamplesText), on the base model's segments
// (fuzz_support.h).
#include "model_file_harness.h"
#include "plucker/colmap/io/segment_samples_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using plucker::colmap::Reconstruction;
  return plucker::fuzz::FuzzModelFile(
      "lines2D_samples.txt", data, size,
      [](const Reconstruction& base, Reconstruction* model) {
        *model = base;
        for (auto& [key, segment] : model->segments2D) segment.samples.clear();
      },
      [](const std::string& path, Reconstruction* model) {
        return plucker::colmap::ReadSegmentSamplesText(path, model);
      },
      [](const Reconstruction& model) { return plucker::colmap::SegmentSamplesText(model); },
      [](const Reconstruction& a, const Reconstruction& b) { return a.segments2D == b.segments2D; });
}
