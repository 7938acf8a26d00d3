#include "model_pipeline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/pipeline/model_line_triangulation.h"
#include "plucker/pipeline/model_point_triangulation.h"
#include "plucker/triangulation/point_triangulators.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker::cli {

namespace fs = std::filesystem;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Numbers for JSON: full precision, and never a NaN or Inf (null instead, though none are expected).
std::string Number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

void SummaryJson(std::ostringstream& out, const char* prefix, const pipeline::Summary& s) {
  out << "\"" << prefix << "rms\": " << Number(s.rms) << ", \"" << prefix << "median\": " << Number(s.median);
}

}  // namespace

bool CheckOutputDirectory(const std::string& output, const std::string& input, bool overwrite, std::string* error) {
  std::error_code ec;
  if (!input.empty() && fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec)) {
    *error = "--output " + output + " is the input directory; inputs are never written";
    return false;
  }
  if (fs::exists(output, ec)) {
    if (!fs::is_directory(output, ec)) {
      *error = "--output " + output + " exists and is not a directory";
      return false;
    }
    if (!fs::is_empty(output, ec) && !overwrite) {
      *error = "--output " + output + " is not empty (pass --overwrite to replace its model files)";
      return false;
    }
  }
  return true;
}

int ParseModelPaths(const Arguments& args, const char* command, const char* help, ModelPaths* paths,
                    bool format_required) {
  std::string usage;
  if (!args.ok()) {
    usage = args.error();
  } else if (!args.Has("input") || !args.Has("output")) {
    usage = "--input and --output are required";
  } else if ((format_required && !args.Has("format")) ||
             !colmap::ParseModelFormat(args.Get("format", "txt"), &paths->format)) {
    usage = "--format must be txt or bin";
  }
  if (!usage.empty()) {
    std::cerr << "plucker " << command << ": " << usage << "\n" << help;
    return 2;
  }
  paths->input = args.Get("input", "");
  paths->output = args.Get("output", "");
  std::string error;
  if (!CheckOutputDirectory(paths->output, paths->input, args.Has("overwrite"), &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  return 0;
}

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command) {
  const colmap::Status status = colmap::ReadModel(dir, model);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command) {
  const colmap::Status status = colmap::WriteModel(dir, model, format);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool CarryImageMaps(const std::string& from, const std::string& to, const char* command) {
  colmap::ImageMaps maps;
  colmap::Status status = colmap::ReadImageMaps(from, &maps);
  if (status.ok() && !maps.empty()) status = colmap::WriteImageMaps(to, maps);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

Progress::Progress(bool quiet) : quiet_(quiet), start_(Now()) {}

void Progress::Update(const std::string& stage, int done, int total) {
  if (quiet_) return;
  std::fprintf(stderr, "\r%s %d/%d  %.1f s   ", stage.c_str(), done, total, Now() - start_);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::Done() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

bool TriangulateStep(const TriangulateOptions& options, colmap::Reconstruction* model, const char* command) {
  const LineTriangulator triangulate = FindLineTriangulatorWithCeres(options.line_method);
  if (!triangulate) {
    std::cerr << "plucker " << command << ": unknown --lines method '" << options.line_method << "' (";
    for (const std::string& name : LineTriangulatorNamesWithCeres()) std::cerr << " " << name;
    std::cerr << " )\n";
    return false;
  }
  const PointTriangulator triangulate_points =
      options.point_method == "none" ? nullptr : FindPointTriangulator(options.point_method);
  if (options.point_method != "none" && !triangulate_points) {
    std::cerr << "plucker " << command << ": unknown --points method '" << options.point_method << "' (none";
    for (const std::string& name : PointTriangulatorNames()) std::cerr << " " << name;
    std::cerr << " )\n";
    return false;
  }
  Progress progress(options.quiet);
  auto stage = [&progress](const char* name) {
    return [&progress, name](int done, int total) { progress.Update(name, done, total); };
  };
  if (triangulate_points) {
    const pipeline::ModelPointTriangulationReport points =
        pipeline::TriangulateModelPoints(triangulate_points, model, stage("triangulate points"));
    progress.Done();
    for (const std::string& skipped : points.skipped) std::cerr << "plucker " << command << ": removed " << skipped << "\n";
    if (!options.quiet) {
      std::cerr << "points: " << points.triangulated << " of " << points.tracks << " triangulated with "
                << options.point_method << "\n";
    }
  }
  const pipeline::ModelLineTriangulationReport report = pipeline::TriangulateModelLines(triangulate, model, stage("triangulate lines"));
  progress.Done();
  for (const std::string& skipped : report.skipped) std::cerr << "plucker " << command << ": skipped " << skipped << "\n";
  if (!options.quiet) {
    std::cerr << "lines: " << report.triangulated << " of " << report.tracks << " tracks triangulated with "
              << options.line_method << "\n";
  }
  return true;
}

bool ParseRefineOptions(Arguments& args, BundleAdjustmentOptions* options, const char* command) {
  options->constant_poses = !args.Has("refine-poses");
  options->constant_intrinsics = !args.Has("refine-intrinsics");
  const std::string loss = args.Get("loss", "none");
  const size_t colon = loss.find(':');
  if (!ParseRobustLoss(loss.substr(0, colon), &options->loss)) {
    std::cerr << "plucker " << command << ": --loss must be none, huber[:PX] or cauchy[:PX], got '" << loss << "'\n";
    return false;
  }
  if (colon != std::string::npos) {
    char* end = nullptr;
    const std::string scale = loss.substr(colon + 1);
    options->loss_scale_px = std::strtod(scale.c_str(), &end);
    if (scale.empty() || *end != '\0' || !(options->loss_scale_px > 0.0) || !std::isfinite(options->loss_scale_px)) {
      std::cerr << "plucker " << command << ": --loss scale must be a positive number of pixels, got '" << scale << "'\n";
      return false;
    }
  }
  const std::string solver = args.Get("solver", "sparse_schur");
  if (solver == "sparse_schur") {
    options->linear_solver = ceres::SPARSE_SCHUR;
  } else if (solver == "iterative_schur") {
    options->linear_solver = ceres::ITERATIVE_SCHUR;
  } else {
    std::cerr << "plucker " << command << ": --solver must be sparse_schur or iterative_schur, got '" << solver << "'\n";
    return false;
  }
  options->num_threads = args.GetInt("threads", 2);
  if (!args.ok() || options->num_threads < 1) {
    std::cerr << "plucker " << command << ": " << (args.ok() ? "--threads must be at least 1" : args.error()) << "\n";
    return false;
  }
  return true;
}

bool RefineStep(const BundleAdjustmentOptions& options_in, bool quiet, colmap::Reconstruction* model, const char* command) {
  BundleAdjustmentOptions options = options_in;
  OneLineProgress progress(&std::cerr);
  if (!quiet) options.callbacks.push_back(&progress);
  BundleAdjuster adjuster(options);
  // A failed Build leaves its message in the adjuster's summary.
  const bool built = adjuster.Build(model).ok();
  if (built) progress.set_num_residuals(adjuster.problem()->NumResiduals());
  const BundleAdjustmentSummary summary = built ? adjuster.Solve() : adjuster.summary();
  if (!quiet) progress.Finish();
  if (!summary.ok) {
    std::cerr << "plucker " << command << ": refinement failed: " << summary.message << "\n";
    return false;
  }
  for (colmap::point3D_t id : summary.unobservable_points) {
    std::cerr << "plucker " << command << ": point " << id << " is unobservable (fewer than two distinct centres); left as is\n";
  }
  for (colmap::line3D_t id : summary.unobservable_lines) {
    std::cerr << "plucker " << command << ": line " << id << " is unobservable (fewer than two distinct centres); left as is\n";
  }
  pipeline::UpdateLineExtents(model);  // poses and lines moved: the extents follow the observations again
  if (!quiet) std::cerr << summary.Report();
  return true;
}

void PrintEvaluation(const pipeline::ModelEvaluation& e) {
  std::printf("evaluation (%s frame%s)\n", e.frame == pipeline::EvaluationFrame::kWorld ? "world" : "normalized",
              e.aligned ? ", estimate aligned to the reference cameras" : "");
  std::printf("  lines   %d of %d matched: RMS d_QR %.3e  d_o %.3e  d_E %.3e  median angle %.4f deg  "
              "RMS distance %.3e  RMS endpoint %.3e\n",
              e.qr.count, e.reference_lines, e.qr.rms, e.orth.rms, e.euclid.rms, e.angle_deg.median, e.distance.rms,
              e.endpoint.rms);
  std::printf("  points  %d of %d matched: RMS 3D error %.3e  median %.3e\n", e.point_error.count, e.reference_points,
              e.point_error.rms, e.point_error.median);
  std::printf("  reprojection RMS: points %.4f px (%d obs), lines %.4f px (%d endpoints)\n",
              e.points_reprojection_px.rms, e.points_reprojection_px.count, e.lines_reprojection_px.rms,
              e.lines_reprojection_px.count);
}

std::string EvaluationJson(const pipeline::ModelEvaluation& e) {
  std::ostringstream out;
  out << "{\n  \"frame\": \"" << (e.frame == pipeline::EvaluationFrame::kWorld ? "world" : "normalized") << "\",\n";
  out << "  \"aligned\": " << (e.aligned ? "true" : "false") << ", \"alignment_rms_center\": " << Number(e.alignment_rms_center)
      << ",\n";
  out << "  \"lines\": {\"count\": " << e.qr.count << ", \"reference_count\": " << e.reference_lines << ", ";
  out << "\"rms_qr\": " << Number(e.qr.rms) << ", \"median_qr\": " << Number(e.qr.median)
      << ", \"rms_orth\": " << Number(e.orth.rms) << ", \"rms_euclid\": " << Number(e.euclid.rms)
      << ", \"median_angle_deg\": " << Number(e.angle_deg.median) << ", \"rms_angle_deg\": " << Number(e.angle_deg.rms)
      << ", ";
  SummaryJson(out, "distance_", e.distance);
  out << ", ";
  SummaryJson(out, "endpoint_", e.endpoint);
  out << ",\n    \"per_line\": [";
  for (size_t i = 0; i < e.lines.size(); ++i) {
    const pipeline::LineComparison& c = e.lines[i];
    out << (i ? ",\n      " : "\n      ") << "{\"id\": " << c.id << ", \"d_qr\": " << Number(c.d_qr)
        << ", \"d_orth\": " << Number(c.d_orth) << ", \"d_euclid\": " << Number(c.d_euclid)
        << ", \"angle_deg\": " << Number(c.angle_deg) << ", \"distance\": " << Number(c.distance)
        << ", \"endpoint_distance\": " << Number(c.endpoint_distance) << "}";
  }
  out << "]},\n";
  out << "  \"points\": {\"count\": " << e.point_error.count << ", \"reference_count\": " << e.reference_points
      << ", \"rms_3d\": " << Number(e.point_error.rms) << ", \"median_3d\": " << Number(e.point_error.median)
      << ",\n    \"per_point\": [";
  for (size_t i = 0; i < e.points.size(); ++i) {
    out << (i ? ", " : "") << "{\"id\": " << e.points[i].id << ", \"error\": " << Number(e.points[i].error) << "}";
  }
  out << "]},\n";
  out << "  \"reprojection\": {\"points_rms_px\": " << Number(e.points_reprojection_px.rms)
      << ", \"points_median_px\": " << Number(e.points_reprojection_px.median)
      << ", \"points_observations\": " << e.points_reprojection_px.count
      << ", \"lines_rms_px\": " << Number(e.lines_reprojection_px.rms)
      << ", \"lines_median_px\": " << Number(e.lines_reprojection_px.median)
      << ", \"lines_endpoints\": " << e.lines_reprojection_px.count << "}\n}\n";
  return out.str();
}

std::string ReferenceBeside(const std::string& input) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(input), ec).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "sim/input/" → "sim/input"
  const fs::path sibling = dir.parent_path() / "reference";
  return fs::is_directory(sibling, ec) ? sibling.string() : "";
}

}  // namespace plucker::cli
