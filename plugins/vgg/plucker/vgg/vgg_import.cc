#include "plucker/vgg/vgg_import.h"

#include <Eigen/Dense>
#include <cmath>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/model/model_views.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker::vgg {

namespace {

// M = K·R with K upper triangular with positive diagonal and R orthogonal (RQ decomposition from a QR
// of the row-reversed transpose).
void RqDecomposition(const Eigen::Matrix3d& M, Eigen::Matrix3d* K, Eigen::Matrix3d* R) {
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(0, 2) = E(1, 1) = E(2, 0) = 1.0;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((E * M).transpose());
  const Eigen::Matrix3d Q = qr.householderQ();
  const Eigen::Matrix3d U = qr.matrixQR().triangularView<Eigen::Upper>();
  *K = E * U.transpose() * E;
  *R = E * Q.transpose();
  const Eigen::Vector3d signs = K->diagonal().array().sign();
  *K = *K * signs.asDiagonal();
  *R = signs.asDiagonal() * *R;
}

// Sign of w = (P·X)₃ over the reference points (or line endpoints): the side the scene is on.
double SceneSide(const Matrix34d& P, const VggDataset& data) {
  double votes = 0.0;
  for (const Eigen::Vector3d& X : data.reference_points) votes += (P.row(2) * X.homogeneous()) > 0.0 ? 1.0 : -1.0;
  for (const auto& s : data.reference_lines) {
    votes += (P.row(2) * s.head<3>().homogeneous()) > 0.0 ? 1.0 : -1.0;
    votes += (P.row(2) * s.tail<3>().homogeneous()) > 0.0 ? 1.0 : -1.0;
  }
  return votes >= 0.0 ? 1.0 : -1.0;
}

// VGG's pixel coordinates put the first pixel's centre at (0, 0); COLMAP's (and plucker's) at (0.5, 0.5).
// Shown by the data: on the model house, edges detected in the images (with the convention converted,
// plugins/opencv) lie 0.47 px right of and 0.41 px below VGG's segments (median over ~300 segments each
// way). So every 2D coordinate moves by +0.5 and every camera by the same translation of its image.
VggDataset ToColmapPixels(const VggDataset& vgg) {
  VggDataset data = vgg;
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = shift(1, 2) = kVggToColmapPixelShift;
  for (VggView& view : data.views) {
    view.P = shift * view.P;
    for (Eigen::Vector4d& s : view.segments) s += Eigen::Vector4d::Constant(kVggToColmapPixelShift);
    for (Eigen::Vector2d& c : view.corners) c += Eigen::Vector2d::Constant(kVggToColmapPixelShift);
  }
  return data;
}

}  // namespace

bool ImportVgg(const VggDataset& vgg, VggImport* out, std::string* error) {
  *out = VggImport();
  const VggDataset data = ToColmapPixels(vgg);
  const size_t num_views = data.views.size();
  // Per view: choose the sign of P that puts the scene in front (w > 0); the cameras are mirrored when
  // det M < 0 then, and that must hold for all views alike.
  std::vector<Matrix34d> cameras(num_views);
  int mirrored = 0;
  int first_mirrored = -1;
  int first_proper = -1;
  for (size_t v = 0; v < num_views; ++v) {
    const VggView& view = data.views[v];
    const std::string name = view.camera_file.empty() ? "view " + std::to_string(v) : view.camera_file;
    const double m_norm = view.P.leftCols<3>().norm();
    if (!view.P.allFinite() || !(std::abs(view.P.leftCols<3>().determinant()) > 1e-12 * m_norm * m_norm * m_norm)) {
      *error = name + ": the camera matrix is not finite or its left 3x3 block is singular: not a finite camera";
      return false;
    }
    if (!(view.width >= 1.0 && view.height >= 1.0 && view.width <= 1e9 && view.height <= 1e9)) {
      *error = name + ": image size " + std::to_string(view.width) + " x " + std::to_string(view.height) +
               " is not a positive number of pixels";
      return false;
    }
    cameras[v] = SceneSide(view.P, data) * view.P;
    if (cameras[v].leftCols<3>().determinant() < 0.0) {
      ++mirrored;
      if (first_mirrored < 0) first_mirrored = static_cast<int>(v);
    } else if (first_proper < 0) {
      first_proper = static_cast<int>(v);
    }
  }
  if (mirrored != 0 && mirrored != static_cast<int>(num_views)) {
    *error = "VGG cameras disagree on handedness (" + std::to_string(mirrored) + " of " + std::to_string(num_views) +
             " mirrored, e.g. " + data.views[first_mirrored].camera_file + " is and " +
             data.views[first_proper].camera_file +
             " is not, with the scene in front of both): not a consistent Euclidean reconstruction";
    return false;
  }
  out->mirrored_world = mirrored != 0;
  const Eigen::Vector3d mirror = out->mirrored_world ? Eigen::Vector3d(1, 1, -1) : Eigen::Vector3d(1, 1, 1);
  auto to_world = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d { return mirror.cwiseProduct(x); };

  colmap::Reconstruction& ref = out->reference;
  for (size_t v = 0; v < num_views; ++v) {
    Matrix34d P = cameras[v];
    P.leftCols<3>() = P.leftCols<3>() * mirror.asDiagonal();  // P·D (D is its own inverse)
    Eigen::Matrix3d K, R;
    RqDecomposition(P.leftCols<3>(), &K, &R);
    const double lambda = K(2, 2);
    K /= lambda;
    const double skew_over_fy = K(0, 1) / K(1, 1);
    out->skew_over_fy.push_back(skew_over_fy);
    colmap::ImageMap map;
    map.model_from_original << 1.0, -skew_over_fy, 0.0, 0.0, 1.0, 0.0;
    out->image_maps[static_cast<colmap::image_t>(v + 1)] = map;
    const colmap::camera_t id = static_cast<colmap::camera_t>(v + 1);
    if (!K.allFinite() || !R.allFinite() || !(K(0, 0) > 0.0 && K(1, 1) > 0.0) || !P.col(3).allFinite()) {
      *error = data.views[v].camera_file + ": the camera does not decompose into finite intrinsics and pose";
      return false;
    }
    colmap::Camera camera;
    camera.camera_id = id;
    camera.model_id = colmap::CameraModelNameToId("PINHOLE");
    camera.width = static_cast<uint64_t>(data.views[v].width);
    camera.height = static_cast<uint64_t>(data.views[v].height);
    camera.params = {K(0, 0), K(1, 1), K(0, 2) - skew_over_fy * K(1, 2), K(1, 2)};
    ref.cameras[id] = camera;
    colmap::Image image;
    image.image_id = id;
    image.camera_id = id;
    image.name = data.views[v].image_name;
    image.cam_from_world.rotation = Eigen::Quaterniond(R);
    image.cam_from_world.translation = K.inverse() * P.col(3) / lambda;
    if (!image.cam_from_world.translation.allFinite() || !image.cam_from_world.rotation.coeffs().allFinite()) {
      *error = data.views[v].camera_file + ": the camera does not decompose into finite intrinsics and pose";
      return false;
    }
    ref.images[id] = image;
  }
  auto unskew = [&](size_t v, double x, double y) { return Eigen::Vector2d(x - out->skew_over_fy[v] * y, y); };

  // Line tracks: LINE3D_ID = row + 1; rows seen in fewer than two views stay out of every track. VGG
  // lets one 2D segment belong to several tracks (collinear 3D lines); a plucker segment names one
  // line, so such a segment is duplicated under a new SEGMENT_ID (after the view's own rows) for each
  // further track, and every track keeps all its observations.
  std::vector<std::vector<colmap::line3D_t>> owner(num_views);
  std::vector<std::vector<std::pair<int, colmap::line3D_t>>> copies(num_views);  // (source row, line)
  for (size_t v = 0; v < num_views; ++v) owner[v].assign(data.views[v].segments.size(), colmap::kInvalidLine3DId);
  for (size_t r = 0; r < data.line_tracks.size(); ++r) {
    int seen = 0;
    for (int id : data.line_tracks[r]) seen += id >= 0;
    if (seen < 2) continue;
    for (size_t v = 0; v < num_views; ++v) {
      const int id = data.line_tracks[r][v];
      if (id < 0) continue;
      if (owner[v][id] == colmap::kInvalidLine3DId) {
        owner[v][id] = r + 1;
      } else {
        copies[v].push_back({id, r + 1});
      }
    }
  }
  for (size_t v = 0; v < num_views; ++v) {
    const colmap::image_t image_id = static_cast<colmap::image_t>(v + 1);
    auto add = [&](int source, colmap::segment_t segment_id, colmap::line3D_t line_id) {
      const Eigen::Vector4d& seg = data.views[v].segments[source];
      colmap::LineSegment2D segment;
      segment.image_id = image_id;
      segment.segment_id = segment_id;
      segment.p1 = unskew(v, seg(0), seg(1));
      segment.p2 = unskew(v, seg(2), seg(3));
      segment.line3D_id = line_id;
      ref.segments2D[{image_id, segment_id}] = segment;
    };
    const size_t rows = data.views[v].segments.size();
    for (size_t s = 0; s < rows; ++s) add(static_cast<int>(s), static_cast<colmap::segment_t>(s), owner[v][s]);
    for (size_t c = 0; c < copies[v].size(); ++c) {
      add(copies[v][c].first, static_cast<colmap::segment_t>(rows + c), copies[v][c].second);
    }
  }
  // Reference lines: VGG's segments for every track that has segments here.
  if (data.reference_lines.size() == data.line_tracks.size()) {
    for (const auto& [key, segment] : ref.segments2D) {
      if (!segment.HasLine3D()) continue;
      colmap::Line3D& line = ref.lines3D[segment.line3D_id];
      line.line3D_id = segment.line3D_id;
      line.track.push_back({key.first, key.second});
    }
    for (auto& [line_id, line] : ref.lines3D) {
      const auto& s = data.reference_lines[line_id - 1];
      line.p1 = to_world(s.head<3>());
      line.p2 = to_world(s.tail<3>());
      line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
      if (!line.line.IsFinite() || !(line.line.direction().norm() > 0.0)) {
        *error = "reference line " + std::to_string(line_id) + " (row " + std::to_string(line_id) +
                 " of the l3d file): its endpoints coincide or are out of range";
        return false;
      }
      std::vector<LineObservation> views;
      std::string message;
      if (model::LineTrackObservations(ref, line, &views, &message))
        line.error = model::FitLineToTrack(views, line.line).mean_error_px;
    }
  }

  // Points: corners as keypoints; tracks with ≥ 2 views become points (POINT3D_ID = row + 1).
  for (size_t v = 0; v < num_views; ++v) {
    for (const Eigen::Vector2d& c : data.views[v].corners) {
      ref.images[v + 1].points2D.push_back({unskew(v, c.x(), c.y()), colmap::kInvalidPoint3DId});
    }
  }
  out->input = ref;  // same cameras, poses and observations; the 3D structure differs below
  out->input.lines3D.clear();
  const PointTriangulator dlt = FindPointTriangulator("dlt");
  for (size_t r = 0; r < data.point_tracks.size(); ++r) {
    const colmap::point3D_t pid = r + 1;
    colmap::Point3D point;
    point.point3D_id = pid;
    std::vector<PointObservation> views;
    for (size_t v = 0; v < num_views; ++v) {
      const int id = data.point_tracks[r][v];
      if (id < 0) continue;
      if (id >= static_cast<int>(data.views[v].corners.size())) {
        *error = (data.point_tracks_file.empty() ? std::string("nview-corners") : data.point_tracks_file) + ": row " +
                 std::to_string(r + 1) + ": corner " + std::to_string(id) + " of view " + std::to_string(v) +
                 " does not exist";
        return false;
      }
      if (ref.images[v + 1].points2D[id].HasPoint3D()) {
        out->warnings.push_back("point track " + std::to_string(pid) + ": corner " + std::to_string(id) + " of view " +
                                std::to_string(v) + " already belongs to another track; left there");
        continue;
      }
      point.track.push_back({static_cast<colmap::image_t>(v + 1), static_cast<colmap::point2D_t>(id)});
      PointObservation obs;
      const colmap::Image& image = ref.images[v + 1];
      obs.P = model::PinholeProjection(ref.cameras[image.camera_id], image);
      obs.width = static_cast<double>(ref.cameras[image.camera_id].width);
      obs.height = static_cast<double>(ref.cameras[image.camera_id].height);
      obs.point = image.points2D[id].xy;
      obs.image_id = static_cast<int>(v + 1);
      views.push_back(obs);
    }
    if (point.track.size() < 2) continue;
    const PointTriangulation initial = dlt(views);
    if (!initial.has_point()) {
      out->warnings.push_back("point track " + std::to_string(pid) + ": " + initial.message + "; skipped");
      continue;
    }
    for (const colmap::TrackElement& e : point.track) {
      ref.images[e.image_id].points2D[e.point2D_idx].point3D_id = pid;
      out->input.images[e.image_id].points2D[e.point2D_idx].point3D_id = pid;
    }
    point.xyz = initial.point;
    out->input.points3D[pid] = point;
    if (r < data.reference_points.size()) {
      point.xyz = to_world(data.reference_points[r]);
      ref.points3D[pid] = point;
    }
  }
  // A reference without a point for some track would break the keypoint ↔ track agreement.
  for (auto& [id, image] : ref.images) {
    for (colmap::Point2D& p : image.points2D) {
      if (p.HasPoint3D() && ref.points3D.count(p.point3D_id) == 0) p.point3D_id = colmap::kInvalidPoint3DId;
    }
  }
  return true;
}

}  // namespace plucker::vgg
