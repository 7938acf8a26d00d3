#include "plucker/colmap/io/image_maps.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "plucker/colmap/io/atomic_file.h"

namespace plucker {
namespace colmap {

Status ReadImageMaps(const std::string& directory, ImageMaps* maps) {
  maps->clear();
  const std::string path = directory + "/" + kImageMapsFileName;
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
    std::string extra;
    if (fields >> extra) {
      return Status::Error(path + ":" + std::to_string(number) + ": unexpected field '" + extra.substr(0, 40) +
                           "' after the 6 numbers (IMAGE_ID A11 A12 A13 A21 A22 A23)");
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

Status ReadImageMaps(const std::string& directory, const Reconstruction& model, ImageMaps* maps) {
  Status status = ReadImageMaps(directory, maps);
  if (!status.ok()) return status;
  if (maps->empty()) return status;
  // Error path only: find the line of the first unknown id.
  for (const auto& [id, map] : *maps) {
    if (model.images.count(id) != 0) continue;
    std::string contents;
    const std::string path = directory + "/" + kImageMapsFileName;
    int line_number = 0;
    if (ReadWholeFile(path, &contents).ok()) {
      std::istringstream in(contents);
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::istringstream fields(line);
        long long row_id = -1;
        if (!line.empty() && line[0] != '#' && (fields >> row_id) && row_id == static_cast<long long>(id)) {
          line_number = n;
          break;
        }
      }
    }
    const image_t missing = id;  // `id` lives in a node of *maps: copied before they are cleared
    maps->clear();
    return Status::Error(path + ":" + std::to_string(line_number) + ": IMAGE_ID " + std::to_string(missing) +
                         " is not an image of the model");
  }
  return status;
}

std::string ImageMapsText(const ImageMaps& maps) {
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
  return out.str();
}

Status WriteImageMaps(const std::string& directory, const ImageMaps& maps) {
  return WriteFilesAtomically({{directory + "/" + kImageMapsFileName, ImageMapsText(maps)}});
}

}  // namespace colmap
}  // namespace plucker
