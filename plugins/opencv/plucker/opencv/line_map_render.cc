#include "plucker/opencv/line_map_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "plucker/base/counted.h"

namespace plucker::opencv {

namespace {

const cv::Scalar kBackground(28, 28, 28);
const cv::Scalar kPointColour(150, 150, 150);
const cv::Scalar kCameraColour(200, 200, 200);
const cv::Scalar kUnknownColour(110, 110, 110);
const cv::Scalar kTextColour(235, 235, 235);

// A 3D point's place in the picture (OpenCV pixels, centre of the first pixel at (0, 0)) and its depth
// (larger = farther); false when it cannot be seen (behind the camera).
using Projector = std::function<bool(const Eigen::Vector3d&, Eigen::Vector3d*)>;

struct Segment3 {
  Eigen::Vector3d a, b;
  cv::Scalar colour;
  double depth = 0.0;
};

// The turbo colour map from 0.1 to 1 (its darkest blue would vanish on the dark background).
cv::Scalar Colour(double t) {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1), coloured;
    for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
    cv::applyColorMap(ramp, coloured, cv::COLORMAP_TURBO);
    return coloured;
  }();
  const int i = static_cast<int>(std::lround(255.0 * (0.1 + 0.9 * std::clamp(t, 0.0, 1.0))));
  const cv::Vec3b c = lut.at<cv::Vec3b>(0, i);
  return cv::Scalar(c[0], c[1], c[2]);
}

// Liang–Barsky: clips a–b to the rectangle [lo, hi]²; false if nothing is left.
bool Clip(Eigen::Vector2d* a, Eigen::Vector2d* b, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = *b - *a;
  for (int k = 0; k < 2; ++k) {
    for (const auto& [p, q] : {std::pair<double, double>{-d[k], (*a)[k] - lo[k]}, {d[k], hi[k] - (*a)[k]}}) {
      if (p == 0.0) {
        if (q < 0.0) return false;
        continue;
      }
      const double r = q / p;
      if (p < 0.0) t0 = std::max(t0, r);
      else t1 = std::min(t1, r);
    }
  }
  if (t0 > t1) return false;
  const Eigen::Vector2d start = *a + t0 * d;
  *b = *a + t1 * d;
  *a = start;
  return true;
}

void DrawLine2D(cv::Mat* image, Eigen::Vector2d a, Eigen::Vector2d b, const cv::Scalar& colour, int thickness) {
  const Eigen::Vector2d lo(-10.0, -10.0), hi(image->cols + 10.0, image->rows + 10.0);
  if (!a.allFinite() || !b.allFinite() || !Clip(&a, &b, lo, hi)) return;
  constexpr int kShift = 4;  // 1/16-pixel precision
  constexpr double kScale = 1 << kShift;
  cv::line(*image, cv::Point(cvRound(a.x() * kScale), cvRound(a.y() * kScale)),
           cv::Point(cvRound(b.x() * kScale), cvRound(b.y() * kScale)), colour, thickness, cv::LINE_AA, kShift);
}

// Draws a 3D segment through `project`, sampled `samples` times (1 for a linear projection); true if
// any piece was drawn.
bool DrawSegment(cv::Mat* image, const Projector& project, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 int samples, const cv::Scalar& colour, int thickness) {
  Eigen::Vector3d previous = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
  bool have_previous = false, drawn = false;
  for (int k = 0; k <= samples; ++k) {
    const bool visible = project(a + (b - a) * (static_cast<double>(k) / samples), &p);
    if (visible && have_previous) {
      DrawLine2D(image, previous.head<2>(), p.head<2>(), colour, thickness);
      drawn = true;
    }
    previous = p;
    have_previous = visible;
  }
  return drawn;
}

// The four corners of camera `image`'s image rectangle at depth `depth` in front of it, in world.
std::vector<Eigen::Vector3d> CameraCorners(const colmap::Camera& camera, const colmap::Image& image, double depth) {
  std::vector<Eigen::Vector3d> corners;
  const Eigen::Matrix3d R = image.cam_from_world.RotationMatrix();
  const double w = static_cast<double>(camera.width), h = static_cast<double>(camera.height);
  for (const Eigen::Vector2d& x :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    Eigen::Vector3d ray = camera.CamFromImg(x);
    if (!ray.allFinite() || !(ray.z() > 0.0)) ray = Eigen::Vector3d(x.x() / w - 0.5, x.y() / h - 0.5, 1.0);
    ray *= depth / ray.z();
    corners.push_back(R.transpose() * (ray - image.cam_from_world.translation));
  }
  return corners;
}

// The viewing axes of the orthographic views (see the header): right, screen up, and the direction
// looked along.
struct Axes {
  Eigen::Vector3d right, up, view;
};

Axes OrthographicAxes(const colmap::Reconstruction& model, RenderView view) {
  Eigen::Vector3d up = Eigen::Vector3d::Zero(), forward = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    const Eigen::Matrix3d R = image.cam_from_world.RotationMatrix();
    up += -R.row(1).transpose();
    forward += R.row(2).transpose();
  }
  if (!(up.norm() > 1e-9)) up = Eigen::Vector3d::UnitZ();
  up.normalize();
  forward -= forward.dot(up) * up;
  if (!(forward.norm() > 1e-9)) {
    forward = std::abs(up.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    forward -= forward.dot(up) * up;
  }
  forward.normalize();
  const Eigen::Vector3d right = forward.cross(up);
  switch (view) {
    case RenderView::kTop: return {right, forward, -up};
    case RenderView::kSide: return {forward, up, -right};
    default: return {right, up, forward};
  }
}

// The value at `fraction` of the sorted values.
double Percentile(std::vector<double> values, double fraction) {
  const size_t k = static_cast<size_t>(std::lround(std::clamp(fraction, 0.0, 1.0) * (values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

void DrawColourBar(cv::Mat* image, const RenderStats& stats, const char* title, bool integers) {
  const int bar_w = std::max(14, image->cols / 80), bar_h = image->rows / 3;
  const int x0 = image->cols - bar_w - std::max(70, image->cols / 14), y0 = image->rows / 2 - bar_h / 2;
  for (int y = 0; y < bar_h; ++y) {
    cv::line(*image, {x0, y0 + y}, {x0 + bar_w, y0 + y}, Colour(1.0 - static_cast<double>(y) / (bar_h - 1)), 1);
  }
  const double font = std::max(0.45, image->cols / 2400.0);
  char text[64];
  auto label = [&](double value, int y) {
    std::snprintf(text, sizeof(text), integers ? "%.0f" : "%.3g", value);
    cv::putText(*image, text, {x0 + bar_w + 6, y}, cv::FONT_HERSHEY_SIMPLEX, font, kTextColour, 1, cv::LINE_AA);
  };
  label(stats.colour_max, y0 + 8);
  label(stats.colour_min, y0 + bar_h);
  cv::putText(*image, title, {x0 - 20, y0 - 14}, cv::FONT_HERSHEY_SIMPLEX, font, kTextColour, 1, cv::LINE_AA);
}

}  // namespace

bool ParseRenderView(const std::string& text, RenderOptions* options) {
  if (text == "top") options->view = RenderView::kTop;
  else if (text == "front") options->view = RenderView::kFront;
  else if (text == "side") options->view = RenderView::kSide;
  else if (text.rfind("camera:", 0) == 0 && text.size() > 7 &&
           text.find_first_not_of("0123456789", 7) == std::string::npos && text.size() <= 17) {
    const unsigned long long id = std::stoull(text.substr(7));
    if (id > 0xffffffffull) return false;
    options->view = RenderView::kCamera;
    options->image_id = static_cast<colmap::image_t>(id);
  } else {
    return false;
  }
  return true;
}

bool ParseRenderColour(const std::string& text, RenderColour* colour) {
  if (text == "track-length") *colour = RenderColour::kTrackLength;
  else if (text == "error") *colour = RenderColour::kError;
  else return false;
  return true;
}

bool RenderLineMap(const colmap::Reconstruction& model, const RenderOptions& options, cv::Mat* bgr,
                   RenderStats* stats_out, std::string* error) {
  if (model.lines3D.empty() && model.points3D.empty()) {
    *error = "the model has no 3D lines or points: nothing to draw";
    return false;
  }
  for (const auto& [id, line] : model.lines3D) {
    if (!line.p1.allFinite() || !line.p2.allFinite()) {
      *error = "3D line " + std::to_string(id) + " has non-finite endpoints";
      return false;
    }
  }
  for (const auto& [id, point] : model.points3D) {
    if (!point.xyz.allFinite()) {
      *error = "3D point " + std::to_string(id) + " is not finite";
      return false;
    }
  }
  RenderStats stats;
  int width = options.width, height = options.height;
  Projector project;
  int samples = 1;
  cv::Rect drawing_area(0, 0, width, height);  // orthographic views: below the title, left of the colour bar
  std::vector<Eigen::Vector3d> corners_of_cameras;
  double camera_depth = 0.0;
  // Extent of the scene, for the pyramids' size.
  std::vector<Eigen::Vector3d> anchors;
  for (const auto& [id, line] : model.lines3D) anchors.push_back(line.p1), anchors.push_back(line.p2);
  if (anchors.empty()) {
    for (const auto& [id, point] : model.points3D) anchors.push_back(point.xyz);
  }
  // The pyramids: 4 % of the scene's extent deep.
  if (!anchors.empty()) {
    Eigen::Vector3d lo = anchors.front(), hi = lo;
    for (const Eigen::Vector3d& X : anchors) lo = lo.cwiseMin(X), hi = hi.cwiseMax(X);
    camera_depth = 0.04 * (hi - lo).norm();
  }
  if (!(camera_depth > 0.0)) camera_depth = 0.1;
  if (options.view == RenderView::kCamera) {
    const auto image = model.images.find(options.image_id);
    if (image == model.images.end()) {
      *error = "image " + std::to_string(options.image_id) + " is not in the model";
      return false;
    }
    const colmap::Camera& camera = model.cameras.at(image->second.camera_id);
    if (camera.width == 0 || camera.height == 0) {
      *error = "camera " + std::to_string(camera.camera_id) + " has no image size";
      return false;
    }
    const double scale = static_cast<double>(options.width) / camera.width;
    width = options.width;
    const double scaled_height = std::round(camera.height * scale);
    if (!(scaled_height <= kMaxRenderSide)) {
      *error = "camera " + std::to_string(camera.camera_id) + "'s view " + std::to_string(width) +
               " pixels wide would be more than " + std::to_string(kMaxRenderSide) + " pixels high";
      return false;
    }
    height = static_cast<int>(scaled_height);
    const colmap::Image& view = image->second;
    project = [&camera, &view, scale](const Eigen::Vector3d& X, Eigen::Vector3d* p) {
      const Eigen::Vector3d in_cam = view.cam_from_world * X;
      if (!(in_cam.z() > 1e-9)) return false;
      const Eigen::Vector2d x = camera.ImgFromCam(in_cam);  // COLMAP pixels: first centre at (0.5, 0.5)
      *p = Eigen::Vector3d(x.x() * scale - 0.5, x.y() * scale - 0.5, in_cam.z());
      return p->allFinite();
    };
    samples = 32;
  } else {
    const Axes axes = OrthographicAxes(model, options.view);
    // The structure's extent without its outlying 1 % on each side (a few far, badly constrained points
    // or lines would shrink the scene to a dot), joined with every camera whole (centre and pyramid).
    std::vector<double> xs, ys;
    for (const Eigen::Vector3d& X : anchors) xs.push_back(X.dot(axes.right)), ys.push_back(X.dot(axes.up));
    double x_lo = Percentile(xs, 0.01), x_hi = Percentile(xs, 0.99);
    double y_lo = Percentile(ys, 0.01), y_hi = Percentile(ys, 0.99);
    if (options.cameras) {
      for (const auto& [id, image] : model.images) {
        std::vector<Eigen::Vector3d> outline{image.ProjectionCenter()};
        const auto camera = model.cameras.find(image.camera_id);
        if (camera != model.cameras.end() && camera->second.width > 0 && camera->second.height > 0) {
          for (const Eigen::Vector3d& corner : CameraCorners(camera->second, image, camera_depth))
            outline.push_back(corner);
        }
        for (const Eigen::Vector3d& X : outline) {
          x_lo = std::min(x_lo, X.dot(axes.right)), x_hi = std::max(x_hi, X.dot(axes.right));
          y_lo = std::min(y_lo, X.dot(axes.up)), y_hi = std::max(y_hi, X.dot(axes.up));
        }
      }
    }
    // The drawing area leaves the title's band at the top and the colour bar's column at the right.
    const int usable_width = width - std::max(120, width / 8);
    const int title_band = static_cast<int>(std::lround(60.0 * std::max(0.5, width / 2000.0)));
    const int usable_height = height - title_band;
    if (usable_height < 64) {
      *error = "a picture " + std::to_string(width) + " pixels wide needs a height of at least " +
               std::to_string(title_band + 64) + " (its title band is " + std::to_string(title_band) + ")";
      return false;
    }
    drawing_area = cv::Rect(0, title_band, usable_width, usable_height);
    const double span_x = std::max(x_hi - x_lo, 1e-12), span_y = std::max(y_hi - y_lo, 1e-12);
    const double scale = 0.94 * std::min(usable_width / span_x, usable_height / span_y);
    const double cx = 0.5 * (x_lo + x_hi), cy = 0.5 * (y_lo + y_hi);
    const double centre_x = 0.5 * usable_width, centre_y = title_band + 0.5 * usable_height;
    project = [axes, scale, cx, cy, centre_x, centre_y](const Eigen::Vector3d& X, Eigen::Vector3d* p) {
      *p = Eigen::Vector3d(centre_x + (X.dot(axes.right) - cx) * scale, centre_y - (X.dot(axes.up) - cy) * scale,
                           X.dot(axes.view));
      return true;
    };
  }
  if (width < 64 || height < 64 || width > kMaxRenderSide || height > kMaxRenderSide) {
    *error = "the picture must be between 64 × 64 and " + std::to_string(kMaxRenderSide) + " × " +
             std::to_string(kMaxRenderSide) + " pixels, not " + std::to_string(width) + " × " + std::to_string(height);
    return false;
  }

  cv::Mat canvas(height, width, CV_8UC3, kBackground);
  const int thickness = std::max(1, width / 900);
  if (options.points) {
    for (const auto& [id, point] : model.points3D) {
      Eigen::Vector3d p;
      if (!project(point.xyz, &p) || p.x() < 0 || p.y() < 0 || p.x() >= width || p.y() >= height) continue;
      cv::circle(canvas, cv::Point(cvRound(p.x()), cvRound(p.y())), thickness, kPointColour, -1, cv::LINE_AA);
      ++stats.points;
    }
  }
  if (options.cameras) {
    for (const auto& [id, image] : model.images) {
      if (options.view == RenderView::kCamera && id == options.image_id) continue;
      const auto camera = model.cameras.find(image.camera_id);
      if (camera == model.cameras.end() || camera->second.width == 0 || camera->second.height == 0) continue;
      const Eigen::Vector3d c = image.ProjectionCenter();
      const std::vector<Eigen::Vector3d> corners = CameraCorners(camera->second, image, camera_depth);
      if (options.view == RenderView::kCamera) {
        // Through a camera, a pyramid that reaches the near distance would be drawn across the picture.
        const colmap::Image& viewer = model.images.at(options.image_id);
        bool near = (viewer.cam_from_world * c).z() < camera_depth;
        for (const Eigen::Vector3d& corner : corners) near |= (viewer.cam_from_world * corner).z() < camera_depth;
        if (near) {
          ++stats.cameras_hidden;
          continue;
        }
      }
      bool drawn = false;
      for (int k = 0; k < 4; ++k) {
        drawn |= DrawSegment(&canvas, project, c, corners[k], samples, kCameraColour, thickness);
        drawn |= DrawSegment(&canvas, project, corners[k], corners[(k + 1) % 4], samples, kCameraColour, thickness);
      }
      stats.cameras += drawn ? 1 : 0;
    }
  }
  // Colours from the chosen value; far segments first. Track length is the number of distinct images
  // (views) that see the line, not of segments: a track may hold two fragments of one edge in an image.
  const auto views = [](const colmap::Line3D& line) {
    std::set<colmap::image_t> images;
    for (const colmap::LineTrackElement& e : line.track) images.insert(e.image_id);
    return static_cast<double>(images.size());
  };
  std::vector<double> values;
  for (const auto& [id, line] : model.lines3D) {
    const double v = options.colour == RenderColour::kTrackLength ? views(line) : line.error;
    if (options.colour == RenderColour::kTrackLength || v >= 0.0) values.push_back(v);
  }
  if (!values.empty()) {
    stats.colour_min = *std::min_element(values.begin(), values.end());
    stats.colour_max = *std::max_element(values.begin(), values.end());
  }
  std::vector<Segment3> segments;
  for (const auto& [id, line] : model.lines3D) {
    const double v = options.colour == RenderColour::kTrackLength ? views(line) : line.error;
    Segment3 s{line.p1, line.p2, kUnknownColour, 0.0};
    if (options.colour == RenderColour::kTrackLength || v >= 0.0) {
      const double span = stats.colour_max - stats.colour_min;
      s.colour = Colour(span > 0.0 ? (v - stats.colour_min) / span : 1.0);
    }
    Eigen::Vector3d mid;
    s.depth = project(0.5 * (line.p1 + line.p2), &mid) ? mid.z() : 0.0;
    segments.push_back(s);
  }
  std::stable_sort(segments.begin(), segments.end(),
                   [](const Segment3& a, const Segment3& b) { return a.depth > b.depth; });
  for (const Segment3& s : segments) {
    stats.lines += DrawSegment(&canvas, project, s.a, s.b, samples, s.colour, thickness + 1) ? 1 : 0;
  }
  if (options.view != RenderView::kCamera) {
    // What the framing left outside the drawing area (the outlying 1 %) is cut at its edge, so that no
    // segment runs through the title or the colour bar.
    canvas(cv::Rect(0, 0, width, drawing_area.y)).setTo(kBackground);
    canvas(cv::Rect(drawing_area.width, 0, width - drawing_area.width, height)).setTo(kBackground);
  }
  if (!values.empty()) {
    DrawColourBar(&canvas, stats, options.colour == RenderColour::kTrackLength ? "views" : "error (px)",
                  options.colour == RenderColour::kTrackLength);
  }
  char title[160];
  const char* view_name = options.view == RenderView::kTop     ? "top"
                          : options.view == RenderView::kFront ? "front"
                          : options.view == RenderView::kSide  ? "side"
                                                               : "camera";
  std::snprintf(title, sizeof(title), "%s, %s, %s (%s view)", Counted(stats.lines, "line").c_str(),
                Counted(stats.points, "point").c_str(), Counted(stats.cameras, "camera").c_str(), view_name);
  cv::putText(canvas, title, {16, 32}, cv::FONT_HERSHEY_SIMPLEX, std::max(0.5, width / 2000.0), kTextColour, 1,
              cv::LINE_AA);
  *bgr = canvas;
  *stats_out = stats;
  return true;
}

}  // namespace plucker::opencv
