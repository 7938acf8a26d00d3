#include "house_run.h"

#include <iostream>
#include <map>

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

namespace {

// `map`'s segments and tracks taken to `reference`'s images (segment_transfer.h, through
// `reference_maps`), labelled on its segments and lines and scored. False (and a message on stderr,
// after `what`) when the transfer fails.
bool JudgeOnReference(const colmap::Reconstruction& reference, const colmap::ImageMaps& reference_maps,
                      const std::map<colmap::line3D_t, colmap::Line3D>& reference_lines,
                      const colmap::Reconstruction& map, const colmap::LineMatches& matches, const char* what,
                      colmap::Reconstruction* judged, evaluation::SegmentLabels* labels,
                      evaluation::TrackScore* score) {
  colmap::LineMatches judged_matches;
  const Status transferred =
      evaluation::TransferTracksByImageName(reference, reference_maps, map, &matches, judged, &judged_matches);
  if (!transferred.ok()) {
    std::cerr << "plucker_line_bench: " << what << transferred.message() << "\n";
    return false;
  }
  *labels = evaluation::LabelSegmentsOnReference(reference, reference_lines, *judged);
  *score = evaluation::ScoreLineTracks(*judged, *labels, &judged_matches);
  return true;
}

}  // namespace

bool RunHouse(const House& house, const colmap::Reconstruction& model, const colmap::ImageMaps& maps, bool vgg_cameras,
              steps::MapLinesOptions options, HouseRun* run, bool purify) {
  if (!purify) {  // no purity test at all: the matcher's pass and the line map's descriptor test
    matching::SwitchOffPurification(&options.map.matching);
    options.map.matching.purity_descriptor_margin = 0;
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
  if (!JudgeOnReference(house.imported.input, vgg_cameras ? colmap::ImageMaps() : house.imported.image_maps,
                        house.imported.reference.lines3D, map, run->report.map.matching.matches, "", &run->judged,
                        &run->labels, &run->score))
    return false;
  evaluation::TrackScoringOptions annotated_only;
  annotated_only.judge_unannotated_views = false;
  run->score_annotated_views = evaluation::ScoreLineTracks(run->judged, run->labels, nullptr, annotated_only);
  return true;
}

bool ScoreWithJudge(const colmap::Reconstruction& judge, const HouseRun& run, evaluation::TrackScore* score) {
  colmap::Reconstruction judged;
  evaluation::SegmentLabels labels;
  return JudgeOnReference(judge, colmap::ImageMaps(), judge.lines3D, run.map, run.report.map.matching.matches,
                          "--judge: ", &judged, &labels, score);
}

}  // namespace line_bench
}  // namespace plucker
