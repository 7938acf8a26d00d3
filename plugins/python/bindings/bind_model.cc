// plucker.Reconstruction and its elements (Camera, Rigid3d, Image, Point2D, Point3D, LineSegment2D,
// Line3D), model files, and the model as arrays. The maps are views (nanobind's bind_map): changing an
// element through them changes the model.
#include "opaque_types.h"  // first: see there

#include <filesystem>

#include <nanobind/eigen/dense.h>
#include <nanobind/make_iterator.h>
#include <nanobind/stl/bind_map.h>
#include <nanobind/stl/bind_vector.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <sstream>

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/model_views.h"

namespace plucker::python {

namespace {

using namespace nb::literals;
using colmap::Camera;
using colmap::Image;
using colmap::Line3D;
using colmap::LineSegment2D;
using colmap::LineTrackElement;
using colmap::Point2D;
using colmap::Point3D;
using colmap::Reconstruction;
using colmap::Rigid3d;
using colmap::TrackElement;

int ModelIdOrRaise(const std::string& name) {
  const int id = colmap::CameraModelNameToId(name);
  if (!colmap::CameraModelExists(id)) {
    std::string names;
    for (int known : colmap::CameraModelIds())
      names += (names.empty() ? "" : ", ") + colmap::CameraModelIdToName(known);
    throw nb::value_error(("model: unknown camera model '" + name + "' (" + names + ")").c_str());
  }
  return id;
}

std::vector<double> ParamsFrom(const ArrayLike& params) {
  const ArrayIn& array = params.array;
  if (array.ndim() != 1) throw nb::value_error(("params: expected shape (P,), got " + ShapeString(array)).c_str());
  return std::vector<double>(array.data(), array.data() + array.shape(0));
}

void CheckCamera(const Camera& camera) {
  if (!camera.HasValidParams()) {
    throw nb::value_error(("camera " + std::to_string(camera.camera_id) + ": model " + camera.ModelName() + " needs " +
                           std::to_string(colmap::CameraModelNumParams(camera.model_id)) + " parameters (" +
                           colmap::CameraModelParamsInfo(camera.model_id) + "), it has " +
                           std::to_string(camera.params.size()))
                              .c_str());
  }
}

void BindCamera(nb::module_& m) {
  nb::class_<Camera>(m, "Camera", R"doc(
A camera's intrinsics as in COLMAP's cameras.txt (the 11 models of COLMAP 3.8, same ids, names,
parameter orders and formulas). Pixels have COLMAP's convention: origin at the upper-left corner of the
image, first pixel centre at (0.5, 0.5). The camera frame has x right, y down, z forward.)doc")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Camera* self, colmap::camera_t camera_id, const std::string& model, uint64_t width, uint64_t height,
             const ArrayLike& params) {
            new (self) Camera();
            self->camera_id = camera_id;
            self->model_id = ModelIdOrRaise(model);
            self->width = width;
            self->height = height;
            self->params = ParamsFrom(params);
            CheckCamera(*self);
          },
          "camera_id"_a, "model"_a, "width"_a, "height"_a, "params"_a)
      .def_rw("camera_id", &Camera::camera_id)
      .def_prop_rw(
          "model", &Camera::ModelName,
          [](Camera& camera, const std::string& name) { camera.model_id = ModelIdOrRaise(name); },
          "The model name, e.g. \"PINHOLE\", \"SIMPLE_RADIAL\", \"OPENCV\".")
      .def_rw("width", &Camera::width, "pixels")
      .def_rw("height", &Camera::height, "pixels")
      .def_prop_rw(
          "params", [](const Camera& camera) { return VectorToArray(camera.params); },
          [](Camera& camera, const ArrayLike& params) { camera.params = ParamsFrom(params); },
          nb::for_getter(nb::rv_policy::move),
          "The model's parameters (P,), in the order of params_info (a copy: assign to change).")
      .def_prop_ro("params_info", [](const Camera& camera) { return colmap::CameraModelParamsInfo(camera.model_id); })
      .def(
          "calibration_matrix",
          [](const Camera& camera) {
            CheckCamera(camera);
            return camera.CalibrationMatrix();
          },
          "K = [fx 0 cx; 0 fy cy; 0 0 1], the pinhole part of the model (3, 3).")
      .def(
          "img_from_cam",
          [](const Camera& camera, const ArrayLike& points_in) {
            CheckCamera(camera);
            const ArrayIn& points = points_in.array;
            CheckShape(points, "points", {-1, 3}, "(N, 3)");
            double* out = nullptr;
            ArrayOut<double> pixels = NewArray<double>({points.shape(0), 2}, &out);
            for (size_t i = 0; i < points.shape(0); ++i) {
              Eigen::Map<Eigen::Vector2d>(out + 2 * i) = camera.ImgFromCam(Vector3At(points, i));
            }
            return pixels;
          },
          "points"_a, "Projects camera-frame points (N, 3) to pixels (N, 2) through the full model.")
      .def(
          "cam_from_img",
          [](const Camera& camera, const ArrayLike& pixels_in) {
            CheckCamera(camera);
            const ArrayIn& pixels = pixels_in.array;
            CheckShape(pixels, "pixels", {-1, 2}, "(N, 2)");
            double* out = nullptr;
            ArrayOut<double> rays = NewArray<double>({pixels.shape(0), 3}, &out);
            for (size_t i = 0; i < pixels.shape(0); ++i) {
              Eigen::Map<Eigen::Vector3d>(out + 3 * i) = camera.CamFromImg(Vector2At(pixels, i));
            }
            return rays;
          },
          "pixels"_a, "Unprojects pixels (N, 2) to the normalised plane (N, 3) with z = 1.")
      .def("__eq__", [](const Camera& a, const Camera& b) { return a == b; })
      .def("__repr__", [](const Camera& c) {
        return "Camera(camera_id=" + std::to_string(c.camera_id) + ", model='" + c.ModelName() +
               "', width=" + std::to_string(c.width) + ", height=" + std::to_string(c.height) + ")";
      });
  m.def(
      "camera_model_names",
      [] {
        std::vector<std::string> names;
        for (int id : colmap::CameraModelIds()) names.push_back(colmap::CameraModelIdToName(id));
        return names;
      },
      "The camera model names Camera.model accepts.");
}

Eigen::Vector4d RotationWxyz(const Rigid3d& pose) {
  const Eigen::Quaterniond& q = pose.rotation;
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}
void SetRotationWxyz(Rigid3d& pose, const ArrayLike& wxyz) {
  const Eigen::Vector4d q = FixedVector<4>(wxyz, "rotation");
  pose.rotation = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
}

void BindPose(nb::module_& m) {
  nb::class_<Rigid3d>(m, "Rigid3d", R"doc(
A rigid transform named by its frames, COLMAP's way: an image's cam_from_world maps world points into
the camera frame, X_cam = R·X_world + t. The rotation is the quaternion (w, x, y, z) — COLMAP's order —
stored as given (not re-normalised) so that models round-trip bit for bit.)doc")
      .def(
          "__init__",
          [](Rigid3d* self, const ArrayLike& rotation, const ArrayLike& translation) {
            new (self) Rigid3d();
            SetRotationWxyz(*self, rotation);
            self->translation = FixedVector<3>(translation, "translation");
          },
          "rotation"_a, "translation"_a, "From a quaternion (w, x, y, z) and a translation (3,).")
      .def(nb::init<>(), "The identity.")
      .def_prop_rw("rotation", &RotationWxyz, &SetRotationWxyz,
                   "The quaternion (w, x, y, z) as an array (4,) (a copy).")
      .def_rw("translation", &Rigid3d::translation, "t (3,)")
      .def("rotation_matrix", &Rigid3d::RotationMatrix, "R (3, 3), from the normalised quaternion.")
      .def(
          "matrix",
          [](const Rigid3d& pose) -> Eigen::Matrix<double, 3, 4> {
            Eigen::Matrix<double, 3, 4> Rt;
            Rt << pose.RotationMatrix(), pose.translation;
            return Rt;
          },
          "[R | t] (3, 4).")
      .def("__eq__", [](const Rigid3d& a, const Rigid3d& b) { return a == b; })
      .def("__repr__", [](const Rigid3d& pose) {
        std::ostringstream out;
        out.precision(17);
        const Eigen::Vector4d q = RotationWxyz(pose);
        out << "Rigid3d(rotation=[" << q(0) << ", " << q(1) << ", " << q(2) << ", " << q(3) << "], translation=["
            << pose.translation(0) << ", " << pose.translation(1) << ", " << pose.translation(2) << "])";
        return out.str();
      });
}

void BindImage(nb::module_& m) {
  nb::class_<Point2D>(m, "Point2D",
                      "A keypoint of an image: .xy in pixels and the id of its 3D point (INVALID_POINT3D_ID for none).")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Point2D* self, const ArrayLike& xy, colmap::point3D_t point3D_id) {
            new (self) Point2D{FixedVector<2>(xy, "xy"), point3D_id};
          },
          "xy"_a, "point3D_id"_a = colmap::kInvalidPoint3DId)
      .def_rw("xy", &Point2D::xy, "pixels (2,) (a copy: assign the whole array to change it)")
      .def_rw("point3D_id", &Point2D::point3D_id)
      .def_prop_ro("has_point3D", &Point2D::HasPoint3D)
      .def("__eq__", [](const Point2D& a, const Point2D& b) { return a == b; });
  nb::bind_vector<std::vector<Point2D>, nb::rv_policy::reference_internal>(m, "Points2D");

  nb::class_<Image>(m, "Image", "A registered image as in COLMAP's images.txt: its pose cam_from_world and keypoints.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Image* self, colmap::image_t image_id, const std::string& name, colmap::camera_t camera_id,
             const Rigid3d& cam_from_world) {
            new (self) Image();
            self->image_id = image_id;
            self->name = name;
            self->camera_id = camera_id;
            self->cam_from_world = cam_from_world;
          },
          "image_id"_a, "name"_a, "camera_id"_a, "cam_from_world"_a = Rigid3d())
      .def_rw("image_id", &Image::image_id)
      .def_rw("name", &Image::name, "File name (no whitespace: the text format separates fields by spaces).")
      .def_rw("camera_id", &Image::camera_id)
      .def_rw("cam_from_world", &Image::cam_from_world)
      .def_rw("points2D", &Image::points2D, "The keypoints (a list-like view).")
      .def("projection_center", &Image::ProjectionCenter, "The camera centre in world coordinates, −Rᵀt (3,).")
      .def_prop_ro(
          "points2D_xy",
          [](const Image& image) {
            double* out = nullptr;
            ArrayOut<double> xy = NewArray<double>({image.points2D.size(), 2}, &out);
            for (size_t i = 0; i < image.points2D.size(); ++i)
              Eigen::Map<Eigen::Vector2d>(out + 2 * i) = image.points2D[i].xy;
            return xy;
          },
          nb::rv_policy::move, "The keypoints' pixels (K, 2) (a copy).")
      .def_prop_ro(
          "point3D_ids",
          [](const Image& image) {
            std::vector<uint64_t> ids;
            for (const Point2D& p : image.points2D) ids.push_back(p.point3D_id);
            return VectorToArray(ids);
          },
          nb::rv_policy::move, "The keypoints' 3D point ids (K,) uint64 (a copy).")
      .def("__eq__", [](const Image& a, const Image& b) { return a == b; })
      .def("__repr__", [](const Image& image) {
        return "Image(image_id=" + std::to_string(image.image_id) + ", name='" + image.name +
               "', camera_id=" + std::to_string(image.camera_id) +
               ", points2D=" + std::to_string(image.points2D.size()) + ")";
      });
}

void BindStructure(nb::module_& m) {
  nb::class_<TrackElement>(m, "TrackElement", "One observation of a 3D point: keypoint point2D_idx of image image_id.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](TrackElement* self, colmap::image_t image_id, colmap::point2D_t idx) {
            new (self) TrackElement{image_id, idx};
          },
          "image_id"_a, "point2D_idx"_a)
      .def_rw("image_id", &TrackElement::image_id)
      .def_rw("point2D_idx", &TrackElement::point2D_idx)
      .def("__eq__", [](const TrackElement& a, const TrackElement& b) { return a == b; });
  nb::bind_vector<std::vector<TrackElement>, nb::rv_policy::reference_internal>(m, "Track");

  nb::class_<Point3D>(m, "Point3D", "A triangulated point as in COLMAP's points3D.txt (world frame).")
      .def(nb::init<>())
      .def_rw("point3D_id", &Point3D::point3D_id)
      .def_rw("xyz", &Point3D::xyz, "world coordinates (3,) (a copy: assign the whole array to change it)")
      .def_rw("rgb", &Point3D::rgb, "colour (3,) uint8")
      .def_rw("error", &Point3D::error, "mean reprojection error, pixels (−1: not computed)")
      .def_rw("track", &Point3D::track)
      .def("__eq__", [](const Point3D& a, const Point3D& b) { return a == b; });

  nb::class_<LineSegment2D>(m, "LineSegment2D", R"doc(
A detected 2D segment (a row of lines2D.txt): endpoints p1, p2 in pixels (COLMAP's convention) and the
id of the 3D line whose track it belongs to (INVALID_LINE3D_ID for none).)doc")
      .def(nb::init<>())
      .def(
          "__init__",
          [](LineSegment2D* self, colmap::image_t image_id, colmap::segment_t segment_id, const ArrayLike& p1,
             const ArrayLike& p2, colmap::line3D_t line3D_id) {
            new (self)
                LineSegment2D{image_id, segment_id, FixedVector<2>(p1, "p1"), FixedVector<2>(p2, "p2"), line3D_id, {}};
          },
          "image_id"_a, "segment_id"_a, "p1"_a, "p2"_a, "line3D_id"_a = colmap::kInvalidLine3DId)
      .def_rw("image_id", &LineSegment2D::image_id)
      .def_rw("segment_id", &LineSegment2D::segment_id)
      .def_rw("p1", &LineSegment2D::p1, "pixels (2,)")
      .def_rw("p2", &LineSegment2D::p2, "pixels (2,)")
      .def_rw("line3D_id", &LineSegment2D::line3D_id)
      .def_prop_rw(
          "samples",
          [](const LineSegment2D& s) {
            double* out = nullptr;
            ArrayOut<double> array = NewArray<double>({s.samples.size(), 2}, &out);
            for (size_t k = 0; k < s.samples.size(); ++k) {
              out[2 * k] = s.samples[k].x();
              out[2 * k + 1] = s.samples[k].y();
            }
            return array;
          },
          [](LineSegment2D& s, const ArrayLike& samples) {
            const ArrayIn& array = samples.array;
            CheckShape(array, "samples", {-1, 2}, "(N, 2)");
            CheckFinite(array, "samples");
            s.samples.resize(array.shape(0));
            for (size_t k = 0; k < s.samples.size(); ++k) s.samples[k] = Vector2At(array, k);
          },
          nb::for_getter(nb::rv_policy::move),
          "(N, 2) pixels: points of the segment's edge strictly between p1 and p2, in order from p1 (edge "
          "samples, lines2D_samples.txt; a copy: assign the whole array to change them)")
      .def_prop_ro("has_line3D", &LineSegment2D::HasLine3D)
      .def("__eq__", [](const LineSegment2D& a, const LineSegment2D& b) { return a == b; });

  nb::class_<LineTrackElement>(m, "LineTrackElement",
                               "One observation of a 3D line: segment segment_id of image image_id.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](LineTrackElement* self, colmap::image_t image_id, colmap::segment_t segment_id) {
            new (self) LineTrackElement{image_id, segment_id};
          },
          "image_id"_a, "segment_id"_a)
      .def_rw("image_id", &LineTrackElement::image_id)
      .def_rw("segment_id", &LineTrackElement::segment_id)
      .def("__eq__", [](const LineTrackElement& a, const LineTrackElement& b) { return a == b; });
  nb::bind_vector<std::vector<LineTrackElement>, nb::rv_policy::reference_internal>(m, "LineTrack");

  nb::class_<Line3D>(m, "Line3D", R"doc(
A triangulated 3D line (a row of lines3D.txt), world frame: .line the unit-norm Plücker coordinates
(m; d), .p1/.p2 the endpoints of the observed 3D extent, .error the mean endpoint-to-line reprojection
distance over the track in pixels (pinhole image), .track its segments.)doc")
      .def(nb::init<>())
      .def_rw("line3D_id", &Line3D::line3D_id)
      .def_rw("line", &Line3D::line)
      .def_rw("p1", &Line3D::p1, "world (3,)")
      .def_rw("p2", &Line3D::p2, "world (3,)")
      .def_rw("error", &Line3D::error, "pixels")
      .def_rw("track", &Line3D::track)
      .def("__eq__", [](const Line3D& a, const Line3D& b) { return a == b; });

  m.attr("INVALID_POINT3D_ID") = colmap::kInvalidPoint3DId;
  m.attr("INVALID_LINE3D_ID") = colmap::kInvalidLine3DId;
}

// One row per element of `map`, of shape `row` (empty: a scalar per element), filled by value(element, out).
template <typename Map, typename Value>
ArrayOut<double> Rows(const Map& map, std::vector<size_t> row, Value value) {
  size_t width = 1;
  for (size_t extent : row) width *= extent;
  row.insert(row.begin(), map.size());
  double* out = nullptr;
  ArrayOut<double> array = row.size() == 1   ? NewArray<double>({row[0]}, &out)
                           : row.size() == 2 ? NewArray<double>({row[0], row[1]}, &out)
                                             : NewArray<double>({row[0], row[1], row[2]}, &out);
  size_t i = 0;
  for (const auto& [id, element] : map) value(element, out + width * i++);
  return array;
}

template <typename Map>
ArrayOut<uint64_t> Ids(const Map& map) {
  std::vector<uint64_t> ids;
  for (const auto& entry : map) ids.push_back(entry.first);
  return VectorToArray(ids);
}

colmap::ModelFormat FormatOrRaise(const std::string& name) {
  colmap::ModelFormat format;
  if (!colmap::ParseModelFormat(name, &format)) {
    throw nb::value_error(("format: expected \"txt\" or \"bin\", got '" + name + "'").c_str());
  }
  return format;
}

void BindReconstruction(nb::module_& m) {
  nb::bind_map<std::map<colmap::camera_t, Camera>, nb::rv_policy::reference_internal>(m, "CameraMap");
  nb::bind_map<std::map<colmap::image_t, Image>, nb::rv_policy::reference_internal>(m, "ImageMap");
  nb::bind_map<std::map<colmap::point3D_t, Point3D>, nb::rv_policy::reference_internal>(m, "Point3DMap");
  nb::bind_map<std::map<std::pair<colmap::image_t, colmap::segment_t>, LineSegment2D>,
               nb::rv_policy::reference_internal>(m, "Segment2DMap");
  nb::bind_map<std::map<colmap::line3D_t, Line3D>, nb::rv_policy::reference_internal>(m, "Line3DMap");

  nb::class_<Reconstruction>(m, "Reconstruction", R"doc(
A plucker model: a COLMAP sparse model (cameras, images, points3D) plus 2D line segments and 3D lines,
as dict-like maps keyed by id (segments2D by (image_id, segment_id)), in ascending id order. The maps and
their elements are views: changing them changes the model. Every element's own id must equal its key
(validate() checks this and what the files require).

Files: a model directory holds cameras, images, points3D (.txt or .bin, COLMAP 3.8's layouts) and
lines2D.txt / lines3D.txt beside them; a LINE3D_ID without a lines3D row is a track to triangulate.)doc")
      .def(nb::init<>())
      .def_static(
          "read",
          [](const std::filesystem::path& path) {
            Reconstruction model;
            Status status = Status::Ok();
            {
              nb::gil_scoped_release release;
              status = colmap::ReadModel(path.string(), &model);
            }
            ThrowIfError(status);
            return model;
          },
          "path"_a,
          "Reads a model directory (binary files when all three are present, else text; line files optional). "
          "ModelError names the file and line (or byte offset) at fault. Reads only.")
      .def(
          "write",
          [](const Reconstruction& model, const std::filesystem::path& path, const std::string& format) {
            const colmap::ModelFormat model_format = FormatOrRaise(format);
            Status status = Status::Ok();
            {
              nb::gil_scoped_release release;
              status = colmap::WriteModel(path.string(), model, model_format);
            }
            ThrowIfError(status);
          },
          "path"_a, "format"_a = "txt",
          "Validates, then writes the model to directory `path` (created if needed) as \"txt\" or \"bin\" through "
          "temporary files renamed into place; deletes stale files of the other format and COLMAP 4's rigs/frames. "
          "ModelError if the model is invalid or a file cannot be written.")
      .def(
          "validate", [](const Reconstruction& model) { ThrowIfError(colmap::ValidateReconstruction(model)); },
          "Raises ModelError naming the first element that the files could not hold (ids, tracks, NaN, ...).")
      .def_rw("cameras", &Reconstruction::cameras)
      .def_rw("images", &Reconstruction::images)
      .def_rw("points3D", &Reconstruction::points3D)
      .def_rw("segments2D", &Reconstruction::segments2D)
      .def_rw("lines3D", &Reconstruction::lines3D)
      .def(
          "copy", [](const Reconstruction& model) { return Reconstruction(model); }, "A deep copy.")
      .def("__copy__", [](const Reconstruction& model) { return Reconstruction(model); })
      .def(
          "__deepcopy__", [](const Reconstruction& model, nb::handle) { return Reconstruction(model); }, "memo"_a)
      .def(
          "__eq__", [](const Reconstruction& a, const Reconstruction& b) { return a == b; },
          "Every camera, image, point, segment and line equal, bit for bit.")
      .def("__repr__",
           [](const Reconstruction& r) {
             return "Reconstruction(cameras=" + std::to_string(r.cameras.size()) +
                    ", images=" + std::to_string(r.images.size()) + ", points3D=" + std::to_string(r.points3D.size()) +
                    ", segments2D=" + std::to_string(r.segments2D.size()) +
                    ", lines3D=" + std::to_string(r.lines3D.size()) + ")";
           })
      // Arrays, in ascending id order.
      .def(
          "image_ids", [](const Reconstruction& r) { return Ids(r.images); }, "(N,) uint64")
      .def(
          "projection_matrices",
          [](const Reconstruction& r) {
            for (const auto& [id, image] : r.images) {
              auto camera = r.cameras.find(image.camera_id);
              if (camera == r.cameras.end()) {
                throw ModelError("image " + std::to_string(id) + ": camera " + std::to_string(image.camera_id) +
                                 " is not in the model");
              }
              CheckCamera(camera->second);
            }
            return Rows(r.images, {3, 4}, [&r](const Image& image, double* out) {
              Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>{out} =
                  model::PinholeProjection(r.cameras.at(image.camera_id), image);
            });
          },
          "(N, 3, 4) P = K·[R | t] per image, K the pinhole part of its camera: for distorted cameras P maps to the "
          "pinhole image (see line_track_views).")
      .def(
          "point3D_ids", [](const Reconstruction& r) { return Ids(r.points3D); }, "(N,) uint64")
      .def(
          "points3D_xyz",
          [](const Reconstruction& r) {
            return Rows(r.points3D, {3},
                        [](const Point3D& p, double* out) { Eigen::Map<Eigen::Vector3d>{out} = p.xyz; });
          },
          "(N, 3) world")
      .def(
          "points3D_error",
          [](const Reconstruction& r) {
            return Rows(r.points3D, {}, [](const Point3D& p, double* out) { *out = p.error; });
          },
          "(N,) pixels")
      .def(
          "line3D_ids", [](const Reconstruction& r) { return Ids(r.lines3D); }, "(N,) uint64")
      .def(
          "lines3D_coords",
          [](const Reconstruction& r) {
            return Rows(r.lines3D, {6},
                        [](const Line3D& l, double* out) { Eigen::Map<Vector6d>{out} = l.line.coords(); });
          },
          "(N, 6) unit Plücker (m; d)")
      .def(
          "lines3D_endpoints",
          [](const Reconstruction& r) {
            return Rows(r.lines3D, {2, 3}, [](const Line3D& l, double* out) {
              Eigen::Map<Eigen::Vector3d>{out} = l.p1;
              Eigen::Map<Eigen::Vector3d>(out + 3) = l.p2;
            });
          },
          "(N, 2, 3) p1 and p2, world")
      .def(
          "lines3D_error",
          [](const Reconstruction& r) {
            return Rows(r.lines3D, {}, [](const Line3D& l, double* out) { *out = l.error; });
          },
          "(N,) pixels")
      .def(
          "segments2D_endpoints",
          [](const Reconstruction& r) {
            return Rows(r.segments2D, {2, 2}, [](const LineSegment2D& s, double* out) {
              out[0] = s.p1.x();
              out[1] = s.p1.y();
              out[2] = s.p2.x();
              out[3] = s.p2.y();
            });
          },
          "(S, 2, 2) p1 and p2 in pixels, in (image_id, segment_id) order")
      .def(
          "segments2D_ids",
          [](const Reconstruction& r) {
            std::vector<uint64_t> ids;
            for (const auto& [key, segment] : r.segments2D) {
              ids.push_back(key.first);
              ids.push_back(key.second);
              ids.push_back(segment.line3D_id);
            }
            uint64_t* out = nullptr;
            ArrayOut<uint64_t> array = NewArray<uint64_t>({r.segments2D.size(), 3}, &out);
            std::copy(ids.begin(), ids.end(), out);
            return array;
          },
          "(S, 3) uint64: image_id, segment_id, line3D_id (INVALID_LINE3D_ID for none)");
}

}  // namespace

void BindModel(nb::module_& m) {
  BindCamera(m);
  BindPose(m);
  BindImage(m);
  BindStructure(m);
  BindReconstruction(m);
}

}  // namespace plucker::python
