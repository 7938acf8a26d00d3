#include "plucker/model/model_line_outliers.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace model {

LineOutlierReport DropLineOutliers(double max_error_px, int min_views, colmap::Reconstruction* model) {
  LineOutlierReport report;
  for (auto& [key, segment] : model->segments2D) {
    if (segment.HasLine3D() && model->lines3D.count(segment.line3D_id) == 0)
      segment.line3D_id = colmap::kInvalidLine3DId;
  }
  for (const auto& [id, line] : model->lines3D) {
    std::set<colmap::image_t> images;
    std::vector<colmap::LineSegment2D*> kept;
    for (const colmap::LineTrackElement& element : line.track) {
      colmap::LineSegment2D& segment = model->segments2D.at({element.image_id, element.segment_id});
      const colmap::Image& image = model->images.at(element.image_id);
      const colmap::Camera& camera = model->cameras.at(image.camera_id);
      const Eigen::Vector3d l = ProjectLine(PinholeProjection(camera, image), line.line);
      const double error = std::max(std::abs(l.dot(ToPinholeImage(camera, segment.p1).homogeneous())),
                                    std::abs(l.dot(ToPinholeImage(camera, segment.p2).homogeneous())));
      if (!(error <= max_error_px)) {  // NaN too
        segment.line3D_id = colmap::kInvalidLine3DId;
        ++report.segments_dropped;
        continue;
      }
      kept.push_back(&segment);
      images.insert(element.image_id);
    }
    if (static_cast<int>(images.size()) < min_views && !kept.empty()) {
      ++report.tracks_dropped;
      report.segments_freed += static_cast<int>(kept.size());
      for (colmap::LineSegment2D* segment : kept) segment->line3D_id = colmap::kInvalidLine3DId;
    }
  }
  model->lines3D.clear();
  return report;
}

}  // namespace model
}  // namespace plucker
