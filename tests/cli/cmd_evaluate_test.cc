// `plucker evaluate` against dense ground truth (--reference-points / --reference-mesh, issue 23), end to
// end as a user runs it: the simulated walls as a mesh (PLY and OBJ) and as a cloud, with and without a
// reference model, the JSON's lines.surface, and the bad inputs and option combinations it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"
#include "plucker/sim/simulated_scene.h"
#include "support/cli_runner.h"
#include "support/surface_scenes.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

class EvaluateSurfaceCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshTestDirectory("plucker_evaluate_surface_cli");
    const CommandResult run = RunPlucker("simulate --quiet --lines 30 --output " + Path("sim"));
    ASSERT_EQ(run.status, 0) << run.output;
    formats::SurfaceFile mesh;
    for (const SimulatedTriangle& t : SimulatedSceneSurface("planes")) {
      const int base = static_cast<int>(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), {t.a, t.b, t.c});
      mesh.triangles.emplace_back(base, base + 1, base + 2);
    }
    Write("walls.ply", formats::SurfacePly(mesh));
    Write("walls.obj", formats::SurfaceObj(mesh));
    formats::SurfaceFile cloud;
    cloud.vertices = SimulatedSurfaceSamples("planes", 0.01);  // within 7.1 mm of every wall point
    Write("cloud.ply", formats::SurfacePly(cloud));
    colmap::Reconstruction reference;
    ASSERT_TRUE(colmap::ReadModel(Path("sim/reference"), &reference).ok());
    for (const auto& [id, line] : reference.lines3D) total_ += (line.p2 - line.p1).norm();
    lines_ = static_cast<int>(reference.lines3D.size());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(Path(name), std::ios::binary) << text; }
  Json Surface(const std::string& args, const std::string& json_name) {
    const CommandResult run = RunPlucker("evaluate " + args + " --overwrite --json " + Path(json_name));
    EXPECT_EQ(run.status, 0) << run.output;
    const Json json = Json::parse(ReadWholeFile(Path(json_name)));
    return json["lines"]["surface"];
  }
  fs::path dir_;
  double total_ = 0.0;
  int lines_ = 0;
};

TEST_F(EvaluateSurfaceCliTest, TheReferenceMapScoresItsWholeLengthAgainstMeshAndCloud) {
  const std::string estimate = "--estimate " + Path("sim/reference");
  for (const std::string& surface : {"--reference-mesh " + Path("walls.ply"), "--reference-mesh " + Path("walls.obj"),
                                     "--reference-points " + Path("cloud.ply")}) {
    const Json s = Surface(estimate + " " + surface + " --unit mm", "alone.json");
    EXPECT_EQ(s["unit"], "mm");
    EXPECT_EQ(s["tau"], Json::array({1, 5, 10})) << "LIMAP's Hypersim thresholds by default";
    EXPECT_EQ(s["lines"], lines_);
    EXPECT_EQ(s["kept"], lines_) << "the simulated tracks have at least 4 views";
    // 1 and 5 mm are below the cloud's spacing: only the mesh covers everything there.
    const bool cloud = surface.find("cloud") != std::string::npos;
    for (int k = cloud ? 2 : 0; k < 3; ++k) {
      EXPECT_NEAR(s["recall"][k].get<double>(), total_, 1e-9) << surface << " " << k;
      EXPECT_EQ(s["precision"][k], 1.0);
      EXPECT_EQ(s["inliers"][k], lines_);
    }
    EXPECT_EQ(s["per_line"].size(), static_cast<size_t>(lines_));
  }
  // Against the surface alone the document is its surface part; with the reference model beside it, the
  // whole evaluation with lines.surface added.
  Json alone = Json::parse(ReadWholeFile(Path("alone.json")));
  EXPECT_EQ(alone["lines"].size(), 1u);
  EXPECT_EQ(alone["aligned"], false);
  const CommandResult run = RunPlucker("evaluate --reference " + Path("sim/reference") + " --estimate " +
                                       Path("sim/reference") + " --reference-mesh " + Path("walls.ply") +
                                       " --tau 0.002 --surface-samples 1000 --json " + Path("both.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("surface mesh of 4 triangles: " + std::to_string(lines_) + " of " + std::to_string(lines_) +
                            " lines kept"),
            std::string::npos)
      << run.output;
  const Json both = Json::parse(ReadWholeFile(Path("both.json")));
  EXPECT_EQ(both["aligned"], true);
  EXPECT_TRUE(both.contains("cameras"));
  EXPECT_EQ(both["lines"]["surface"]["method"], "sampled");
  EXPECT_EQ(both["lines"]["surface"]["tau_model"], Json::array({0.002}));
  EXPECT_NEAR(both["lines"]["surface"]["recall"][0].get<double>(), total_, 1e-9);
}

TEST_F(EvaluateSurfaceCliTest, TheSurfaceScaleAndTheMinimumViewsApply) {
  // The walls at 1/0.0254 the size, read back at 0.0254 per unit (LIMAP's Hypersim meshes): the same walls.
  formats::SurfaceFile big;
  ASSERT_TRUE(formats::ReadSurfacePly(Path("walls.ply"), &big).ok());
  for (Eigen::Vector3d& v : big.vertices) v /= 0.0254;
  Write("big.ply", formats::SurfacePly(big));
  Json s = Surface("--estimate " + Path("sim/reference") + " --reference-mesh " + Path("big.ply") +
                       " --surface-scale 0.0254 --tau 0.001",
                   "scaled.json");
  EXPECT_NEAR(s["recall"][0].get<double>(), total_, 1e-9);
  s = Surface("--estimate " + Path("sim/reference") + " --reference-mesh " + Path("walls.ply") + " --min-views 100",
              "none.json");
  EXPECT_EQ(s["kept"], 0);
  EXPECT_TRUE(s["precision"][0].is_null());
  EXPECT_EQ(s["recall"][0], 0.0);
}

TEST_F(EvaluateSurfaceCliTest, BadInputsAndOptionCombinationsAreRefused) {
  const std::string estimate = " --estimate " + Path("sim/reference");
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  Write("nan.ply",
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
        "0 0 0\n0 nan 0\n");
  Write("cloud.obj", "v 0 0 0\nv 1 0 0\n");
  Write("walls.off", "OFF\n");
  const Case cases[] = {
      {estimate, 2, "give --reference DIR (a reference model), --reference-points FILE or --reference-mesh FILE"},
      {estimate + " --reference-points " + Path("cloud.ply") + " --reference-mesh " + Path("walls.ply"), 2,
       "give --reference-points or --reference-mesh, not both"},
      {estimate + " --reference-mesh " + Path("walls.ply") + " --frame normalized", 2,
       "--frame compares with a reference model: it needs --reference DIR"},
      {estimate + " --reference-mesh " + Path("walls.ply") + " --no-align", 2,
       "--no-align compares with a reference model: it needs --reference DIR"},
      {" --reference " + Path("sim/reference") + estimate + " --min-views 2", 2,
       "--min-views applies to a reference surface: it needs --reference-points or --reference-mesh"},
      {estimate + " --reference-mesh " + Path("walls.ply") + " --unit km", 2, "--unit must be"},
      {estimate + " --reference-mesh " + Path("walls.ply") + " --surface-scale 0", 2, "--surface-scale"},
      {estimate + " --reference-points " + Path("nan.ply"), 1, Path("nan.ply") + ":9: vertex 1 y: 'nan' is not finite"},
      {estimate + " --reference-mesh " + Path("cloud.obj"), 1,
       Path("cloud.obj") + ": no faces: a point cloud, not a mesh (2 vertices)"},
      {estimate + " --reference-mesh " + Path("walls.off"), 1, Path("walls.off") + ": not a .ply or .obj file"},
      {estimate + " --reference-mesh " + Path("missing.ply"), 1, Path("missing.ply")},
      {estimate + " --reference-mesh " + Path("walls.ply") + " --json " + Path("walls.ply") + " --overwrite", 1,
       "--json"},
  };
  for (const Case& c : cases) {
    const CommandResult run = RunPlucker("evaluate" + c.args);
    EXPECT_EQ(run.status, c.status) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
  }
  // The surface file was not replaced by the refused --json.
  formats::SurfaceFile walls;
  EXPECT_TRUE(formats::ReadSurfacePly(Path("walls.ply"), &walls).ok());
}

}  // namespace
}  // namespace plucker::testing
