#include "plucker/steps/map_lines_job.h"

#include <chrono>
#include <filesystem>

#include "plucker/base/steady_clock.h"
#include "plucker/ceres/line_ml.h"

namespace plucker {
namespace steps {

namespace {

std::string ImageText(colmap::image_t id) { return "image " + std::to_string(id); }

}  // namespace

MapLinesJob::MapLinesJob(colmap::Reconstruction model, std::string images_dir, colmap::ImageMaps maps,
                         MapLinesOptions options)
    : model_(std::move(model)),
      images_dir_(std::move(images_dir)),
      maps_(std::move(maps)),
      options_(std::move(options)),
      start_seconds_(SteadySeconds()) {
  options_.detection.compute_descriptors = true;  // as MapLines: matching uses them
}

Status MapLinesJob::Check(const std::string& images_dir, const MapLinesOptions& options) {
  if (Status status = opencv::CheckLineDetectionOptions(options.detection); !status.ok()) return status;
  std::error_code ec;
  if (!std::filesystem::is_directory(images_dir, ec)) {
    return Status::Error(images_dir + ": the images directory does not exist (or is not a directory)");
  }
  // BuildLineMap's check, before the work rather than after detection.
  if (!FindConfigurableLineTriangulatorWithCeres(options.map.line_method)) {
    return Status::Error("unknown line triangulation method '" + options.map.line_method + "'");
  }
  return Status::Ok();
}

std::vector<colmap::image_t> MapLinesJob::ImageIds() const {
  std::vector<colmap::image_t> ids;
  for (const auto& [id, image] : model_.images) ids.push_back(id);
  return ids;
}

Status MapLinesJob::DetectionTask(colmap::image_t image_id, bool ship, std::string* task) const {
  const auto image = model_.images.find(image_id);
  if (image == model_.images.end()) return Status::Error("the model has no " + ImageText(image_id));
  const auto camera = model_.cameras.find(image->second.camera_id);
  if (camera == model_.cameras.end()) {
    return Status::Error(ImageText(image_id) + " names camera " + std::to_string(image->second.camera_id) +
                         ", which the model does not hold");
  }
  const auto map = maps_.find(image_id);
  opencv::ShippedImage shipped;
  if (ship) shipped = opencv::ShipModelImage(camera->second, image->second, images_dir_, options_.detection);
  *task = EncodeDetectionTask(camera->second, image->second, map == maps_.end() ? nullptr : &map->second, images_dir_,
                              options_.detection, ship ? &shipped : nullptr);
  return Status::Ok();
}

Status MapLinesJob::AddDetection(const std::string& result) {
  if (prepared_) return Status::Error("a detection result after matching was prepared");
  opencv::ImageDetection detection;
  if (Status status = DecodeImageDetection(result, &detection); !status.ok()) return status;
  const colmap::image_t id = detection.report.image_id;
  if (model_.images.count(id) == 0)
    return Status::Error("a detection result for " + ImageText(id) + ", not in the model");
  if (detection.report.skipped.empty() && detection.descriptors.size() != detection.segments.size()) {
    return Status::Error("the detection result of " + ImageText(id) + " has no descriptor for each segment");
  }
  detections_[id] = std::move(detection);
  return Status::Ok();
}

Status MapLinesJob::PrepareMatching() {
  if (prepared_) return Status::Error("matching was prepared already");
  std::vector<opencv::ImageDetection> images;
  for (const auto& [id, image] : model_.images) {
    const auto found = detections_.find(id);
    if (found == detections_.end()) return Status::Error("no detection result for " + ImageText(id) + " yet");
    images.push_back(found->second);
  }
  // MapLines from here: the merge, the warnings, the model with the detected segments.
  const Status detected =
      opencv::CollectModelLines(images, images_dir_, options_.detection, &lines_, &report_.detection);
  report_.detection.seconds = SteadySeconds() - start_seconds_;
  report_.seconds_detection = report_.detection.seconds;
  for (const opencv::ImageDetectionReport& image : report_.detection.images) {
    if (!image.skipped.empty()) report_.warnings.push_back("skipped " + image.skipped);
  }
  if (!detected.ok()) return detected;
  work_ = model_;
  work_.segments2D = lines_.segments2D;
  work_.lines3D.clear();

  // BuildLineMap from here, up to the pairs.
  matching::LineMatchingOptions matching = options_.map.matching;
  matching.num_threads = options_.map.num_threads;
  if (!matching::PrepareLineMatching(work_, &lines_.descriptors, matching, &setup_, &report_.map.matching)) {
    return Status::Error(report_.map.matching.message);
  }
  for (size_t v = 0; v < setup_.views.size(); ++v) view_of_image_[setup_.views[v].image_id] = static_cast<int>(v);
  pair_results_.assign(setup_.neighbors.pairs.size(), {});
  have_pair_.assign(setup_.neighbors.pairs.size(), 0);
  prepared_ = true;
  return Status::Ok();
}

std::vector<colmap::image_t> MapLinesJob::MatchingImageIds() const {
  std::vector<colmap::image_t> ids;
  for (const auto& [v, w] : setup_.neighbors.pairs) {
    const colmap::image_t id = setup_.views[v].image_id;
    if (ids.empty() || ids.back() != id) ids.push_back(id);  // pairs are sorted by v
  }
  return ids;
}

Status MapLinesJob::MatchingTask(colmap::image_t image_id, std::string* task) const {
  if (!prepared_) return Status::Error("matching is not prepared (PrepareMatching)");
  const auto found = view_of_image_.find(image_id);
  if (found == view_of_image_.end()) return Status::Error("the model has no " + ImageText(image_id));
  // The gates scaled to the model's accuracy (setup_.options), as MatchModelLines matches a pair.
  matching::LineMatchingOptions matching = setup_.options;
  matching.num_threads = 1;
  *task = EncodeMatchingTask(setup_, found->second, matching);
  return Status::Ok();
}

Status MapLinesJob::AddMatching(const std::string& result) {
  if (!prepared_) return Status::Error("a matching result before matching was prepared");
  MatchingTaskResult decoded;
  if (Status status = DecodeMatchingResult(result, &decoded); !status.ok()) return status;
  const auto found = view_of_image_.find(decoded.image_id);
  if (found == view_of_image_.end())
    return Status::Error("a matching result for " + ImageText(decoded.image_id) + ", not in the model");
  if (decoded.pairs != PairsLedBy(setup_, found->second)) {
    return Status::Error("the matching result of " + ImageText(decoded.image_id) + " is not for the pairs it leads");
  }
  for (size_t i = 0; i < decoded.pairs.size(); ++i) {
    pair_results_[decoded.pairs[i]] = std::move(decoded.matches[i]);
    have_pair_[decoded.pairs[i]] = 1;
  }
  return Status::Ok();
}

Status MapLinesJob::Finish(colmap::Reconstruction* model, colmap::LineDescriptors* descriptors, MapLinesReport* report,
                           const StageProgress& progress, const StageSnapshot& snapshot) {
  if (!prepared_) return Status::Error("matching is not prepared (PrepareMatching)");
  for (size_t p = 0; p < have_pair_.size(); ++p) {
    if (!have_pair_[p]) {
      return Status::Error("no matching result for " +
                           ImageText(setup_.views[setup_.neighbors.pairs[p].first].image_id) + " yet");
    }
  }
  MapLinesReport out = report_;
  colmap::Reconstruction work = work_;
  if (snapshot) snapshot("detected", work);
  const double start = SteadySeconds();
  matching::FinishLineMatching(setup_, pair_results_, &work, &out.map.matching);
  out.map.warnings = out.map.matching.warnings;
  out.map.seconds_matching = SteadySeconds() - start;
  if (Status status = MapMatchedLines(&work, &lines_.descriptors, options_.map, &out.map, progress, snapshot);
      !status.ok())
    return status;
  out.warnings.insert(out.warnings.end(), out.map.warnings.begin(), out.map.warnings.end());
  out.seconds_total = SteadySeconds() - start_seconds_;
  *model = std::move(work);
  if (descriptors) *descriptors = lines_.descriptors;
  *report = std::move(out);
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
