// The JSON of `plucker evaluate --json` / `run` (plucker/evaluation/evaluation_json.h): the published keys in
// their published order, numbers that read back bit-exactly, and no NaN or infinity ever written.
#include "plucker/evaluation/evaluation_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plucker/version.h"

namespace plucker::evaluation {
namespace {

using Json = nlohmann::ordered_json;

// Every key path in document order ("lines.per_line[].d_qr" once per array, from its first element).
void KeyPaths(const Json& value, const std::string& prefix, std::vector<std::string>* paths) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      paths->push_back(path);
      KeyPaths(it.value(), path, paths);
    }
  } else if (value.is_array() && !value.empty()) {
    KeyPaths(value.front(), prefix + "[]", paths);
  }
}

uint64_t Bits(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

evaluation::ModelEvaluation Sample() {
  evaluation::ModelEvaluation e;
  e.frame = evaluation::EvaluationFrame::kNormalized;
  e.aligned = true;
  e.alignment_rms_center = 0.1 + 0.2;  // 0.30000000000000004: needs 17 digits
  e.reference_lines = 3;
  e.reference_points = 2;
  evaluation::LineComparison line;
  line.id = 7;
  line.d_qr = 1.0 / 3.0;
  line.d_orth = 5e-324;  // the smallest subnormal
  line.d_euclid = std::numeric_limits<double>::max();
  line.angle_deg = 2.0 / 3.0;
  line.distance = 1e-300;
  line.endpoint_distance = 123456789.123456789;
  e.lines = {line, line};
  e.lines[1].id = 9;
  e.points = {{4, std::nextafter(1.0, 2.0)}};
  e.qr = {2, std::sqrt(2.0), std::acos(-1.0)};
  e.orth = {2, std::exp(1.0), 0.7};
  e.euclid = {2, 1e-17, 3e17};
  e.angle_deg = {2, 0.01, 0.02};
  e.distance = {2, 1.5, 2.5};
  e.endpoint = {2, 1.0 / 7.0, 6.0 / 7.0};
  e.point_error = {1, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0)};
  e.points_reprojection_px = {11, 0.49, 0.51};
  e.lines_reprojection_px = {22, 0.33, 0.34};
  e.reference_images = 3;
  e.cameras.images = {{"a.png", 1, 11, 0.005, 1.0 / 3.0}, {"b.png", 2, 12, 0.25, 2.0 / 3.0}};
  e.cameras.center = {2, 0.5, 0.5};
  e.cameras.rotation_deg = {2, 0.1, 0.1};
  e.cameras.max_center = 2.0 / 3.0;
  e.cameras.max_rotation_deg = 0.25;
  return e;
}

TEST(EvaluationJsonTest, KeysAndNestingAreThePublishedOnesInTheirOrder) {
  const Json json = Json::parse(EvaluationJson(Sample()));
  std::vector<std::string> paths;
  KeyPaths(json, "", &paths);
  // The keys and order of the hand-written writer of plucker 0.1.0, with plucker_version added first,
  // and the keys of geometric matching (issue 10) after them: lines.match, then alignment*.
  const std::vector<std::string> expected = {"plucker_version",
                                             "frame",
                                             "aligned",
                                             "alignment_rms_center",
                                             "lines",
                                             "lines.count",
                                             "lines.reference_count",
                                             "lines.rms_qr",
                                             "lines.median_qr",
                                             "lines.rms_orth",
                                             "lines.rms_euclid",
                                             "lines.median_angle_deg",
                                             "lines.rms_angle_deg",
                                             "lines.distance_rms",
                                             "lines.distance_median",
                                             "lines.endpoint_rms",
                                             "lines.endpoint_median",
                                             "lines.per_line",
                                             "lines.per_line[].id",
                                             "lines.per_line[].d_qr",
                                             "lines.per_line[].d_orth",
                                             "lines.per_line[].d_euclid",
                                             "lines.per_line[].angle_deg",
                                             "lines.per_line[].distance",
                                             "lines.per_line[].endpoint_distance",
                                             "lines.match",
                                             "points",
                                             "points.count",
                                             "points.reference_count",
                                             "points.rms_3d",
                                             "points.median_3d",
                                             "points.per_point",
                                             "points.per_point[].id",
                                             "points.per_point[].error",
                                             "points.unrelated_ids",
                                             "reprojection",
                                             "reprojection.points_rms_px",
                                             "reprojection.points_median_px",
                                             "reprojection.points_observations",
                                             "reprojection.lines_rms_px",
                                             "reprojection.lines_median_px",
                                             "reprojection.lines_endpoints",
                                             "alignment",
                                             "alignment_correspondences",
                                             "alignment_rms",
                                             "cameras",
                                             "cameras.count",
                                             "cameras.reference_count",
                                             "cameras.rms_center",
                                             "cameras.median_center",
                                             "cameras.max_center",
                                             "cameras.rms_rotation_deg",
                                             "cameras.median_rotation_deg",
                                             "cameras.max_rotation_deg",
                                             "cameras.per_image",
                                             "cameras.per_image[].name",
                                             "cameras.per_image[].reference_id",
                                             "cameras.per_image[].estimate_id",
                                             "cameras.per_image[].rotation_deg",
                                             "cameras.per_image[].center_error"};
  EXPECT_EQ(paths, expected);
  EXPECT_EQ(json["lines"]["match"], "ids");
  EXPECT_FALSE(json["lines"].contains("geometric"));
  EXPECT_EQ(json["plucker_version"], PLUCKER_VERSION_STRING);
  EXPECT_EQ(json["frame"], "normalized");
  EXPECT_EQ(json["aligned"], true);
  EXPECT_EQ(json["lines"]["count"], 2);
  EXPECT_EQ(json["lines"]["reference_count"], 3);
  ASSERT_EQ(json["lines"]["per_line"].size(), 2u);
  EXPECT_EQ(json["lines"]["per_line"][1]["id"], 9);
  EXPECT_EQ(json["points"]["per_point"][0]["id"], 4);
  EXPECT_EQ(json["reprojection"]["lines_endpoints"], 22);
  EXPECT_TRUE(json["lines"]["count"].is_number_integer());
  EXPECT_EQ(json["cameras"]["count"], 2);
  EXPECT_EQ(json["cameras"]["reference_count"], 3);
  EXPECT_EQ(json["cameras"]["per_image"][1]["name"], "b.png");
  EXPECT_EQ(json["cameras"]["per_image"][1]["estimate_id"], 12);
  EXPECT_EQ(json["cameras"]["per_image"][0]["rotation_deg"].get<double>(), 1.0 / 3.0);
}

TEST(EvaluationJsonTest, NumbersReadBackBitExactly) {
  const evaluation::ModelEvaluation e = Sample();
  const Json json = Json::parse(EvaluationJson(e));
  const Json& line = json["lines"]["per_line"][0];
  const std::vector<std::pair<double, Json>> pairs = {
      {e.alignment_rms_center, json["alignment_rms_center"]},
      {e.lines[0].d_qr, line["d_qr"]},
      {e.lines[0].d_orth, line["d_orth"]},
      {e.lines[0].d_euclid, line["d_euclid"]},
      {e.lines[0].angle_deg, line["angle_deg"]},
      {e.lines[0].distance, line["distance"]},
      {e.lines[0].endpoint_distance, line["endpoint_distance"]},
      {e.points[0].error, json["points"]["per_point"][0]["error"]},
      {e.qr.rms, json["lines"]["rms_qr"]},
      {e.qr.median, json["lines"]["median_qr"]},
      {e.euclid.rms, json["lines"]["rms_euclid"]},
      {e.endpoint.median, json["lines"]["endpoint_median"]},
      {e.point_error.median, json["points"]["median_3d"]},
      {e.lines_reprojection_px.median, json["reprojection"]["lines_median_px"]}};
  for (const auto& [written, read] : pairs) {
    ASSERT_TRUE(read.is_number_float()) << read;
    EXPECT_EQ(Bits(read.get<double>()), Bits(written)) << read << " vs " << written;
  }
  // The decimal text itself reads back exactly with strtod too (what a Python or C reader does).
  const std::string text = EvaluationJson(e);
  const size_t at = text.find("\"alignment_rms_center\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(Bits(std::strtod(text.c_str() + at + 24, nullptr)), Bits(0.1 + 0.2));
}

TEST(EvaluationJsonTest, NonFiniteNumbersAreNullWithAReason) {
  evaluation::ModelEvaluation e = Sample();
  e.qr.rms = std::numeric_limits<double>::quiet_NaN();
  e.lines[1].d_orth = std::numeric_limits<double>::infinity();
  e.points[0].error = -std::numeric_limits<double>::infinity();
  e.alignment_rms_center = std::nan("");
  const std::string text = EvaluationJson(e);
  const Json json = Json::parse(text);  // strict JSON: a NaN or Infinity literal would not parse
  EXPECT_TRUE(json["lines"]["rms_qr"].is_null());
  EXPECT_EQ(json["lines"]["rms_qr_reason"], "not a finite number (NaN)");
  EXPECT_TRUE(json["lines"]["per_line"][1]["d_orth"].is_null());
  EXPECT_EQ(json["lines"]["per_line"][1]["d_orth_reason"], "not a finite number (+Inf)");
  EXPECT_TRUE(json["points"]["per_point"][0]["error"].is_null());
  EXPECT_EQ(json["points"]["per_point"][0]["error_reason"], "not a finite number (-Inf)");
  EXPECT_TRUE(json["alignment_rms_center"].is_null());
  EXPECT_EQ(json["alignment_rms_center_reason"], "not a finite number (NaN)");
  // The finite siblings are untouched, and the reason sits right after its key.
  EXPECT_FALSE(json["lines"]["per_line"][0].contains("d_orth_reason"));
  EXPECT_TRUE(json["lines"]["median_qr"].is_number_float());
  std::vector<std::string> paths;
  KeyPaths(json["lines"], "", &paths);
  ASSERT_GE(paths.size(), 5u);
  EXPECT_EQ(paths[2], "rms_qr");
  EXPECT_EQ(paths[3], "rms_qr_reason");
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  EXPECT_EQ(text.find("Infinity"), std::string::npos);
}

TEST(EvaluationJsonTest, GeometricMatchHasTheIssuesKeysUnderLinesGeometric) {
  evaluation::ModelEvaluation e = Sample();
  e.lines.clear();
  e.qr = {};
  e.line_matching = evaluation::LineMatching::kGeometric;
  e.alignment = evaluation::AlignmentMethod::kPoints;
  evaluation::GeometricLineEvaluation& g = e.geometric;
  evaluation::LinePairComparison pair;
  pair.reference_id = 3;
  pair.estimate_id = 17;
  pair.metrics.d_qr = 1.0 / 3.0;
  pair.gate_distance = 0.25;
  pair.overlap = 0.75;
  g.pairs = {pair};
  g.unmatched_reference = {5};
  g.unmatched_estimate = {18, 19};
  g.qr = {1, 0.1 + 0.2, 0.3};
  g.coverage.tau = {0.001, 0.01};
  g.coverage.recall = {1.5, 2.5};
  g.coverage.recall_fraction = {0.5, std::numeric_limits<double>::quiet_NaN()};
  g.coverage.precision = {0.25, 0.75};
  g.coverage.inliers = {1, 2};
  g.scene_scale = 2.0;
  const Json json = Json::parse(EvaluationJson(e));
  EXPECT_EQ(json["lines"]["match"], "geometric");
  EXPECT_EQ(json["alignment"], "points");
  const Json& geometric = json["lines"]["geometric"];
  for (const char* key : {"matched", "unmatched_reference", "unmatched_estimate", "rms_qr", "rms_orth",
                          "median_angle_deg", "recall", "precision", "tau", "per_pair"}) {
    EXPECT_TRUE(geometric.contains(key)) << key;  // the keys the issue lists
  }
  EXPECT_EQ(geometric["matched"], 1);
  EXPECT_EQ(geometric["unmatched_reference"], Json::array({5}));
  EXPECT_EQ(geometric["unmatched_estimate"], Json::array({18, 19}));
  EXPECT_EQ(Bits(geometric["rms_qr"].get<double>()), Bits(0.1 + 0.2));
  EXPECT_EQ(geometric["tau"], Json::array({0.001, 0.01}));
  EXPECT_EQ(geometric["recall"], Json::array({1.5, 2.5}));
  EXPECT_EQ(geometric["precision"], Json::array({0.25, 0.75}));
  EXPECT_EQ(geometric["inliers"], Json::array({1, 2}));
  EXPECT_TRUE(geometric["recall_fraction"][1].is_null());
  EXPECT_EQ(geometric["recall_fraction_reason"]["1"], "not a finite number (NaN)");
  ASSERT_EQ(geometric["per_pair"].size(), 1u);
  EXPECT_EQ(geometric["per_pair"][0]["reference_id"], 3);
  EXPECT_EQ(geometric["per_pair"][0]["estimate_id"], 17);
  EXPECT_EQ(geometric["per_pair"][0]["overlap"], 0.75);
  EXPECT_EQ(json["lines"]["count"], 0);
}

evaluation::SurfaceEvaluation SampleSurface() {
  evaluation::SurfaceEvaluation s;
  s.evaluated = true;
  s.kind = ReferenceSurface::Kind::kTriangles;
  s.reference_size = 4;
  s.unit = evaluation::SurfaceUnit::kMm;
  s.tau = {1, 5};
  s.tau_model = {0.001, 0.005};
  s.min_views = 4;
  s.lines = 3;
  s.kept = 2;
  s.kept_length = 2.5;
  s.recall = {1.0 / 3.0, 2.5};
  s.precision = {0.5, 1.0};
  s.length_precision = {1.0 / 7.5, 1.0};
  s.inliers = {1, 2};
  s.distance = {2, 0.002, 0.001};
  s.fewer_than_2_views = 1;
  for (size_t b = 0; b < evaluation::TrackLengthBinStarts().size(); ++b) {
    evaluation::TrackLengthBin bin;
    bin.min_views = evaluation::TrackLengthBinStarts()[b];
    bin.max_views =
        b + 1 < evaluation::TrackLengthBinStarts().size() ? evaluation::TrackLengthBinStarts()[b + 1] - 1 : -1;
    bin.recall = {0.0, 0.0};
    bin.inliers = {0, 0};
    s.track_lengths.push_back(bin);
  }
  s.track_lengths[3].lines = 2;
  s.track_lengths[3].length = 2.5;
  s.track_lengths[3].recall = {1.0 / 3.0, 2.5};
  s.track_lengths[3].inliers = {1, 2};
  s.per_line = {{1, 5, true, 1.0, 0.001, {1.0 / 3.0, 1.0}},
                {2, 6, true, 1.5, 0.003, {0.0, 1.5}},
                {3, 1, false, 0.5, 0.25, {0.0, 0.0}}};
  return s;
}

TEST(EvaluationJsonTest, ASurfaceIsUnderLinesSurfaceLastWithTheIssuesKeys) {
  evaluation::ModelEvaluation e = Sample();
  e.surface = SampleSurface();
  const Json json = Json::parse(EvaluationJson(e));
  std::vector<std::string> paths;
  KeyPaths(json["lines"], "", &paths);
  const std::vector<std::string> surface_keys = {"surface",
                                                 "surface.reference",
                                                 "surface.reference_size",
                                                 "surface.unit",
                                                 "surface.tau",
                                                 "surface.tau_model",
                                                 "surface.method",
                                                 "surface.samples",
                                                 "surface.min_views",
                                                 "surface.min_views_applied",
                                                 "surface.lines",
                                                 "surface.kept",
                                                 "surface.kept_length",
                                                 "surface.recall",
                                                 "surface.precision",
                                                 "surface.length_precision",
                                                 "surface.inliers",
                                                 "surface.distance_rms",
                                                 "surface.distance_median",
                                                 "surface.fewer_than_2_views",
                                                 "surface.track_lengths",
                                                 "surface.track_lengths.bins",
                                                 "surface.track_lengths.min_views",
                                                 "surface.track_lengths.lines",
                                                 "surface.track_lengths.length",
                                                 "surface.track_lengths.recall",
                                                 "surface.track_lengths.inliers",
                                                 "surface.per_line",
                                                 "surface.per_line[].id",
                                                 "surface.per_line[].views",
                                                 "surface.per_line[].kept",
                                                 "surface.per_line[].length",
                                                 "surface.per_line[].distance",
                                                 "surface.per_line[].within"};
  ASSERT_GE(paths.size(), surface_keys.size());
  EXPECT_EQ(std::vector<std::string>(paths.end() - surface_keys.size(), paths.end()), surface_keys);
  EXPECT_EQ(paths[paths.size() - surface_keys.size() - 1], "match") << "appended after the earlier keys";
  // The rest of the document is the one without a surface.
  Json without = json;
  without["lines"].erase("surface");
  EXPECT_EQ(without.dump(), Json::parse(EvaluationJson(Sample())).dump());
  const Json& s = json["lines"]["surface"];
  EXPECT_EQ(s["reference"], "mesh");
  EXPECT_EQ(s["unit"], "mm");
  EXPECT_EQ(s["method"], "exact");
  EXPECT_EQ(s["tau"], Json::array({1, 5}));
  EXPECT_EQ(Bits(s["recall"][0].get<double>()), Bits(1.0 / 3.0));
  EXPECT_EQ(s["precision"], Json::array({0.5, 1.0}));
  EXPECT_EQ(s["track_lengths"]["bins"], Json::array({"2", "3", "4", "5-9", "10-19", "20-49", ">=50"}));
  EXPECT_EQ(s["track_lengths"]["lines"], Json::array({0, 0, 0, 2, 0, 0, 0}));
  EXPECT_EQ(s["track_lengths"]["recall"][3][1], 2.5);
  EXPECT_EQ(s["per_line"][2]["kept"], false);
  EXPECT_EQ(s["per_line"][0]["within"][1], 1.0);
}

TEST(EvaluationJsonTest, AgainstASurfaceAloneTheDocumentIsTheSurfacePart) {
  evaluation::ModelEvaluation e;
  e.reference_model = false;
  e.surface = SampleSurface();
  e.surface.kind = ReferenceSurface::Kind::kPoints;
  e.surface.samples = 1000;
  e.surface.min_views_applied = false;
  e.surface.min_views_not_applied = "no tracks";
  e.surface.kept = 0;
  e.surface.kept_length = 0.0;
  e.surface.precision = {std::nan(""), std::nan("")};
  e.surface.length_precision = e.surface.precision;
  e.surface.distance = {};
  const std::string text = EvaluationJson(e);
  const Json json = Json::parse(text);
  std::vector<std::string> root;
  for (auto it = json.begin(); it != json.end(); ++it) root.push_back(it.key());
  EXPECT_EQ(root, (std::vector<std::string>{"plucker_version", "frame", "aligned", "lines", "alignment"}));
  EXPECT_EQ(json["lines"].size(), 1u);
  const Json& s = json["lines"]["surface"];
  EXPECT_EQ(s["reference"], "points");
  EXPECT_EQ(s["method"], "sampled");
  EXPECT_EQ(s["samples"], 1000);
  EXPECT_EQ(s["min_views_applied"], false);
  EXPECT_EQ(s["min_views_applied_reason"], "no tracks");
  EXPECT_TRUE(s["precision"][0].is_null());
  EXPECT_EQ(s["precision_reason"]["1"], "no line is kept (none has at least min_views views)");
  EXPECT_EQ(s["length_precision_reason"]["0"], "no line is kept (none has at least min_views views)");
  EXPECT_TRUE(s["distance_rms"].is_null());
  EXPECT_EQ(s["distance_rms_reason"], "no line is kept");
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(EvaluationJsonTest, EmptyEvaluationIsValidJsonWithEmptyArrays) {
  const Json json = Json::parse(EvaluationJson(evaluation::ModelEvaluation()));
  EXPECT_TRUE(json["lines"]["per_line"].is_array());
  EXPECT_TRUE(json["lines"]["per_line"].empty());
  EXPECT_TRUE(json["points"]["per_point"].is_array());
  EXPECT_EQ(json["frame"], "world");
  EXPECT_EQ(EvaluationJson(evaluation::ModelEvaluation()).back(), '\n');
}

}  // namespace
}  // namespace plucker::evaluation
