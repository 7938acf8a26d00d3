// The line map subcommands end to end, as a user runs them: evaluate --match geometric, export,
// import-lines and render, on a simulated scene and on VGG's model house (skipped without the data),
// with the bad inputs the issue lists (empty maps, a map with NaN, a reference with no lines, unknown
// formats, truncated files): a message naming the file and a non-zero exit.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#endif

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/formats/line_map_ply.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

class LineMapCliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_line_map_cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // A simulated scene, triangulated: Path("sim/reference") and Path("est").
  void Simulate() {
    CommandResult run = RunPlucker("simulate --quiet --views 6 --lines 20 --points 40 --output " + Path("sim"));
    ASSERT_EQ(run.status, 0) << run.output;
    run = RunPlucker("triangulate --quiet --input " + Path("sim/input") + " --output " + Path("est"));
    ASSERT_EQ(run.status, 0) << run.output;
  }
  // VGG's house imported and run: Path("house/reference"), Path("house/run"). False without the data.
  bool House() {
    const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    if (!fs::exists(data)) return false;
    CommandResult run = RunPlucker("import-vgg --quiet --input " + data + " --output " + Path("house"));
    EXPECT_EQ(run.status, 0) << run.output;
    run = RunPlucker("run --quiet --input " + Path("house/input") + " --output " + Path("house/run"));
    EXPECT_EQ(run.status, 0) << run.output;
    return true;
  }
  fs::path dir_;
};

colmap::Reconstruction Read(const std::string& dir) {
  colmap::Reconstruction model;
  const Status status = colmap::ReadModel(dir, &model);
  EXPECT_TRUE(status.ok()) << status.message();
  return model;
}

double RelativeDifference(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() / std::max(1e-300, b.norm());
}

TEST_F(LineMapCliTest, HouseExportsToObjAndPlyAndReadsBack) {
  if (!House()) GTEST_SKIP() << "VGG data not found (../shared is absent)";
  const colmap::Reconstruction house = Read(Path("house/run"));
  CommandResult run =
      RunPlucker("export --quiet --points --input " + Path("house/run") + " --output " + Path("house.obj"));
  ASSERT_EQ(run.status, 0) << run.output;
  run = RunPlucker("import-lines --quiet --format obj --input " + Path("house.obj") + " --output " + Path("from_obj"));
  ASSERT_EQ(run.status, 0) << run.output;
  const colmap::Reconstruction from_obj = Read(Path("from_obj"));
  ASSERT_EQ(from_obj.lines3D.size(), house.lines3D.size());
  auto imported = from_obj.lines3D.begin();
  for (const auto& [id, line] : house.lines3D) {  // OBJ segment k is the k-th line by LINE3D_ID
    EXPECT_LE(RelativeDifference(imported->second.p1, line.p1), 1e-12) << id;
    EXPECT_LE(RelativeDifference(imported->second.p2, line.p2), 1e-12) << id;
    // The Plücker line is rebuilt from the endpoints: the same line as the model's.
    EXPECT_LE(1.0 - std::abs(imported->second.line.coords().dot(line.line.coords())), 1e-12) << id;
    ++imported;
  }
  run = RunPlucker("export --quiet --points --input " + Path("house/run") + " --output " + Path("house.ply"));
  ASSERT_EQ(run.status, 0) << run.output;
  formats::LineMapFile ply;
  const Status status = formats::ReadLineMapPly(Path("house.ply"), &ply);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(ply.segments.size(), house.lines3D.size());
  EXPECT_EQ(ply.points.size(), house.points3D.size());
  size_t k = 0;
  for (const auto& [id, line] : house.lines3D) {
    EXPECT_EQ(ply.segments[k].id, id);
    EXPECT_EQ(ply.segments[k].p1, line.p1);
    EXPECT_EQ(ply.segments[k].p2, line.p2);
    EXPECT_EQ(ply.segments[k].track_length, static_cast<int>(line.track.size()));
    ++k;
  }
  // And import-lines takes the PLY too, ids kept.
  run = RunPlucker("import-lines --quiet --input " + Path("house.ply") + " --output " + Path("from_ply"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(Read(Path("from_ply")).lines3D.begin()->first, house.lines3D.begin()->first);
}

TEST_F(LineMapCliTest, HouseGeometricMatchGivesTheIdMatchedDqr) {
  if (!House()) GTEST_SKIP() << "VGG data not found (../shared is absent)";
  const std::string models = " --reference " + Path("house/reference") + " --estimate " + Path("house/run");
  CommandResult run = RunPlucker("evaluate" + models + " --json " + Path("ids.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("30 of 30 matched by LINE3D_ID"), std::string::npos) << run.output;
  run = RunPlucker("evaluate --match geometric" + models + " --json " + Path("geometric.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("matched by geometry: 30 pairs"), std::string::npos) << run.output;
  const Json ids = Json::parse(ReadWholeFile(Path("ids.json")));
  const Json geometric = Json::parse(ReadWholeFile(Path("geometric.json")));
  EXPECT_EQ(ids["lines"]["match"], "ids");
  EXPECT_EQ(geometric["lines"]["match"], "geometric");
  const Json& g = geometric["lines"]["geometric"];
  ASSERT_EQ(g["per_pair"].size(), ids["lines"]["per_line"].size());
  for (size_t k = 0; k < g["per_pair"].size(); ++k) {
    EXPECT_EQ(g["per_pair"][k]["reference_id"], ids["lines"]["per_line"][k]["id"]);
    EXPECT_EQ(g["per_pair"][k]["estimate_id"], ids["lines"]["per_line"][k]["id"]);
    EXPECT_EQ(g["per_pair"][k]["d_qr"].get<double>(), ids["lines"]["per_line"][k]["d_qr"].get<double>());
  }
  EXPECT_EQ(g["tau"].size(), 3u);
  EXPECT_EQ(g["recall"].size(), 3u);
  EXPECT_EQ(g["precision"].size(), 3u);
}

TEST_F(LineMapCliTest, AnImportedMapIsEvaluatedByGeometryWithoutCameras) {
  Simulate();
  CommandResult run = RunPlucker("export --quiet --input " + Path("est") + " --output " + Path("est.obj"));
  ASSERT_EQ(run.status, 0) << run.output;
  run = RunPlucker("import-lines --quiet --input " + Path("est.obj") + " --output " + Path("imported"));
  ASSERT_EQ(run.status, 0) << run.output;
  // auto: the import has no tracks, so ids mean nothing and geometry is used (and said).
  run = RunPlucker("evaluate --align none --reference " + Path("sim/reference") + " --estimate " + Path("imported"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("matched by geometry: 20 pairs; unmatched 0 of 20 reference, 0 of 20 estimated"),
            std::string::npos)
      << run.output;
  // --align cameras with a map that has no cameras: not aligned (said by the header), still evaluated.
  run =
      RunPlucker("evaluate --match geometric --reference " + Path("sim/reference") + " --estimate " + Path("imported"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("evaluation (world frame, NOT aligned (--align cameras): no images (by NAME) are in both "
                            "models; 3 are needed; compared as given)\n"),
            std::string::npos)
      << run.output;
  run = RunPlucker("evaluate --align none --no-align --reference " + Path("sim/reference") + " --estimate " +
                   Path("imported"));
  EXPECT_EQ(run.status, 2) << run.output;
}

#ifdef PLUCKER_HAVE_OPENCV
TEST_F(LineMapCliTest, RenderWritesAPngOfTheRequestedView) {
  Simulate();
  for (const char* view : {"top", "front", "side", "camera:1"}) {
    const std::string png = Path(std::string("view_") + (view[0] == 'c' ? "camera" : view) + ".png");
    const CommandResult run = RunPlucker("render --quiet --width 640 --height 480 --view " + std::string(view) +
                                         " --input " + Path("est") + " --output " + png);
    ASSERT_EQ(run.status, 0) << run.output;
    const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << png;
    EXPECT_EQ(image.cols, 640);
    if (view[0] != 'c') {
      EXPECT_EQ(image.rows, 480);
    }
  }
  CommandResult run = RunPlucker("render --quiet --input " + Path("est") + " --output " + Path("view_top.png"));
  EXPECT_EQ(run.status, 1) << "exists: needs --overwrite";
  EXPECT_NE(run.output.find("exists (pass --overwrite to replace it)"), std::string::npos) << run.output;
  run = RunPlucker("render --view camera:99 --input " + Path("est") + " --output " + Path("x.png"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("est") + ": image 99 is not in the model"), std::string::npos) << run.output;
  run = RunPlucker("render --view bottom --input " + Path("est") + " --output " + Path("x.png"));
  EXPECT_EQ(run.status, 2) << run.output;
  run = RunPlucker("render --input " + Path("est") + " --output " + Path("est/lines3D.txt") + " --overwrite");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("is inside the input " + Path("est") + "; inputs are never written"), std::string::npos)
      << run.output;
}
#endif

TEST_F(LineMapCliTest, BadInputIsNamedAndExitsNonZero) {
  Simulate();
  // A reference with no lines (the simulated input has tracks but no triangulated lines).
  CommandResult run =
      RunPlucker("evaluate --match geometric --reference " + Path("sim/input") + " --estimate " + Path("est"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("sim/input") + ": the reference has no 3D lines"), std::string::npos) << run.output;
  run = RunPlucker("evaluate --match geometric --reference " + Path("est") + " --estimate " + Path("sim/input"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("sim/input") + ": the estimate has no 3D lines"), std::string::npos) << run.output;
  // An empty map cannot be exported.
  run = RunPlucker("export --input " + Path("sim/input") + " --output " + Path("x.obj"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("sim/input") + ": the model has no 3D lines"), std::string::npos) << run.output;
  // Unknown formats.
  run = RunPlucker("export --input " + Path("est") + " --output " + Path("x.stl"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("cannot tell the format from the name"), std::string::npos) << run.output;
  run = RunPlucker("import-lines --format dxf --input " + Path("x.dxf") + " --output " + Path("m"));
  EXPECT_EQ(run.status, 2) << run.output;
  run = RunPlucker("import-lines --input " + Path("alltracks.txt") + " --output " + Path("m"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("give --format limap|line3dpp|obj|ply|vgg-l3d"), std::string::npos) << run.output;
  // A truncated file, a map with NaN.
  ASSERT_EQ(RunPlucker("export --quiet --input " + Path("est") + " --output " + Path("est.obj")).status, 0);
  const std::string obj = ReadWholeFile(Path("est.obj"));
  {
    std::ofstream(Path("truncated.obj")) << obj.substr(0, obj.find("\nl ") + 1) << "l 1 2\nl 3 4\nl 5 600\n";
    std::ofstream(Path("nan.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                                      "property double z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                                      "end_header\n0 0 0\nnan 1 1\n0 1\n";
  }
  run = RunPlucker("import-lines --input " + Path("truncated.obj") + " --output " + Path("m1"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("truncated.obj") + ":"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("vertex 600 does not exist"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("m1/lines3D.txt")));
  run = RunPlucker("import-lines --input " + Path("nan.ply") + " --output " + Path("m2"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("nan.ply") + ":12: vertex 1 x: 'nan' is not finite"), std::string::npos) << run.output;
  // A NaN in a model's line file is refused by its reader, with the line.
  ASSERT_EQ(RunPlucker("import-lines --quiet --input " + Path("est.obj") + " --output " + Path("m3")).status, 0);
  std::string lines3D = ReadWholeFile(Path("m3/lines3D.txt"));
  const size_t row = lines3D.find("\n1 ");
  ASSERT_NE(row, std::string::npos);
  const size_t field = lines3D.find(' ', row + 3);
  lines3D.replace(row + 3, field - row - 3, "nan");
  std::ofstream(Path("m3/lines3D.txt")) << lines3D;
  run = RunPlucker("evaluate --reference " + Path("sim/reference") + " --estimate " + Path("m3"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("m3") + "/lines3D.txt:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("is not finite"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace plucker::testing
