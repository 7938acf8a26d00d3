#pragma once

#include <cstdint>
#include <vector>

#include "plucker/sim/line_scene.h"

namespace plucker {

// Cameras whose centres lie on one straight line — a camera moving straight, as in video — and 3D
// segments in front of them, for the degenerate configuration of line triangulation (see
// plucker/triangulation/line_centre_guard.h).
//
// World frame: z up, the cameras move along `path_direction` through `path_point`; 640×480 pixel
// images, focal 400 px, principal point at the image centre.
//  - kSideways: the centres run along x over 2 units, every camera looks along +y (motion ⊥ optical axis);
//  - kForward: the centres run along +y over 2 units, every camera looks 20° to the left of and 10° below
//    its direction of motion (a forward-moving camera that is not aimed along it);
//  - kAlongOpticalAxis: the centres run along +y over 2 units and every camera looks along +y.
// Segments (length 1–3) lie 4–12 units ahead, and every endpoint is inside every image. A segment is
// `coplanar` with the path when its line is parallel to it or meets it: then the back-projected planes
// of all views coincide and the line is not determined. The first `num_coplanar` segments are built
// that way (alternately parallel to the path and meeting it), the rest are random.
enum class TrajectoryKind { kSideways, kForward, kAlongOpticalAxis };

const char* ToString(TrajectoryKind kind);

struct TrajectoryScene {
  std::vector<SimCamera> cameras;
  Eigen::Vector3d path_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d path_direction = Eigen::Vector3d::UnitX();
  std::vector<Segment3D> segments;
  std::vector<bool> coplanar;
};

TrajectoryScene MakeTrajectoryScene(TrajectoryKind kind, int num_views, int num_lines, int num_coplanar, uint64_t seed);

// Observations of one segment: its two endpoints in every camera, each perturbed by isotropic Gaussian
// noise of `sigma` pixels.
std::vector<LineObservation> ObserveTrajectorySegment(const TrajectoryScene& scene, const Segment3D& segment,
                                                      double sigma, std::mt19937_64* rng);

// The largest angle (radians) between the planes through `line` and two of the camera centres: what the
// views' back-projected planes measure on noise-free data (0 for a line coplanar with the path).
double PlaneAngleSpread(const TrajectoryScene& scene, const PluckerLine& line);

}  // namespace plucker
