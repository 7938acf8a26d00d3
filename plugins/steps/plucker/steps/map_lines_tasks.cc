#include "plucker/steps/map_lines_tasks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <type_traits>

#include "plucker/matching/line_matching_option_fields.h"
#include "plucker/matching/line_matching_options_check.h"
#include "plucker/opencv/detection_view.h"
#include "plucker/steps/task_bytes.h"
#include "plucker/version.h"

namespace plucker {
namespace steps {

namespace {

constexpr const char* kDetectionTask = "plucker detection task";
constexpr const char* kDetectionResult = "plucker detection result";
constexpr const char* kMatchingTask = "plucker matching task";
constexpr const char* kMatchingResult = "plucker matching result";

// The matching options cross field by field (line_matching_option_fields.h), a flag as one byte that
// must be 0 or 1: copied as the struct's bytes, a corrupt task could make a bool that is neither.
static_assert(std::is_trivially_copyable_v<matching::CandidateStats>);
static_assert(std::is_trivially_copyable_v<matching::SelectionStats>);

// What a task opens with: its kind and the build that wrote it.
std::string Header(const char* kind) {
  return std::string(kind) + " " + PLUCKER_VERSION_STRING + " " +
         std::to_string(sizeof(matching::LineMatchingOptions)) + " " +
         std::to_string(sizeof(opencv::LineDetectionOptions));
}

Status CheckHeader(ByteReader* in, const char* kind) {
  std::string header;
  if (!in->GetString(&header) || header.rfind(kind, 0) != 0) {
    return Status::Error(std::string("not a ") + kind + " (the bytes are cut short or of another kind)");
  }
  if (header != Header(kind)) {
    return Status::Error(std::string("a ") + kind + " written by another plucker build ('" + header + "'; this is '" +
                         Header(kind) + "'): every worker must run the client's plucker");
  }
  return Status::Ok();
}

template <typename Matrix>
void PutMatrix(ByteWriter* out, const Matrix& m) {
  out->PutArray(m.data(), static_cast<size_t>(m.size()));
}
template <typename Matrix>
bool GetMatrix(ByteReader* in, Matrix* m) {
  return in->GetArray(m->data(), static_cast<size_t>(m->size()));
}

void PutCamera(ByteWriter* out, const colmap::Camera& camera) {
  out->Put(camera.camera_id);
  out->Put(camera.model_id);
  out->Put(camera.width);
  out->Put(camera.height);
  out->Put<uint64_t>(camera.params.size());
  out->PutArray(camera.params.data(), camera.params.size());
}
bool GetCamera(ByteReader* in, colmap::Camera* camera) {
  uint64_t params = 0;
  if (!in->Get(&camera->camera_id) || !in->Get(&camera->model_id) || !in->Get(&camera->width) ||
      !in->Get(&camera->height) || !in->GetCount(sizeof(double), &params)) {
    return false;
  }
  camera->params.resize(params);
  return in->GetArray(camera->params.data(), params);
}

void PutDetectionOptions(ByteWriter* out, const opencv::LineDetectionOptions& options) {
  out->PutString(options.detector);
  out->Put(options.min_length_px);
  out->Put(options.max_segments);
  out->Put(options.max_image_size);
  out->Put(options.max_image_pixels);
  out->Put<uint8_t>(options.compute_descriptors);
  out->Put<uint8_t>(options.subpixel);
  out->Put(options.edge_samples);
}
bool GetDetectionOptions(ByteReader* in, opencv::LineDetectionOptions* options) {
  uint8_t descriptors = 0, subpixel = 0;
  const bool ok = in->GetString(&options->detector) && in->Get(&options->min_length_px) &&
                  in->Get(&options->max_segments) && in->Get(&options->max_image_size) &&
                  in->Get(&options->max_image_pixels) && in->Get(&descriptors) && in->Get(&subpixel) &&
                  in->Get(&options->edge_samples);
  options->compute_descriptors = descriptors != 0;
  options->subpixel = subpixel != 0;
  options->num_threads = 1;  // one image per task
  return ok;
}

void PutMatchingOptions(ByteWriter* out, const matching::LineMatchingOptions& options) {
  matching::ForEachLineMatchingOption(options, [&](const char*, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, bool>) {
      out->Put<uint8_t>(field ? 1 : 0);
    } else {
      out->Put(field);
    }
  });
}
bool GetMatchingOptions(ByteReader* in, matching::LineMatchingOptions* options) {
  bool ok = true;
  matching::ForEachLineMatchingOption(*options, [&](const char*, auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, bool>) {
      uint8_t flag = 0;
      ok = ok && in->Get(&flag) && flag <= 1;
      field = flag == 1;
    } else {
      ok = ok && in->Get(&field);
    }
  });
  return ok;
}

// A view as the client built it, without what is derived from its segments' endpoints.
void PutView(ByteWriter* out, const matching::MatchingView& view) {
  out->Put(view.image_id);
  PutMatrix(out, view.P);
  PutMatrix(out, view.K);
  PutMatrix(out, view.R);
  PutMatrix(out, view.t);
  PutMatrix(out, view.center);
  out->Put(view.width);
  out->Put(view.height);
  out->Put(view.min_depth);
  out->Put(view.max_depth);
  const bool descriptors = !view.segments.empty() && view.segments.front().descriptor != nullptr;
  out->Put<uint8_t>(descriptors);
  out->Put<uint64_t>(view.segments.size());
  for (const matching::MatchingSegment& s : view.segments) {
    out->Put(s.segment_id);
    PutMatrix(out, s.x1);
    PutMatrix(out, s.x2);
    if (descriptors) out->Put(*s.descriptor);
  }
}

// The views of a task and the descriptors they point into (reserved before the first pointer is taken).
struct TaskViews {
  std::vector<matching::MatchingView> views;
  std::vector<colmap::LineDescriptor> descriptors;
};

bool GetView(ByteReader* in, TaskViews* task, matching::MatchingView* view) {
  uint8_t descriptors = 0;
  uint64_t segments = 0;
  if (!in->Get(&view->image_id) || !GetMatrix(in, &view->P) || !GetMatrix(in, &view->K) || !GetMatrix(in, &view->R) ||
      !GetMatrix(in, &view->t) || !GetMatrix(in, &view->center) || !in->Get(&view->width) || !in->Get(&view->height) ||
      !in->Get(&view->min_depth) || !in->Get(&view->max_depth) || !in->Get(&descriptors) ||
      !in->GetCount(sizeof(colmap::segment_t) + 4 * sizeof(double), &segments)) {
    return false;
  }
  // What BuildMatchingViews guarantees of the views it builds, so that a corrupt task is refused
  // rather than matched with NaNs.
  if (!view->P.allFinite() || !view->K.allFinite() || !view->R.allFinite() || !view->t.allFinite() ||
      !view->center.allFinite() || !(view->width > 0.0 && view->width < 1e9) ||
      !(view->height > 0.0 && view->height < 1e9) || !(view->min_depth >= 0.0) ||
      !(view->max_depth >= view->min_depth) || !(std::abs(view->K.determinant()) >= 1e-12) ||
      !((view->R * view->R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9)) {
    return false;
  }
  view->segments.reserve(segments);
  for (uint64_t k = 0; k < segments; ++k) {
    colmap::segment_t id = 0;
    Eigen::Vector2d x1, x2;
    if (!in->Get(&id) || !GetMatrix(in, &x1) || !GetMatrix(in, &x2)) return false;
    if (!x1.allFinite() || !x2.allFinite() || x1 == x2) return false;  // MakeMatchingSegment needs a length
    matching::MatchingSegment s = matching::MakeMatchingSegment(*view, id, x1, x2);
    if (descriptors) {
      if (task->descriptors.size() == task->descriptors.capacity()) return false;  // more than the task declared
      task->descriptors.emplace_back();
      if (!in->Get(&task->descriptors.back())) return false;
      s.descriptor = &task->descriptors.back();
    }
    view->segments.push_back(s);
  }
  matching::IndexMatchingView(view);
  return true;
}

void PutCandidate(ByteWriter* out, const matching::LineCandidate& c) {
  out->Put(c.a);
  out->Put(c.b);
  out->Put(c.overlap);
  out->Put(c.plane_angle_deg);
  PutMatrix(out, c.X1);
  PutMatrix(out, c.X2);
  out->Put(c.score);
  out->Put(c.support_views);
  out->Put(c.descriptor_distance);
}
bool GetCandidate(ByteReader* in, matching::LineCandidate* c) {
  return in->Get(&c->a) && in->Get(&c->b) && in->Get(&c->overlap) && in->Get(&c->plane_angle_deg) &&
         GetMatrix(in, &c->X1) && GetMatrix(in, &c->X2) && in->Get(&c->score) && in->Get(&c->support_views) &&
         in->Get(&c->descriptor_distance);
}

// A worker keeps the detection views it built (most models share one camera among many images, and a
// distorted camera's view is a resampling map as large as its image), as MapLines' threads share them:
// the view is a function of the camera, the image map and the size cap, which are the key's bytes.
std::shared_ptr<const opencv::DetectionView> CachedDetectionView(const colmap::Camera& camera,
                                                                 const colmap::ImageMap* map, int max_image_size) {
  constexpr size_t kMaxViews = 8;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const opencv::DetectionView>> views;
  ByteWriter key;
  PutCamera(&key, camera);
  key.Put<uint8_t>(map != nullptr);
  if (map) PutMatrix(&key, map->model_from_original);
  key.Put(max_image_size);
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto found = views.find(key.bytes());
    if (found != views.end()) return found->second;
  }
  auto view = std::make_shared<const opencv::DetectionView>(camera, map, max_image_size);
  std::lock_guard<std::mutex> lock(mutex);
  if (views.size() >= kMaxViews) views.clear();  // a model with many cameras: no reuse to keep
  views.emplace(key.bytes(), view);
  return view;
}

Status Corrupt(const char* kind) {
  return Status::Error(std::string("a ") + kind + " that does not decode (cut short or corrupt)");
}

}  // namespace

std::string EncodeDetectionTask(const colmap::Camera& camera, const colmap::Image& image, const colmap::ImageMap* map,
                                const std::string& images_dir, const opencv::LineDetectionOptions& options,
                                const opencv::ShippedImage* shipped) {
  ByteWriter out;
  out.PutString(Header(kDetectionTask));
  out.PutString(images_dir);
  PutCamera(&out, camera);
  out.Put(image.image_id);
  out.PutString(image.name);
  out.Put<uint8_t>(map != nullptr);
  if (map) PutMatrix(&out, map->model_from_original);
  PutDetectionOptions(&out, options);
  out.Put<uint8_t>(shipped != nullptr);
  if (shipped) {
    out.Put<uint8_t>(shipped->read.ok());
    out.PutString(shipped->read.ok() ? shipped->bytes : shipped->read.message());
  }
  return std::move(out.bytes());
}

Status RunDetectionTask(const std::string& task, std::string* result) {
  ByteReader in(task);
  if (Status status = CheckHeader(&in, kDetectionTask); !status.ok()) return status;
  std::string images_dir;
  colmap::Camera camera;
  colmap::Image image;
  uint8_t has_map = 0, has_shipped = 0, read_ok = 0;
  colmap::ImageMap map;
  opencv::LineDetectionOptions options;
  opencv::ShippedImage shipped;
  std::string file;
  if (!in.GetString(&images_dir) || !GetCamera(&in, &camera) || !in.Get(&image.image_id) ||
      !in.GetString(&image.name) || !in.Get(&has_map) || (has_map && !GetMatrix(&in, &map.model_from_original)) ||
      !GetDetectionOptions(&in, &options) || !in.Get(&has_shipped) ||
      (has_shipped && (!in.Get(&read_ok) || !in.GetString(&file))) || !in.AtEnd()) {
    return Corrupt(kDetectionTask);
  }
  image.camera_id = camera.camera_id;
  if (!camera.HasValidParams() || camera.width == 0 || camera.height == 0) {
    return Status::Error("a detection task for image " + std::to_string(image.image_id) + " with an invalid camera");
  }
  if (Status status = opencv::CheckLineDetectionOptions(options); !status.ok()) return status;
  if (has_shipped) {
    if (read_ok) {
      shipped.bytes = std::move(file);
    } else {
      shipped.read = Status::Error(file);
    }
  }
  const std::shared_ptr<const opencv::DetectionView> view =
      CachedDetectionView(camera, has_map ? &map : nullptr, options.max_image_size);
  const opencv::ImageDetection detection =
      opencv::DetectModelImage(camera, image, *view, images_dir, options, has_shipped ? &shipped : nullptr);

  ByteWriter out;
  out.PutString(Header(kDetectionResult));
  out.Put(detection.report.image_id);
  out.Put(detection.report.segments);
  out.Put(detection.report.milliseconds);
  out.PutString(detection.report.skipped);
  out.Put<uint64_t>(detection.segments.size());
  for (const opencv::ImageSegment& s : detection.segments) {
    PutMatrix(&out, s.p1);
    PutMatrix(&out, s.p2);
  }
  out.Put<uint64_t>(detection.descriptors.size());
  out.PutArray(detection.descriptors.data(), detection.descriptors.size());
  out.Put<uint64_t>(detection.samples.size());
  for (const std::vector<Eigen::Vector2d>& samples : detection.samples) {
    out.Put<uint64_t>(samples.size());
    for (const Eigen::Vector2d& p : samples) PutMatrix(&out, p);
  }
  *result = std::move(out.bytes());
  return Status::Ok();
}

Status DecodeImageDetection(const std::string& result, opencv::ImageDetection* detection) {
  ByteReader in(result);
  if (Status status = CheckHeader(&in, kDetectionResult); !status.ok()) return status;
  *detection = opencv::ImageDetection();
  uint64_t segments = 0, descriptors = 0;
  if (!in.Get(&detection->report.image_id) || !in.Get(&detection->report.segments) ||
      !in.Get(&detection->report.milliseconds) || !in.GetString(&detection->report.skipped) ||
      !in.GetCount(4 * sizeof(double), &segments)) {
    return Corrupt(kDetectionResult);
  }
  detection->segments.resize(segments);
  for (opencv::ImageSegment& s : detection->segments) {
    if (!GetMatrix(&in, &s.p1) || !GetMatrix(&in, &s.p2)) return Corrupt(kDetectionResult);
  }
  if (!in.GetCount(sizeof(colmap::LineDescriptor), &descriptors)) return Corrupt(kDetectionResult);
  detection->descriptors.resize(descriptors);
  if (!in.GetArray(detection->descriptors.data(), descriptors)) return Corrupt(kDetectionResult);
  // Samples: none, or one list per segment.
  uint64_t lists = 0;
  if (!in.GetCount(sizeof(uint64_t), &lists) || (lists != 0 && lists != segments)) return Corrupt(kDetectionResult);
  detection->samples.resize(lists);
  for (std::vector<Eigen::Vector2d>& samples : detection->samples) {
    uint64_t count = 0;
    if (!in.GetCount(2 * sizeof(double), &count)) return Corrupt(kDetectionResult);
    samples.resize(count);
    for (Eigen::Vector2d& p : samples) {
      if (!GetMatrix(&in, &p)) return Corrupt(kDetectionResult);
    }
  }
  if (!in.AtEnd()) return Corrupt(kDetectionResult);
  return Status::Ok();
}

std::vector<int> PairsLedBy(const matching::LineMatchingSetup& setup, int v) {
  std::vector<int> pairs;
  for (size_t p = 0; p < setup.neighbors.pairs.size(); ++p) {
    if (setup.neighbors.pairs[p].first == v) pairs.push_back(static_cast<int>(p));
  }
  return pairs;
}

std::string EncodeMatchingTask(const matching::LineMatchingSetup& setup, int v,
                               const matching::LineMatchingOptions& options) {
  const std::vector<int> pairs = PairsLedBy(setup, v);
  // The views the pairs read, ascending, and each one's place in the task.
  std::vector<std::vector<int>> support(pairs.size());
  std::vector<int> views;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = setup.neighbors.pairs[pairs[i]];
    support[i] = matching::SupportViews(setup.neighbors, a, b, options.max_support_views);
    views.push_back(a);
    views.push_back(b);
    if (options.use_third_view) views.insert(views.end(), support[i].begin(), support[i].end());
  }
  std::sort(views.begin(), views.end());
  views.erase(std::unique(views.begin(), views.end()), views.end());
  auto local = [&](int k) {
    return static_cast<int32_t>(std::lower_bound(views.begin(), views.end(), k) - views.begin());
  };

  ByteWriter out;
  out.PutString(Header(kMatchingTask));
  out.Put(setup.views[v].image_id);
  PutMatchingOptions(&out, options);
  uint64_t descriptors = 0;
  for (int k : views) {
    if (!setup.views[k].segments.empty() && setup.views[k].segments.front().descriptor) {
      descriptors += setup.views[k].segments.size();
    }
  }
  out.Put(descriptors);
  out.Put<uint64_t>(views.size());
  for (int k : views) PutView(&out, setup.views[k]);
  out.Put<uint64_t>(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = setup.neighbors.pairs[pairs[i]];
    out.Put<int32_t>(pairs[i]);
    out.Put(local(a));
    out.Put(local(b));
    out.Put<uint64_t>(options.use_third_view ? support[i].size() : 0);
    if (options.use_third_view) {
      for (int k : support[i]) out.Put(local(k));
    }
  }
  return std::move(out.bytes());
}

Status RunMatchingTask(const std::string& task, std::string* result) {
  ByteReader in(task);
  if (Status status = CheckHeader(&in, kMatchingTask); !status.ok()) return status;
  colmap::image_t image_id = 0;
  matching::LineMatchingOptions options;
  uint64_t descriptors = 0, num_views = 0;
  if (!in.Get(&image_id) || !GetMatchingOptions(&in, &options) ||
      !in.GetCount(sizeof(colmap::LineDescriptor), &descriptors) ||
      !in.GetCount(sizeof(matching::MatchingView::image_id), &num_views)) {
    return Corrupt(kMatchingTask);
  }
  if (Status status = matching::CheckLineMatchingOptions(options); !status.ok()) {
    return Status::Error("a matching task for image " + std::to_string(image_id) + ": " + status.message());
  }
  TaskViews task_views;
  task_views.descriptors.reserve(descriptors);
  task_views.views.resize(num_views);
  for (matching::MatchingView& view : task_views.views) {
    if (!GetView(&in, &task_views, &view)) return Corrupt(kMatchingTask);
  }
  uint64_t num_pairs = 0;
  if (!in.GetCount(4 * sizeof(int32_t), &num_pairs)) return Corrupt(kMatchingTask);
  ByteWriter out;
  out.PutString(Header(kMatchingResult));
  out.Put(image_id);
  out.Put(num_pairs);
  for (uint64_t i = 0; i < num_pairs; ++i) {
    int32_t pair = 0, v = 0, w = 0;
    uint64_t num_support = 0;
    if (!in.Get(&pair) || !in.Get(&v) || !in.Get(&w) || !in.GetCount(sizeof(int32_t), &num_support)) {
      return Corrupt(kMatchingTask);
    }
    std::vector<int32_t> support(num_support);
    if (!in.GetArray(support.data(), num_support)) return Corrupt(kMatchingTask);
    auto valid = [&](int32_t k) { return k >= 0 && static_cast<uint64_t>(k) < num_views; };
    if (!valid(v) || !valid(w) || v == w || !std::all_of(support.begin(), support.end(), valid)) {
      return Corrupt(kMatchingTask);
    }
    const matching::PairMatches matches =
        matching::MatchImagePair(task_views.views, v, w, std::vector<int>(support.begin(), support.end()), options);
    out.Put(pair);
    out.Put(matches.candidates);
    out.Put(matches.selection);
    out.Put<uint64_t>(matches.accepted.size());
    for (const matching::LineCandidate& c : matches.accepted) PutCandidate(&out, c);
  }
  if (!in.AtEnd()) return Corrupt(kMatchingTask);
  *result = std::move(out.bytes());
  return Status::Ok();
}

Status DecodeMatchingResult(const std::string& result, MatchingTaskResult* out) {
  ByteReader in(result);
  if (Status status = CheckHeader(&in, kMatchingResult); !status.ok()) return status;
  *out = MatchingTaskResult();
  uint64_t num_pairs = 0;
  if (!in.Get(&out->image_id) || !in.GetCount(sizeof(int32_t), &num_pairs)) return Corrupt(kMatchingResult);
  for (uint64_t i = 0; i < num_pairs; ++i) {
    int32_t pair = 0;
    uint64_t accepted = 0;
    matching::PairMatches matches;
    if (!in.Get(&pair) || !in.Get(&matches.candidates) || !in.Get(&matches.selection) ||
        !in.GetCount(2 * sizeof(int), &accepted)) {
      return Corrupt(kMatchingResult);
    }
    matches.accepted.resize(accepted);
    for (matching::LineCandidate& c : matches.accepted) {
      if (!GetCandidate(&in, &c)) return Corrupt(kMatchingResult);
    }
    out->pairs.push_back(pair);
    out->matches.push_back(std::move(matches));
  }
  if (!in.AtEnd()) return Corrupt(kMatchingResult);
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
