// libFuzzer harness: the point clouds and meshes that `evaluate --reference-points / --reference-mesh`
// reads (formats/surface_ply.h, surface_obj.h). The first byte picks the format — PLY (ASCII or binary
// little-endian) or OBJ — the rest is the file. What a reader accepts must be finite with every corner a
// vertex, build a ReferenceSurface as a cloud and as a mesh, and survive plucker's own PLY and OBJ
// writers with the same vertices and triangles.
#include <cmath>

#include "fuzz_support.h"
#include "plucker/evaluation/surface_evaluation.h"
#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"
#include "plucker/geometry/reference_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  if (size == 0) return 0;
  formats::SurfaceFile surface;
  const bool ply = data[0] % 2 == 0;
  const Status status = ply ? formats::ReadSurfacePly(fuzz::WriteFile("surface.ply", data + 1, size - 1), &surface)
                            : formats::ReadSurfaceObj(fuzz::WriteFile("surface.obj", data + 1, size - 1), &surface);
  if (!status.ok()) return 0;
  fuzz::Require(!surface.vertices.empty(), "a read surface has vertices");
  for (const Eigen::Vector3d& v : surface.vertices) fuzz::Require(v.allFinite(), "read vertices are finite");
  for (const Eigen::Vector3i& t : surface.triangles) {
    for (int k = 0; k < 3; ++k) {
      fuzz::Require(t[k] >= 0 && static_cast<size_t>(t[k]) < surface.vertices.size(), "corners are vertices");
    }
  }
  for (const bool as_ply : {true, false}) {
    formats::SurfaceFile again;
    const std::string path = as_ply ? fuzz::WriteFile("again.ply", formats::SurfacePly(surface))
                                    : fuzz::WriteFile("again.obj", formats::SurfaceObj(surface));
    fuzz::Require((as_ply ? formats::ReadSurfacePly(path, &again) : formats::ReadSurfaceObj(path, &again)).ok(),
                  "the written surface reads again");
    fuzz::Require(again.vertices == surface.vertices && again.triangles == surface.triangles,
                  "vertices and triangles round trip");
  }
  ReferenceSurface cloud = ReferenceSurface::FromPoints(surface.vertices), mesh;
  fuzz::Require(ReferenceSurface::FromTriangles(surface.vertices, surface.triangles, &mesh).ok(), "a read mesh builds");
  if (!evaluation::CheckSurfaceForComputation(cloud).ok()) return 0;
  // Queries on what passes the check are numbers (a mesh without faces is empty: +∞).
  for (const ReferenceSurface* s : {&cloud, &mesh}) {
    const double d = s->SegmentDistance(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.0, 2.0, -0.5));
    fuzz::Require(!std::isnan(d), "distances are not NaN");
    const double within = s->LengthWithin(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.0, 2.0, -0.5), 0.5);
    fuzz::Require(within >= 0.0 && within <= 3.0, "the length within tau is part of the segment's");
  }
  return 0;
}
