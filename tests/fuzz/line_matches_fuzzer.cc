// libFuzzer harness: line_matches.txt (ReadLineMatches, checked against the base model's segments), and
// its round trip: what the reader accepts writes back (LineMatchesText) and reads to the same matches.
#include "fuzz_support.h"
#include "plucker/colmap/io/line_matches_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  static const colmap::Reconstruction base = fuzz::BaseModel();
  const std::string path = fuzz::WriteFile(colmap::kLineMatchesFileName, data, size);
  colmap::LineMatches matches;
  if (!colmap::ReadLineMatches(path, base, &matches).ok()) return 0;
  colmap::LineMatches again;
  fuzz::Require(
      colmap::ReadLineMatches(fuzz::WriteFile("again.txt", colmap::LineMatchesText(matches)), base, &again).ok(),
      "written matches read again");
  fuzz::Require(again == matches, "matches round trip");
  return 0;
}
