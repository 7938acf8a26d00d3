#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "plucker/geometry/plucker_line.h"
#include "plucker/triangulation/algebraic_line_problem.h"
#include "plucker/types.h"

namespace plucker {

// A 3D segment: the line plus the extent that cameras observe.
struct Segment3D {
  Eigen::Vector3d start;
  Eigen::Vector3d end;
  PluckerLine Line() const { return PluckerLine::FromPoints(start, end).Normalized(); }
};

struct SimCamera {
  Matrix34d P;
  double width = 0.0;
  double height = 0.0;
};

// The simulated setup of Wu et al. (2015), Section 6: eight segments on two orthogonal planes (x = 0
// and y = 0, four each, inside a 2×2 patch) seen by `num_views` 1024×1024 cameras (focal 1000 px) on an
// arc 6 units from the scene centre, all looking at it. Deterministic for a given view count.
struct LineScene {
  std::vector<Segment3D> segments;
  std::vector<SimCamera> cameras;
};
LineScene MakeTwoPlaneScene(int num_views);

// Observations of one segment: `points_per_view` points evenly spaced along its image in every camera,
// each perturbed by isotropic Gaussian noise of `sigma` pixels.
std::vector<LineObservation> ObserveSegment(const LineScene& scene, const Segment3D& segment, int points_per_view,
                                            double sigma, std::mt19937_64* rng);

}  // namespace plucker
