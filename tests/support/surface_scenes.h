#pragma once

// Dense ground truth for the simulated scenes (plucker/sim/simulated_scene.h SimulatedSceneSurface): the
// walls as a mesh, and dense samples of them as a point cloud, for the surface evaluation's tests and
// benchmark.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "plucker/geometry/reference_surface.h"
#include "plucker/sim/simulated_scene.h"

namespace plucker::testing {

inline ReferenceSurface SimulatedSurfaceMesh(const std::string& scene) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (const SimulatedTriangle& t : SimulatedSceneSurface(scene)) {
    const int base = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), {t.a, t.b, t.c});
    triangles.emplace_back(base, base + 1, base + 2);
  }
  ReferenceSurface surface;
  ReferenceSurface::FromTriangles(vertices, triangles, &surface);
  return surface;
}

// The scene's rectangles (each a pair of SimulatedSceneSurface's triangles: o, o + u, o + u + v) sampled
// on a square grid of the given spacing, edges included: every point of a rectangle lies within
// spacing / √2 of a sample.
inline std::vector<Eigen::Vector3d> SimulatedSurfaceSamples(const std::string& scene, double spacing) {
  const std::vector<SimulatedTriangle> triangles = SimulatedSceneSurface(scene);
  std::vector<Eigen::Vector3d> points;
  for (size_t k = 0; k + 1 < triangles.size(); k += 2) {
    const Eigen::Vector3d o = triangles[k].a, u = triangles[k].b - o, v = triangles[k].c - triangles[k].b;
    const int nu = static_cast<int>(std::lround(u.norm() / spacing)),
              nv = static_cast<int>(std::lround(v.norm() / spacing));
    for (int i = 0; i <= nu; ++i) {
      for (int j = 0; j <= nv; ++j) points.push_back(o + (double(i) / nu) * u + (double(j) / nv) * v);
    }
  }
  return points;
}

}  // namespace plucker::testing
