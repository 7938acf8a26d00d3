// End-to-end tests of the `plucker` command line (build/bin/plucker), run as a user would.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace {

namespace fs = std::filesystem;

using plucker::testing::CommandResult;

CommandResult Plucker(const std::string& args) { return plucker::testing::RunPlucker(args); }

std::string Slurp(const fs::path& path) { return plucker::testing::ReadWholeFile(path); }

std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files[entry.path().string()] = Slurp(entry.path());
  }
  return files;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CliTest, DemoRunsThePipelineOnItsDefault) {
  const CommandResult run = Plucker("demo --quiet");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("evaluation"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("40 of 40 matched"), std::string::npos) << run.output;
}

TEST_F(CliTest, RunNeverWritesItsInputAndRefusesANonEmptyOutput) {
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  const auto before = Snapshot(Path("sim/input"));
  const CommandResult first = Plucker("run --quiet --input " + Path("sim/input") + " --output " + Path("out"));
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_TRUE(fs::exists(Path("out/lines3D.txt")));
  EXPECT_TRUE(fs::exists(Path("out/evaluation.json")));
  EXPECT_EQ(Snapshot(Path("sim/input")), before);

  const CommandResult again = Plucker("run --quiet --input " + Path("sim/input") + " --output " + Path("out"));
  EXPECT_NE(again.status, 0);
  EXPECT_NE(again.output.find("is not empty (pass --overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(Plucker("run --quiet --overwrite --input " + Path("sim/input") + " --output " + Path("out")).status, 0);

  const CommandResult onto_input =
      Plucker("run --quiet --overwrite --input " + Path("sim/input") + " --output " + Path("sim/input"));
  EXPECT_NE(onto_input.status, 0);
  EXPECT_NE(onto_input.output.find("inputs are never written"), std::string::npos) << onto_input.output;
  EXPECT_EQ(Snapshot(Path("sim/input")), before);
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(Path("out"))) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(CliTest, CorruptInputNamesTheFileAndLine) {
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  std::string cameras = Slurp(Path("sim/input/cameras.txt"));
  const size_t row = cameras.find("\n1 PINHOLE");
  ASSERT_NE(row, std::string::npos) << cameras;
  cameras.replace(row + 1, 9, "1 PINHOLE x");
  std::ofstream(Path("sim/input/cameras.txt")) << cameras;
  const CommandResult run = Plucker("run --quiet --input " + Path("sim/input") + " --output " + Path("out"));
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("cameras.txt:"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("out/lines3D.txt")));
}

TEST_F(CliTest, UnknownOptionsAndMethodsAreRefused) {
  CommandResult run = Plucker("run --input a --output b --bogus 1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("unknown option --bogus"), std::string::npos) << run.output;
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  run = Plucker("triangulate --input " + Path("sim/input") + " --output " + Path("out") + " --lines optb");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("unknown line triangulation method 'optb' (known: lin, lina, opta, opta-enum, ml)"),
            std::string::npos)
      << run.output;
  run = Plucker("nonsense");
  EXPECT_EQ(run.status, 2);
  for (const char* sub : {"demo", "simulate", "triangulate", "run", "evaluate", "convert", "import-vgg", "experiment",
                          "vgg-lines", "vgg-points"}) {
    EXPECT_EQ(Plucker(std::string(sub) + " --help").status, 0) << sub;
  }
}

TEST_F(CliTest, ConvertRoundTripsBinaryAndText) {
  ASSERT_EQ(Plucker("simulate --quiet --camera OPENCV --segment-samples 2 --output " + Path("sim")).status, 0);
  ASSERT_EQ(Plucker("convert --input " + Path("sim/input") + " --output " + Path("bin") + " --format bin").status, 0);
  EXPECT_TRUE(fs::exists(Path("bin/cameras.bin")));
  ASSERT_EQ(Plucker("convert --input " + Path("bin") + " --output " + Path("txt") + " --format txt").status, 0);
  for (const char* file :
       {"cameras.txt", "images.txt", "points3D.txt", "lines2D.txt", "lines3D.txt", "lines2D_samples.txt"}) {
    EXPECT_EQ(Slurp(Path(std::string("txt/") + file)), Slurp(Path(std::string("sim/input/") + file))) << file;
  }
}

// Segments' samples from the simulator reach the adjustment when intrinsics are free, and only then.
TEST_F(CliTest, SimulatedSegmentSamplesReachTheAdjustmentWithFreeIntrinsics) {
  ASSERT_EQ(Plucker("simulate --quiet --camera SIMPLE_RADIAL --segment-samples 3 --output " + Path("sim")).status, 0);
  EXPECT_TRUE(fs::exists(Path("sim/input/lines2D_samples.txt")));
  const CommandResult free = Plucker("run --input " + Path("sim/input") + " --output " + Path("free") +
                                     " --refine-poses --refine-intrinsics --threads 1");
  ASSERT_EQ(free.status, 0) << free.output;
  EXPECT_NE(free.output.find("interior samples"), std::string::npos) << free.output;
  EXPECT_EQ(Slurp(Path("free/lines2D_samples.txt")), Slurp(Path("sim/input/lines2D_samples.txt")));
  const CommandResult held =
      Plucker("run --input " + Path("sim/input") + " --output " + Path("held") + " --refine-poses --threads 1");
  ASSERT_EQ(held.status, 0) << held.output;
  EXPECT_EQ(held.output.find("interior sample"), std::string::npos) << held.output;
}

TEST_F(CliTest, EvaluateWritesJsonWithTheDocumentedKeys) {
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  ASSERT_EQ(Plucker("triangulate --quiet --input " + Path("sim/input") + " --output " + Path("est")).status, 0);
  const CommandResult run = Plucker("evaluate --reference " + Path("sim/reference") + " --estimate " + Path("est") +
                                    " --frame normalized --json " + Path("e.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  const std::string json = Slurp(Path("e.json"));
  for (const char* key :
       {"\"frame\": \"normalized\"", "\"lines\"", "\"count\"", "\"rms_qr\"", "\"rms_orth\"", "\"rms_euclid\"",
        "\"median_angle_deg\"", "\"per_line\"", "\"d_qr\"", "\"d_orth\"", "\"d_euclid\"", "\"angle_deg\"",
        "\"distance\"", "\"points\"", "\"rms_3d\"", "\"reprojection\"", "\"points_rms_px\"", "\"lines_rms_px\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(json.find("nan"), std::string::npos);
  EXPECT_EQ(json.find("inf"), std::string::npos);
}

TEST_F(CliTest, VggSetsRunEndToEnd) {
  for (const char* set : {"model_house", "corridor"}) {
    const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/" + set;
    if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
    const std::string out = Path(set);
    CommandResult run = Plucker("import-vgg --quiet --input " + data + " --output " + out);
    ASSERT_EQ(run.status, 0) << run.output;
    run = Plucker("run --quiet --input " + out + "/input --output " + out + "/estimate");
    ASSERT_EQ(run.status, 0) << run.output;
    std::cout << set << ":\n" << run.output;
    const std::string json = Slurp(out + "/estimate/evaluation.json");
    const size_t at = json.find("\"lines_rms_px\": ");
    ASSERT_NE(at, std::string::npos);
    const double lines_rms = std::stod(json.substr(at + 16));
    // VGG's own lines reproject at 0.565 px (house) and 0.309 px (corridor): see docs/results.md.
    EXPECT_LT(lines_rms, std::string(set) == "corridor" ? 0.34 : 0.6) << set;
  }
}

TEST_F(CliTest, RunSkipsARefinementThatWouldMoveNothingAndSaysSo) {
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  CommandResult run = Plucker("run --input " + Path("sim/input") + " --output " + Path("skipped"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("refinement skipped: it would move nothing"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("bundle adjustment:"), std::string::npos) << run.output;
  // A robust loss changes each point's and line's minimum: then it refines.
  run = Plucker("run --loss huber --input " + Path("sim/input") + " --output " + Path("refined"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(run.output.find("refinement skipped"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("bundle adjustment:"), std::string::npos) << run.output;
}

TEST_F(CliTest, RunRefinesPerturbedPosesAndEvaluatesAligned) {
  ASSERT_EQ(Plucker("simulate --quiet --pose-noise 1 --output " + Path("sim")).status, 0);
  const CommandResult fixed =
      Plucker("run --quiet --no-refine --input " + Path("sim/input") + " --output " + Path("fixed"));
  ASSERT_EQ(fixed.status, 0) << fixed.output;
  const CommandResult refined = Plucker("run --quiet --refine-poses --loss huber:2 --input " + Path("sim/input") +
                                        " --output " + Path("refined"));
  ASSERT_EQ(refined.status, 0) << refined.output;
  auto number = [](const std::string& json, const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(json.substr(at + key.size() + 4));
  };
  const std::string before = Slurp(Path("fixed/evaluation.json")), after = Slurp(Path("refined/evaluation.json"));
  EXPECT_NE(after.find("\"aligned\": true"), std::string::npos);
  // Refining the 1° pose errors away: reprojection drops below the 0.5 px noise, and the lines get closer.
  EXPECT_LT(number(after, "lines_rms_px"), 0.5);
  EXPECT_GT(number(before, "lines_rms_px"), number(after, "lines_rms_px"));
  EXPECT_LT(number(after, "rms_qr"), number(before, "rms_qr"));
}

TEST_F(CliTest, RefineRefusesBadOptions) {
  ASSERT_EQ(Plucker("simulate --quiet --output " + Path("sim")).status, 0);
  CommandResult run = Plucker("refine --input " + Path("sim/input") + " --output " + Path("out") + " --loss tukey");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--loss must be auto, none, huber[:PX] or cauchy[:PX]"), std::string::npos) << run.output;
  run = Plucker("refine --input " + Path("sim/input") + " --output " + Path("out") + " --loss huber:-1");
  EXPECT_EQ(run.status, 2);
  run = Plucker("refine --input " + Path("sim/input") + " --output " + Path("out") + " --solver cholesky");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--solver must be auto, sparse_schur, dense_schur or iterative_schur"), std::string::npos)
      << run.output;
  run = Plucker("refine --quiet --input " + Path("sim/input") + " --output " + Path("out") +
                " --loss cauchy:1.5 --solver iterative_schur");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(Path("out/lines3D.txt")));  // untriangulated tracks stay untriangulated: no rows
}

TEST_F(CliTest, OverlayDrawsTheModelOnModelHouse) {
  const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
  ASSERT_EQ(Plucker("import-vgg --quiet --input " + data + " --output " + Path("house")).status, 0);
  ASSERT_EQ(Plucker("run --quiet --input " + Path("house/input") + " --output " + Path("house/est")).status, 0);
  EXPECT_TRUE(fs::exists(Path("house/est/image_maps.txt")));  // carried from the input
  const CommandResult run = Plucker("overlay --quiet --model " + Path("house/est") + " --images " + data +
                                    "/images --output " + Path("overlay"));
  if (run.output.find("has no OpenCV") != std::string::npos) GTEST_SKIP() << run.output;
  ASSERT_EQ(run.status, 0) << run.output;
  for (int v = 0; v < 10; ++v) {
    char name[32];
    std::snprintf(name, sizeof(name), "house.%03d.pgm.png", v);
    const fs::path png = Path("overlay") + "/" + name;
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(Slurp(png).substr(1, 3), "PNG");
  }
  const CommandResult missing = Plucker("overlay --quiet --model " + Path("house/est") + " --images " +
                                        Path("nowhere") + " --output " + Path("overlay2"));
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("): no such file"), std::string::npos) << missing.output;
}

TEST_F(CliTest, DetectLinesOnModelHouse) {
  const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
  ASSERT_EQ(Plucker("import-vgg --quiet --input " + data + " --output " + Path("house")).status, 0);
  const auto input_before = Snapshot(Path("house/input"));
  const CommandResult run = Plucker("detect-lines --input " + Path("house/input") + " --images " + data +
                                    "/images --output " + Path("det") + " --threads 2");
  if (run.output.find("has no OpenCV") != std::string::npos) GTEST_SKIP() << run.output;
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("detect-lines: 10 images, "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the input's 1031 segments (30 line tracks, 0 triangulated) are replaced"),
            std::string::npos)
      << run.output;                                           // VGG's own segments
  EXPECT_TRUE(Snapshot(Path("house/input")) == input_before);  // the input is never written
  for (const char* file : {"cameras.txt", "images.txt", "points3D.txt", "lines2D.txt", "lines3D.txt",
                           "lines2D_descriptors.bin", "image_maps.txt"}) {
    EXPECT_TRUE(fs::exists(Path("det/") + file)) << file;
  }
  // Every segment is in no track, and there are many per image.
  std::istringstream lines2D(Slurp(Path("det/lines2D.txt")));
  std::string row;
  int segments = 0;
  while (std::getline(lines2D, row)) {
    if (row.empty() || row[0] == '#') continue;
    ++segments;
    EXPECT_EQ(row.substr(row.rfind(' ') + 1), "-1") << row;
  }
  EXPECT_GT(segments, 1000);
  EXPECT_EQ(Slurp(Path("det/lines2D_descriptors.bin")).substr(0, 8), "PLKLBD2D");
  // The next steps read it: triangulate (no tracks yet) and overlay.
  EXPECT_EQ(Plucker("triangulate --quiet --input " + Path("det") + " --output " + Path("tri")).status, 0);
  EXPECT_EQ(
      Plucker("overlay --quiet --model " + Path("det") + " --images " + data + "/images --output " + Path("ov")).status,
      0);
  // Binary layout on request.
  EXPECT_FALSE(fs::exists(Path("det/lines2D_samples.txt")));  // no edge samples unless asked for
  // Binary layout on request, here with edge samples, which the next command keeps.
  ASSERT_EQ(Plucker("detect-lines --quiet --format bin --detector lsd --max-segments 50 --max-image-size 400 "
                    "--subpixel --edge-samples 4 --input " +
                    Path("house/input") + " --images " + data + "/images --output " + Path("det_bin"))
                .status,
            0);
  EXPECT_TRUE(fs::exists(Path("det_bin/images.bin")));
  EXPECT_FALSE(fs::exists(Path("det_bin/images.txt")));
  std::istringstream samples(Slurp(Path("det_bin/lines2D_samples.txt")));
  int sampled = 0;
  while (std::getline(samples, row)) {
    if (row.empty() || row[0] == '#') continue;
    ++sampled;
    std::istringstream fields(row);
    int image_id = 0, segment_id = 0, count = 0;
    fields >> image_id >> segment_id >> count;
    EXPECT_TRUE(count >= 1 && count <= 4) << row;
  }
  EXPECT_GT(sampled, 250);  // of the 10 × 50 segments
  ASSERT_EQ(Plucker("triangulate --quiet --input " + Path("det_bin") + " --output " + Path("tri_bin")).status, 0);
  EXPECT_EQ(Slurp(Path("tri_bin/lines2D_samples.txt")), Slurp(Path("det_bin/lines2D_samples.txt")));
}

TEST_F(CliTest, DetectLinesNamesMissingAndBrokenImagesAndWritesTheRest) {
  const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
  ASSERT_EQ(Plucker("import-vgg --quiet --input " + data + " --output " + Path("house")).status, 0);
  fs::create_directories(Path("images"));
  for (int v = 0; v < 8; ++v) {
    char name[32];
    std::snprintf(name, sizeof(name), "house.%03d.pgm", v);
    fs::copy_file(data + "/images/" + name, Path("images/") + name);
  }
  std::ofstream(Path("images/house.008.pgm")) << "P5\n768 576\n255\n";  // header only: truncated
  const CommandResult run = Plucker("detect-lines --quiet --input " + Path("house/input") + " --images " +
                                    Path("images") + " --output " + Path("det"));
  if (run.output.find("has no OpenCV") != std::string::npos) GTEST_SKIP() << run.output;
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(
      run.output.find("skipped " + Path("images") + "/house.008.pgm (image 9): truncated: the file holds 0 bytes"),
      std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("skipped " + Path("images") + "/house.009.pgm (image 10): no such file"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("2 of 10 images were skipped"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(Path("det/lines2D_descriptors.bin")));
  const CommandResult none = Plucker("detect-lines --quiet --input " + Path("house/input") + " --images " +
                                     Path("nowhere") + " --output " + Path("det2"));
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find(Path("nowhere") + ": the images directory does not exist"), std::string::npos)
      << none.output;
  EXPECT_FALSE(fs::exists(Path("det2/cameras.txt")));
}

}  // namespace
