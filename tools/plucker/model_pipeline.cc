#include "model_pipeline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/colmap/io/line_descriptors_io.h"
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
      *error = "--output " + output + " is not empty (pass --overwrite to replace it; files plucker did not write "
               "are kept)";
      return false;
    }
  }
  return true;
}

bool LockOutputOrSay(const std::string& output, colmap::DirectoryLock* lock, const char* command) {
  const colmap::Status status = colmap::DirectoryLock::Acquire(output, lock);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool CheckOutputFile(const std::string& output, const std::string& input, bool overwrite, std::string* error) {
  std::error_code ec;
  if (fs::is_directory(output, ec)) {
    *error = "--output " + output + " is a directory; give a file name";
    return false;
  }
  const fs::path out(output);
  const std::string name = out.filename().string();
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const bool in_input = !input.empty() && fs::exists(input, ec) && fs::equivalent(parent, input, ec);
  for (const char* model_file : {"cameras.txt", "cameras.bin", "images.txt", "images.bin", "points3D.txt", "points3D.bin",
                                 "lines2D.txt", "lines3D.txt", "image_maps.txt"}) {
    if (in_input && name == model_file) {
      *error = "--output " + output + " is a file of the input model; inputs are never written";
      return false;
    }
  }
  if (fs::exists(output, ec) && !overwrite) {
    *error = "--output " + output + " exists (pass --overwrite to replace it)";
    return false;
  }
  return true;
}

bool MakeDirectories(const std::string& path, std::string* error) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) {
    *error = "cannot create directory " + path + ": " + ec.message();
    return false;
  }
  return true;
}

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command) {
  const colmap::Status status = colmap::ReadModel(dir, model);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool CheckImagesDirectoryOrSay(const std::string& dir, const char* command) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return true;
  std::cerr << "plucker " << command << ": " << dir
            << (fs::exists(dir, ec) ? ": the images directory is not a directory" : ": the images directory does not exist")
            << " (--images)\n";
  return false;
}

bool ReadInputOrSay(const std::string& dir, InputChecks checks, colmap::ModelFormat output_format, ModelInput* input,
                    const char* command) {
  if (!ReadModelOrSay(dir, &input->model, command)) return false;
  colmap::Status status = colmap::ReadImageMaps(dir, input->model, &input->maps);
  if (status.ok() && checks == InputChecks::kComputation) status = colmap::CheckModelForComputation(input->model);
  if (status.ok()) status = colmap::CheckWritable(input->model, output_format);
  if (!status.ok()) {
    // Messages from the readers name their file already; the model checks name an element of `dir`.
    const bool names_file = status.message().rfind(dir, 0) == 0;
    std::cerr << "plucker " << command << ": " << (names_file ? "" : dir + ": ") << status.message() << "\n";
  }
  return status.ok();
}

bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command, const colmap::ImageMaps& maps,
                     const std::vector<colmap::FileContents>& extra_files, const colmap::LineDescriptors* descriptors) {
  std::vector<colmap::FileContents> files = extra_files;
  if (!maps.empty()) files.push_back({colmap::kImageMapsFileName, colmap::ImageMapsText(maps)});
  const colmap::Status status = colmap::WriteModel(dir, model, format, descriptors, files);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

bool ReadLineDescriptorsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                              colmap::LineDescriptors* descriptors, bool* found, const char* command) {
  const std::string path = dir + "/" + colmap::kLineDescriptorsFileName;
  std::error_code ec;
  *found = fs::exists(path, ec);
  if (!*found) return true;
  const colmap::Status status = colmap::ReadLineDescriptorsBinary(path, model, descriptors);
  if (!status.ok()) std::cerr << "plucker " << command << ": " << status.message() << "\n";
  return status.ok();
}

namespace {

// At most `limit` of `lines`, then how many more there are.
void PrintSome(const std::vector<std::string>& lines, const char* command, const char* prefix, size_t limit = 10) {
  for (size_t i = 0; i < lines.size() && i < limit; ++i) std::cerr << "plucker " << command << ": " << prefix << lines[i] << "\n";
  if (lines.size() > limit) {
    std::cerr << "plucker " << command << ": ... and " << lines.size() - limit << " more like these\n";
  }
}

}  // namespace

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
  const ConfigurableLineTriangulator triangulate = FindConfigurableLineTriangulatorWithCeres(options.line_method);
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
    PrintSome(points.notes, command, "");
    if (!options.quiet) {
      std::cerr << "points: " << points.triangulated << " of " << points.tracks << " triangulated with "
                << options.point_method << "\n";
    }
  }
  if (!options.lines) return true;
  const pipeline::ModelLineTriangulationReport report = pipeline::TriangulateModelLines(triangulate, options.line_options, model, stage("triangulate lines"));
  progress.Done();
  for (const std::string& skipped : report.skipped) std::cerr << "plucker " << command << ": skipped " << skipped << "\n";
  PrintSome(report.notes, command, "", 5);
  if (!options.quiet) {
    std::cerr << "lines: " << report.triangulated << " of " << report.tracks << " tracks triangulated with "
              << options.line_method;
    if (!report.degenerate.empty()) {
      std::cerr << "; " << report.degenerate.size() << " degenerate (skipped, named above)";
    }
    if (!report.notes.empty()) {
      std::cerr << "; " << report.notes.size() << " kept clear of the camera centres";
    }
    std::cerr << "\n";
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
  const char* aligned = !e.aligned                                           ? ""
                        : e.alignment == pipeline::AlignmentMethod::kPoints ? ", estimate aligned to the reference points"
                                                                             : ", estimate aligned to the reference cameras";
  std::printf("evaluation (%s frame%s)\n", e.frame == pipeline::EvaluationFrame::kWorld ? "world" : "normalized", aligned);
  if (e.line_matching == pipeline::LineMatching::kGeometric) {
    const pipeline::GeometricLineEvaluation& g = e.geometric;
    std::printf("  lines   matched by geometry: %zu pairs; unmatched %zu of %zu reference, %zu of %zu estimated "
                "(gates %.3g deg, %.3e; scene scale %.4g from %s)\n",
                g.pairs.size(), g.unmatched_reference.size(), g.unmatched_reference.size() + g.pairs.size(),
                g.unmatched_estimate.size(), g.unmatched_estimate.size() + g.pairs.size(), g.max_angle_deg, g.max_distance,
                g.scene_scale, g.scale_from_cameras ? "cameras" : "segments");
    std::printf("          RMS d_QR %.3e  d_o %.3e  d_E %.3e  median angle %.4f deg  RMS distance %.3e  RMS endpoint %.3e\n",
                g.qr.rms, g.orth.rms, g.euclid.rms, g.angle_deg.median, g.distance.rms, g.endpoint.rms);
    for (size_t k = 0; k < g.coverage.tau.size(); ++k) {
      std::printf("  coverage tau %.3e: recall %.4g (%.1f %% of %.4g)  precision %.1f %%  inliers %d of %zu\n",
                  g.coverage.tau[k], g.coverage.recall[k], 100.0 * g.coverage.recall_fraction[k],
                  g.coverage.reference_length, 100.0 * g.coverage.precision[k], g.coverage.inliers[k],
                  g.unmatched_estimate.size() + g.pairs.size());
    }
  } else {
    std::printf("  lines   %d of %d matched by LINE3D_ID: RMS d_QR %.3e  d_o %.3e  d_E %.3e  median angle %.4f deg  "
                "RMS distance %.3e  RMS endpoint %.3e\n",
                e.qr.count, e.reference_lines, e.qr.rms, e.orth.rms, e.euclid.rms, e.angle_deg.median, e.distance.rms,
                e.endpoint.rms);
  }
  if (e.point_error.count > 0) {
    std::printf("  points  %d of %d matched: RMS 3D error %.3e  median %.3e\n", e.point_error.count,
                e.reference_points, e.point_error.rms, e.point_error.median);
  } else {
    std::printf("  points  0 of %d matched\n", e.reference_points);
  }
  if (e.unrelated_points > 0) {
    std::printf("          %d common POINT3D_IDs name different observations (the models numbered their points "
                "apart): not compared\n",
                e.unrelated_points);
  }
  std::printf("  reprojection RMS: points %.4f px (%d obs), lines %.4f px (%d endpoints)\n",
              e.points_reprojection_px.rms, e.points_reprojection_px.count, e.lines_reprojection_px.rms,
              e.lines_reprojection_px.count);
}

std::string ReferenceBeside(const std::string& input) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(input), ec).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "sim/input/" → "sim/input"
  const fs::path sibling = dir.parent_path() / "reference";
  return fs::is_directory(sibling, ec) ? sibling.string() : "";
}

}  // namespace plucker::cli
