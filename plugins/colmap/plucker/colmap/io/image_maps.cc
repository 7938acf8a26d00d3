#include "plucker/colmap/io/image_maps.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "plucker/colmap/io/atomic_file.h"

namespace plucker {
namespace colmap {

namespace {
constexpr const char* kFileName = "image_maps.txt";
}  // namespace

Status ReadImageMaps(const std::string& directory, ImageMaps* maps) {
  maps->clear();
  const std::string path = directory + "/" + kFileName;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Status::Ok();
  std::string contents;
  Status status = ReadWholeFile(path, &contents);
  if (!status.ok()) return status;
  std::istringstream in(contents);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    long long id = -1;
    ImageMap map;
    double a[6];
    if (!(fields >> id) || id < 0 || id > 0xffffffffLL) {
      return Status::Error(path + ":" + std::to_string(number) + ": IMAGE_ID must be a non-negative integer");
    }
    for (double& v : a) {
      if (!(fields >> v) || !std::isfinite(v)) {
        return Status::Error(path + ":" + std::to_string(number) + ": expected 6 finite numbers after IMAGE_ID");
      }
    }
    map.model_from_original << a[0], a[1], a[2], a[3], a[4], a[5];
    if (std::abs(map.model_from_original.leftCols<2>().determinant()) < 1e-12) {
      return Status::Error(path + ":" + std::to_string(number) + ": the map is not invertible");
    }
    if (!maps->emplace(static_cast<image_t>(id), map).second) {
      return Status::Error(path + ":" + std::to_string(number) + ": duplicate IMAGE_ID " + std::to_string(id));
    }
  }
  return Status::Ok();
}

Status WriteImageMaps(const std::string& directory, const ImageMaps& maps) {
  std::ostringstream out;
  out << "# Per image: the affine map from the original image's pixels to this model's pixels.\n"
         "# IMAGE_ID A11 A12 A13 A21 A22 A23   (model = [A11 A12; A21 A22] * original + (A13, A23))\n";
  char buffer[64];
  for (const auto& [id, map] : maps) {
    out << id;
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 3; ++c) {
        std::snprintf(buffer, sizeof(buffer), " %.17g", map.model_from_original(r, c));
        out << buffer;
      }
    }
    out << "\n";
  }
  return WriteFilesAtomically({{directory + "/" + kFileName, out.str()}});
}

}  // namespace colmap
}  // namespace plucker
