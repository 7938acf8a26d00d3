#include "plucker/triangulation/point_triangulators.h"

#include <gtest/gtest.h>

#include <limits>

#include "plucker/geometry/projective_camera.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

bool Accepts(const std::string& name, size_t views) { return name != "two-view" || views == 2; }

TEST(PointTriangulatorsTest, RegistryNamesAndDefault) {
  const std::vector<std::string> names = PointTriangulatorNames();
  for (const char* name : {"dlt", "trifocal", "ml", "two-view", "trifocal-dense"}) {
    EXPECT_NE(FindPointTriangulator(name), nullptr) << name;
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(FindPointTriangulator("nope"), nullptr);
  EXPECT_NE(FindPointTriangulator(kDefaultPointTriangulator), nullptr);
}

TEST(PointTriangulatorsTest, NoiseFreeDataGivesTheExactPointForEveryMethod) {
  for (const std::string& name : PointTriangulatorNames()) {
    std::mt19937 rng(7);
    const PointTriangulator triangulate = FindPointTriangulator(name);
    for (int m = 2; m <= 12; ++m) {
      if (!Accepts(name, m)) continue;
      for (int trial = 0; trial < 20; ++trial) {
        const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
        const PointTriangulation result = triangulate(track.views);
        ASSERT_TRUE(result.ok()) << name << ": " << result.message;
        double distance = 0.0;
        for (const PointObservation& view : track.views) distance += (track.point - CameraCenter(view.P)).norm();
        EXPECT_LT((result.point - track.point).norm(), 1e-9 * distance / m) << name << " M = " << m;
        EXPECT_LT(result.squared_error, 1e-12) << name;
        ASSERT_EQ(result.reprojection_errors.size(), static_cast<size_t>(m));
        EXPECT_GT(result.triangulation_angle, 0.0);
      }
    }
  }
}

// A batch of tracks with one defect each, between two good ones.
struct Case {
  std::string what;
  std::vector<PointObservation> views;
  PointTriangulationStatus expected;
  std::string names_view;  // substring the message must contain
};

std::vector<Case> BadCases(std::mt19937& rng, int m) {
  std::vector<Case> cases;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const testing::SyntheticTrack base = testing::RandomPointTrack(rng, m, 0.5);
  cases.push_back({"good", base.views, PointTriangulationStatus::kOk, ""});
  {
    Case c{"NaN observation", base.views, PointTriangulationStatus::kFailed, "view 1"};
    c.views[1].point.x() = nan;
    cases.push_back(c);
  }
  {
    Case c{"Inf camera", base.views, PointTriangulationStatus::kFailed, "view 0"};
    c.views[0].P(1, 2) = inf;
    cases.push_back(c);
  }
  {
    Case c{"point at infinity", base.views, PointTriangulationStatus::kAtInfinity, "infinity"};
    const Eigen::Vector4d direction(0.3, -0.5, 0.8, 0.0);
    for (PointObservation& view : c.views) view.point = (view.P * direction).hnormalized();
    cases.push_back(c);
  }
  {
    // Views 0 and 1 share a centre (a pure rotation between them).
    Case c{"coincident centres", base.views, PointTriangulationStatus::kDegenerate, "views 0 and 1"};
    const Eigen::Vector3d center = CameraCenter(c.views[0].P);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d mm = c.views[0].P.leftCols<3>() * rotation;
    c.views[1].P << mm, -mm * center;
    c.views[1].point = ProjectPoint(c.views[1].P, base.point);
    cases.push_back(c);
  }
  {
    Case c{"one view", {base.views[0]}, PointTriangulationStatus::kFailed, "at least 2"};
    cases.push_back(c);
  }
  cases.push_back({"no views", {}, PointTriangulationStatus::kFailed, "at least 2"});
  {
    Case c{"same image twice", base.views, PointTriangulationStatus::kFailed, "same image"};
    c.views.back().image_id = c.views.front().image_id;
    cases.push_back(c);
  }
  {
    // The true point behind camera 1: its image is still a valid projective image point.
    Case c{"behind camera", base.views, PointTriangulationStatus::kBehindCamera, "1"};
    const Eigen::Vector3d center = CameraCenter(c.views[1].P);
    const Eigen::Vector3d behind = center + 0.5 * (center - base.point);
    for (PointObservation& view : c.views) view.point = ProjectPoint(view.P, behind);
    cases.push_back(c);
  }
  cases.push_back({"good again", testing::RandomPointTrack(rng, m, 0.5).views, PointTriangulationStatus::kOk, ""});
  return cases;
}

TEST(PointTriangulatorsTest, BadInputGetsAClearPerTrackStatus) {
  for (const std::string& name : PointTriangulatorNames()) {
    const PointTriangulator triangulate = FindPointTriangulator(name);
    for (int m : {2, 3, 5}) {
      if (!Accepts(name, m)) continue;
      std::mt19937 rng(40 + m);
      const std::vector<Case> cases = BadCases(rng, m);
      // Good tracks alone, for the "unaffected" check.
      const PointTriangulation first_alone = triangulate(cases.front().views);
      const PointTriangulation last_alone = triangulate(cases.back().views);
      std::vector<PointTriangulation> results;
      for (const Case& c : cases) results.push_back(triangulate(c.views));
      for (size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        if (name == "two-view" && c.views.size() != 2) continue;
        SCOPED_TRACE(name + ", M = " + std::to_string(m) + ": " + c.what + " -> " + ToString(results[i].status) + " '" +
                     results[i].message + "'");
        EXPECT_EQ(results[i].status, c.expected);
        EXPECT_NE(results[i].message.find(c.names_view), std::string::npos);
        if (c.expected == PointTriangulationStatus::kBehindCamera) {
          ASSERT_EQ(results[i].behind_camera.size(), c.views.size());
          EXPECT_TRUE(results[i].behind_camera[1]);
        }
      }
      EXPECT_EQ(results.front().point, first_alone.point) << name;
      EXPECT_EQ(results.back().point, last_alone.point) << name;
      EXPECT_EQ(results.back().squared_error, last_alone.squared_error) << name;
    }
  }
}

}  // namespace
}  // namespace plucker
