// `plucker vgg-points`: point triangulation of every corner track of an Oxford VGG set.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/point_triangulators.h"
#include "plucker/vgg/vgg_dataset.h"

namespace plucker::cli {

namespace {

struct VggPointsArgs {
  std::string input;
  std::string method = kDefaultPointTriangulator;
  bool tracks = false;
  bool quiet = false;
};

int VggPoints(const VggPointsArgs& args) {
  const std::string& method = args.method;
  const PointTriangulator triangulate = FindPointTriangulator(method);  // checked at parse time
  std::string error;
  const auto data = vgg::ReadVggDataset(args.input, &error);
  if (!data) {
    std::cerr << "plucker vgg-points: " << error << "\n";
    return 1;
  }
  const bool have_reference = data->reference_points.size() == data->point_tracks.size();
  const bool per_track = args.tracks;
  // Cheirality convention (PointObservation::depth_sign): the one that puts most reference points in
  // front of their cameras; VGG's published cameras have mirrored image axes (−1).
  double depth_sign = 1.0;
  if (have_reference) {
    long positive = 0, negative = 0;
    for (size_t t = 0; t < data->point_tracks.size(); ++t) {
      for (size_t v = 0; v < data->point_tracks[t].size() && v < data->views.size(); ++v) {
        if (data->point_tracks[t][v] < 0) continue;
        const Matrix34d& p = data->views[v].P;
        const double depth = p.leftCols<3>().determinant() * (p * data->reference_points[t].homogeneous())(2);
        (depth > 0.0 ? positive : negative) += 1;
      }
    }
    depth_sign = positive >= negative ? 1.0 : -1.0;
  }
  std::map<std::string, int> statuses;
  double sum = 0.0, sum_sq = 0.0, ref_sum = 0.0, ref_sum_sq = 0.0;
  int observations = 0, tracks = 0;
  std::vector<PointObservation> views;
  for (size_t t = 0; t < data->point_tracks.size(); ++t) {
    views.clear();
    const std::vector<int>& track = data->point_tracks[t];
    for (size_t v = 0; v < track.size() && v < data->views.size(); ++v) {
      if (track[v] < 0 || track[v] >= static_cast<int>(data->views[v].corners.size())) continue;
      PointObservation view;
      view.P = data->views[v].P;
      view.width = data->views[v].width;
      view.height = data->views[v].height;
      view.point = data->views[v].corners[track[v]];
      view.image_id = static_cast<int>(v);
      view.depth_sign = depth_sign;
      views.push_back(view);
    }
    if (views.size() < 2) continue;
    ++tracks;
    const PointTriangulation result = triangulate(views);
    ++statuses[ToString(result.status)];
    if (per_track) {
      std::printf("%zu %s %.9g %.9g %.9g %zu %.6f %d %.4f%s%s\n", t, ToString(result.status), result.point.x(),
                  result.point.y(), result.point.z(), views.size(),
                  result.has_point() ? std::sqrt(result.squared_error / views.size()) : NAN, result.iterations,
                  result.triangulation_angle * 180.0 / M_PI, result.message.empty() ? "" : " # ",
                  result.message.c_str());
    }
    if (!result.has_point()) continue;
    for (size_t k = 0; k < views.size(); ++k) {
      const double e = result.reprojection_errors[k];
      sum += e;
      sum_sq += e * e;
      if (have_reference) {
        const double r = (ProjectPoint(views[k].P, data->reference_points[t]) - views[k].point).norm();
        ref_sum += r;
        ref_sum_sq += r * r;
      }
      ++observations;
    }
  }
  std::printf("%s: %zu views, %d point tracks with >= 2 views, method %s, depth sign %+.0f%s\n", data->prefix.c_str(),
              data->views.size(), tracks, method.c_str(), depth_sign,
              have_reference ? " (from the reference points)" : "");
  for (const auto& [status, count] : statuses) std::printf("  %-14s %d\n", status.c_str(), count);
  if (observations > 0) {
    std::printf("  mean reprojection error %.6f px, RMS %.6f px over %d observations\n", sum / observations,
                std::sqrt(sum_sq / observations), observations);
    if (have_reference) {
      std::printf("  reference points        %.6f px, RMS %.6f px\n", ref_sum / observations,
                  std::sqrt(ref_sum_sq / observations));
    }
  }
  return 0;
}

}  // namespace

Command AddVggPoints(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "vgg-points", "point triangulation of a VGG set (--points trifocal|dlt|two-view|ml|trifocal-dense)");
  sub->footer(
      "Triangulates every point track of the VGG set in --input (which holds 2D/ and 3D/) seen in at least\n"
      "two views with the chosen point method and prints the mean and RMS reprojection error (pixels)\n"
      "with VGG's reference points projected through the same cameras for comparison, and the count of\n"
      "each status. Cheirality uses the camera handedness that puts most reference points in front\n"
      "(VGG's cameras: mirrored, -1).");
  auto args = std::make_shared<VggPointsArgs>();
  sub->add_option("--input", args->input, "the VGG set (a directory holding 2D/ and 3D/)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--points", args->method, "the point method")
      ->type_name("METHOD")
      ->check(MethodName("point triangulation method", PointTriangulatorNames()));
  sub->add_flag("--tracks", args->tracks,
                "also print one line per track: id, status, X Y Z, views, RMS px, iterations, angle (deg)");
  AddQuietFlag(sub, &args->quiet, "(vgg-points prints none)");
  return {sub, [args] { return VggPoints(*args); }};
}

}  // namespace plucker::cli
