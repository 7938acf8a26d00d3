#include "plucker/formats/line_map.h"

#include "plucker/colmap/scene/model_checks.h"

namespace plucker {
namespace formats {

Status LineMapModel(const LineMapFile& file, const std::string& path, colmap::Reconstruction* model) {
  colmap::Reconstruction out;
  for (const LineMapSegment& s : file.segments) {
    if (!s.p1.allFinite() || !s.p2.allFinite()) {
      return Status::Error(path + ": segment " + std::to_string(s.id) + " has non-finite endpoints");
    }
    // The bound of the model readers (lines2D.txt, lines3D.txt): what is imported must read back.
    if (s.p1.cwiseAbs().maxCoeff() > colmap::kMaxModelCoordinate ||
        s.p2.cwiseAbs().maxCoeff() > colmap::kMaxModelCoordinate) {
      return Status::Error(path + ": segment " + std::to_string(s.id) + " has a coordinate beyond ±1e100");
    }
    if (s.p1 == s.p2) {
      return Status::Error(path + ": segment " + std::to_string(s.id) + " has coincident endpoints");
    }
    if (s.id == colmap::kInvalidLine3DId) {
      return Status::Error(path + ": segment id " + std::to_string(s.id) + " is reserved (it means \"no line\")");
    }
    colmap::Line3D line;
    line.line3D_id = s.id;
    line.p1 = s.p1;
    line.p2 = s.p2;
    line.line = PluckerLine::FromPoints(s.p1, s.p2).Normalized();
    // Endpoints so close, relative to their size, that their difference rounds to nothing.
    if (!line.line.UnitDirection().allFinite() || line.line.UnitDirection().norm() < 0.5) {
      return Status::Error(path + ": segment " + std::to_string(s.id) +
                           " is too short for its distance from the origin to have a direction");
    }
    line.error = s.error;
    if (!out.lines3D.emplace(s.id, line).second) {
      return Status::Error(path + ": LINE3D_ID " + std::to_string(s.id) + " appears twice");
    }
  }
  *model = std::move(out);
  return Status::Ok();
}

LineMapFile LineMapOf(const colmap::Reconstruction& model, bool with_points) {
  LineMapFile file;
  for (const auto& [id, line] : model.lines3D) {
    file.segments.push_back({id, line.p1, line.p2, static_cast<int>(line.track.size()), line.error});
  }
  if (with_points) {
    for (const auto& [id, point] : model.points3D) file.points.push_back(point.xyz);
  }
  return file;
}

}  // namespace formats
}  // namespace plucker
