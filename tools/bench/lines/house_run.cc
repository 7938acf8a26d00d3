#include "house_run.h"

#include <iostream>

#include "plucker/evaluation/segment_transfer.h"
#include "plucker/vgg/vgg_dataset.h"

namespace plucker {
namespace line_bench {

double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool LoadHouse(const std::string& dir, House* house) {
  std::string error;
  const auto dataset = vgg::ReadVggDataset(dir, &error);
  if (!dataset || !vgg::ImportVgg(*dataset, &house->imported, &error)) {
    std::cerr << "plucker_line_bench: " << dir << ": " << error << "\n";
    return false;
  }
  house->model = house->imported.input;
  house->model.segments2D.clear();
  house->model.lines3D.clear();
  house->images = dir + "/images";
  return true;
}

evaluation::TrackScore ScoreOnHouse(const House& house, const colmap::Reconstruction& map,
                                    const colmap::LineMatches& matches) {
  const evaluation::SegmentLabels labels =
      evaluation::LabelSegmentsOnReference(house.imported.input, house.imported.reference.lines3D, map);
  return evaluation::ScoreLineTracks(map, labels, &matches);
}

bool RunHouse(const House& house, const colmap::Reconstruction& model, const colmap::ImageMaps& maps, bool vgg_cameras,
              steps::MapLinesOptions options, HouseRun* run, bool purify) {
  if (!purify) {
    options.map.matching.purity_outlier_px = 0.0;
    options.map.matching.purity_separation_px = 0.0;
  }
  colmap::Reconstruction& map = run->map;
  map = model;
  const Clock::time_point start = Clock::now();
  run->options = options;
  const Status status = steps::MapLines(&map, house.images, maps, options, &run->descriptors, &run->report);
  run->seconds = Seconds(start);
  if (!status.ok()) {
    std::cerr << "plucker_line_bench: " << status.message() << "\n";
    return false;
  }
  colmap::Reconstruction& judged = run->judged;
  colmap::LineMatches matches;
  const Status transferred = evaluation::TransferTracksByImageName(
      house.imported.input, vgg_cameras ? colmap::ImageMaps() : house.imported.image_maps, map,
      &run->report.map.matching.matches, &judged, &matches);
  if (!transferred.ok()) {
    std::cerr << "plucker_line_bench: " << transferred.message() << "\n";
    return false;
  }
  run->labels = evaluation::LabelSegmentsOnReference(house.imported.input, house.imported.reference.lines3D, judged);
  run->score = evaluation::ScoreLineTracks(judged, run->labels, &matches);
  return true;
}

bool ScoreWithJudge(const colmap::Reconstruction& judge, const HouseRun& run, evaluation::TrackScore* score) {
  colmap::Reconstruction judged;
  colmap::LineMatches matches;
  const Status transferred = evaluation::TransferTracksByImageName(judge, colmap::ImageMaps(), run.map,
                                                                   &run.report.map.matching.matches, &judged, &matches);
  if (!transferred.ok()) {
    std::cerr << "plucker_line_bench: --judge: " << transferred.message() << "\n";
    return false;
  }
  const evaluation::SegmentLabels labels = evaluation::LabelSegmentsOnReference(judge, judge.lines3D, judged);
  *score = evaluation::ScoreLineTracks(judged, labels, &matches);
  return true;
}

}  // namespace line_bench
}  // namespace plucker
