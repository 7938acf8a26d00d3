// Line detection timings on VGG's model house (10 views, 768 x 576, grey): milliseconds per image
// for each detector, with and without LBD descriptors, the image already decoded, on one thread; and
// the whole DetectModelLines (decoding included) on 1 and 2 threads. Skipped with a message without the data
// (PLUCKER_SHARED_DIR, ../shared by default).
#include <benchmark/benchmark.h>

#ifdef PLUCKER_HAVE_OPENCV
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "plucker/opencv/model_line_detection.h"
#include "plucker/vgg/vgg_dataset.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker {
namespace {

struct House {
  std::string images_dir;
  vgg::VggImport imported;
  std::vector<cv::Mat> images;                                // by view
  std::vector<std::unique_ptr<opencv::DetectionView>> views;  // by view
  std::string error;
};

const House& LoadHouse() {
  static const House* house = [] {
    auto* h = new House;
    const std::string dir = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    h->images_dir = dir + "/images";
    if (!std::filesystem::exists(h->images_dir)) {
      h->error = "VGG model house not found at " + dir + " (../shared is absent)";
      return h;
    }
    auto data = vgg::ReadVggDataset(dir, &h->error);
    if (!data || !vgg::ImportVgg(*data, &h->imported, &h->error)) return h;
    for (const auto& [id, image] : h->imported.input.images) {
      h->images.push_back(cv::imread(h->images_dir + "/" + image.name, cv::IMREAD_GRAYSCALE));
      const auto map = h->imported.image_maps.find(id);
      h->views.push_back(
          std::make_unique<opencv::DetectionView>(h->imported.input.cameras.at(image.camera_id),
                                                  map == h->imported.image_maps.end() ? nullptr : &map->second, 0));
    }
    return h;
  }();
  return *house;
}

// One iteration = one image (the ten in turn).
void BM_DetectLines(benchmark::State& state, const char* detector, bool lbd) {
  const House& house = LoadHouse();
  if (!house.error.empty()) {
    state.SkipWithError(house.error.c_str());
    return;
  }
  opencv::LineDetectionOptions options;
  options.detector = detector;
  // One thread, OpenCV's own included: the time of one image on one core (detect-lines runs images in
  // parallel).
  const int opencv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
  size_t i = 0, segments = 0;
  std::string error;
  for (auto _ : state) {
    const size_t v = i++ % house.images.size();
    std::vector<opencv::ImageSegment> found;
    std::vector<colmap::LineDescriptor> descriptors;
    if (!opencv::DetectImageLines(house.images[v], *house.views[v], options, &found, lbd ? &descriptors : nullptr,
                                  &error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    segments += found.size();
    benchmark::DoNotOptimize(descriptors);
  }
  cv::setNumThreads(opencv_threads);
  state.counters["segments/image"] = static_cast<double>(segments) / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(BM_DetectLines, lsd, "lsd", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DetectLines, lsd_lbd, "lsd", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DetectLines, fld, "fld", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DetectLines, fld_lbd, "fld", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DetectLines, edlines, "edlines", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DetectLines, edlines_lbd, "edlines", true)->Unit(benchmark::kMillisecond);

// The library call of detect-lines on the whole house, decoding included; per image = time / 10.
void BM_DetectModelLines(benchmark::State& state) {
  const House& house = LoadHouse();
  if (!house.error.empty()) {
    state.SkipWithError(house.error.c_str());
    return;
  }
  opencv::LineDetectionOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    opencv::ModelLines lines;
    opencv::LineDetectionReport report;
    const Status status = opencv::DetectModelLines(house.imported.input, house.images_dir, house.imported.image_maps,
                                                   options, &lines, &report);
    if (!status.ok()) {
      state.SkipWithError(status.message().c_str());
      return;
    }
    benchmark::DoNotOptimize(lines);
  }
  state.counters["images"] = static_cast<double>(house.images.size());
}
BENCHMARK(BM_DetectModelLines)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace plucker
#endif  // PLUCKER_HAVE_OPENCV
