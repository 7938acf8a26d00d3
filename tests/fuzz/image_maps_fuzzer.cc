// libFuzzer harness: image_maps.txt (ReadImageMaps with the base model's images), and its round trip.
#include "fuzz_support.h"
#include "plucker/colmap/io/image_maps.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  static const colmap::Reconstruction base = fuzz::BaseModel();
  static const std::string dir = fuzz::ScratchDirectory() + "/maps";
  static const std::string again = fuzz::ScratchDirectory() + "/maps_again";
  static const int made = (std::filesystem::create_directories(dir), std::filesystem::create_directories(again), 0);
  (void)made;
  fuzz::WriteFile(colmap::kImageMapsFileName, data, size, dir);
  colmap::ImageMaps maps;
  if (!colmap::ReadImageMaps(dir, base, &maps).ok()) return 0;
  for (const auto& [id, map] : maps) (void)map.ModelToOriginal(Eigen::Vector2d(1.0, 2.0));
  fuzz::WriteFile(colmap::kImageMapsFileName, colmap::ImageMapsText(maps), again);
  colmap::ImageMaps read_again;
  fuzz::Require(colmap::ReadImageMaps(again, base, &read_again).ok(), "written image maps read again");
  bool same = read_again.size() == maps.size();
  for (const auto& [id, map] : maps) {
    same = same && read_again.count(id) && read_again.at(id).model_from_original == map.model_from_original;
  }
  fuzz::Require(same, "image maps round trip");
  return 0;
}
