// libFuzzer harness: lines2D_descriptors.bin (ReadLineDescriptorsBinary, read against the base model's
// segments), and its round trip: what the reader accepts describes exactly the model's segments and
// writes back to bytes that read to the same descriptors.
#include "fuzz_support.h"
#include "plucker/colmap/io/line_descriptors_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  static const colmap::Reconstruction base = fuzz::BaseModel();
  const std::string path = fuzz::WriteFile(colmap::kLineDescriptorsFileName, data, size);
  colmap::LineDescriptors descriptors;
  if (!colmap::ReadLineDescriptorsBinary(path, base, &descriptors).ok()) return 0;
  fuzz::Require(colmap::CheckLineDescriptors(base, descriptors).ok(), "accepted descriptors describe the segments");
  std::string bytes;
  fuzz::Require(colmap::LineDescriptorsBinary(base, descriptors, &bytes).ok(), "accepted descriptors can be written");
  colmap::LineDescriptors again;
  fuzz::Require(colmap::ReadLineDescriptorsBinary(fuzz::WriteFile("again.bin", bytes), base, &again).ok(),
                "written descriptors read again");
  fuzz::Require(again == descriptors, "descriptors round trip");
  return 0;
}
