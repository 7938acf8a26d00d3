// Line triangulation with collinear camera centres: how many lines each method recovers, with noise.
//
// Scenes: lib/plucker/sim/trajectory_scene.h (6 views on a straight 2-unit path, sideways, forward, and
// along the optical axis; segments 4–12 units ahead), 20 scenes per trajectory, 40 segments each, of
// which 10 are coplanar with the path (parallel to it or meeting it) and 30 random. Each segment's two
// endpoints are observed in every view with Gaussian noise of σ pixels.
// A random segment counts as recovered when its line is triangulated (status ok) within 1° of the true
// direction and passes within 2% of the segment midpoint's depth from that midpoint. "raw OPTa" is the
// algebraic optimum without the centre guard or the degeneracy test: plucker's OPTa before issue 9.
// "ML from the true line" refines from the truth: what the data allow, the limit for every method.
// Prints a Markdown table (docs/cli.md, "Reliability": degenerate geometry).
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "plucker/base/upper_median.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/sim/trajectory_scene.h"
#include "plucker/triangulation/line_opta.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker {
namespace {

constexpr int kScenes = 20;
constexpr int kLines = 40;
constexpr int kCoplanar = 10;
constexpr double kPi = 3.14159265358979323846;

struct Tally {
  int random = 0;
  int recovered = 0;
  int random_refused = 0;
  int coplanar = 0;
  int coplanar_refused = 0;
  std::vector<double> angle_errors_deg;  // triangulated random segments
};

bool Recovered(const PluckerLine& estimate, const Segment3D& truth, const TrajectoryScene& scene, double* angle_deg) {
  const PluckerLine line = truth.Line();
  *angle_deg = LineAngle(estimate, line) * 180.0 / kPi;
  const Eigen::Vector3d mid = 0.5 * (truth.start + truth.end);
  const Eigen::Vector3d foot = estimate.PointClosestToOrigin();
  const Eigen::Vector3d u = estimate.UnitDirection();
  const double distance = ((mid - foot) - u.dot(mid - foot) * u).norm();
  const Eigen::Vector3d camera = -scene.cameras[0].P.leftCols<3>().inverse() * scene.cameras[0].P.col(3);
  return *angle_deg < 1.0 && distance < 0.02 * (mid - camera).norm();
}

double Median(std::vector<double> v) { return v.empty() ? 0.0 : UpperMedian(std::move(v)); }

LineTriangulation RawOpta(const std::vector<LineObservation>& views) {
  AlgebraicLineProblem problem;
  LineTriangulation result;
  LineTriangulationOptions none;
  none.min_plane_angle_deg = 0.0;
  result.status = BuildAlgebraicLineProblem(views, none, &problem, &result.message);
  if (!result.ok()) return result;
  return MakeLineTriangulation(problem, SolveOpta(problem.A).line);
}

}  // namespace
}  // namespace plucker

// ML started from the true line: the best any method can do on these data (the reference row).
const plucker::TrajectoryScene* g_scene = nullptr;
const plucker::Segment3D* g_segment = nullptr;
plucker::LineTriangulation MlFromTruth(const std::vector<plucker::LineObservation>& views) {
  plucker::LineMlOptions options;
  options.start = g_segment->Line();
  return plucker::RefineLineMl(views, options).triangulation;
}

int main() {
  using namespace plucker;
  struct Method {
    const char* name;
    LineTriangulator triangulate;
  };
  const Method methods[] = {{"raw OPTa (before)", &RawOpta},
                            {"LINa", FindLineTriangulator("lina")},
                            {"OPTa", FindLineTriangulator("opta")},
                            {"ML", FindLineTriangulatorWithCeres("ml")},
                            {"ML from the true line (reference)", &MlFromTruth}};
  std::printf(
      "| trajectory | noise | method | random lines recovered | random refused | coplanar refused | "
      "median angle error |\n|---|---|---|---|---|---|---|\n");
  for (TrajectoryKind kind : {TrajectoryKind::kSideways, TrajectoryKind::kForward, TrajectoryKind::kAlongOpticalAxis}) {
    for (double sigma : {0.0, 0.5, 1.0, 2.0}) {
      for (const Method& method : methods) {
        Tally tally;
        for (int s = 0; s < kScenes; ++s) {
          const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, kLines, kCoplanar, 1000 + s);
          std::mt19937_64 rng(2000 + s);
          for (size_t k = 0; k < scene.segments.size(); ++k) {
            g_scene = &scene;
            g_segment = &scene.segments[k];
            const LineTriangulation result =
                method.triangulate(ObserveTrajectorySegment(scene, scene.segments[k], sigma, &rng));
            const bool refused = result.status == TriangulationStatus::kDegenerate;
            if (scene.coplanar[k]) {
              ++tally.coplanar;
              tally.coplanar_refused += refused;
              continue;
            }
            ++tally.random;
            tally.random_refused += refused;
            if (!result.ok()) continue;
            double angle = 0.0;
            tally.recovered += Recovered(result.line, scene.segments[k], scene, &angle);
            tally.angle_errors_deg.push_back(angle);
          }
        }
        std::printf("| %s | %.1f px | %s | %.1f %% | %.1f %% | %.1f %% | %.3g° |\n", ToString(kind), sigma, method.name,
                    100.0 * tally.recovered / tally.random, 100.0 * tally.random_refused / tally.random,
                    100.0 * tally.coplanar_refused / tally.coplanar, Median(tally.angle_errors_deg));
      }
    }
  }
  return 0;
}
