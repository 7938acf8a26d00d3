#include "plucker/evaluation/segment_transfer.h"

#include <map>

namespace plucker {
namespace evaluation {

Status TransferTracksByImageName(const colmap::Reconstruction& reference, const colmap::ImageMaps& reference_maps,
                                 const colmap::Reconstruction& estimate, const colmap::LineMatches* matches,
                                 colmap::Reconstruction* transferred, colmap::LineMatches* transferred_matches) {
  std::map<std::string, colmap::image_t> by_name;
  for (const auto& [id, image] : reference.images) by_name[image.name] = id;
  std::map<colmap::image_t, colmap::image_t> reference_id;
  for (const auto& [id, image] : estimate.images) {
    const auto found = by_name.find(image.name);
    if (found == by_name.end())
      return Status::Error("estimate image " + std::to_string(id) + " (" + image.name +
                           ") has no image of that name in the reference");
    reference_id[id] = found->second;
  }
  colmap::Reconstruction out;
  out.cameras = reference.cameras;
  out.images = reference.images;
  for (auto& [id, image] : out.images) image.points2D.clear();
  for (const auto& [key, segment] : estimate.segments2D) {
    const auto image = reference_id.find(key.first);
    if (image == reference_id.end())
      return Status::Error("segment " + std::to_string(key.second) + " names image " + std::to_string(key.first) +
                           ", which the estimate does not hold");
    colmap::LineSegment2D s = segment;
    s.image_id = image->second;
    const auto map = reference_maps.find(s.image_id);
    if (map != reference_maps.end()) {
      const Eigen::Matrix<double, 2, 3>& A = map->second.model_from_original;
      s.p1 = A.leftCols<2>() * segment.p1 + A.col(2);
      s.p2 = A.leftCols<2>() * segment.p2 + A.col(2);
    }
    out.segments2D[{s.image_id, s.segment_id}] = s;
  }
  if (matches && transferred_matches) {
    transferred_matches->clear();
    for (colmap::LineMatch m : *matches) {
      const auto i1 = reference_id.find(m.image_id1), i2 = reference_id.find(m.image_id2);
      if (i1 == reference_id.end() || i2 == reference_id.end())
        return Status::Error("a line match names image " +
                             std::to_string(i1 == reference_id.end() ? m.image_id1 : m.image_id2) +
                             ", which the estimate does not hold");
      m.image_id1 = i1->second;
      m.image_id2 = i2->second;
      transferred_matches->push_back(m);
    }
  }
  *transferred = std::move(out);
  return Status::Ok();
}

}  // namespace evaluation
}  // namespace plucker
