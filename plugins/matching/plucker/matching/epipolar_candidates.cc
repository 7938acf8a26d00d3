#include "plucker/matching/epipolar_candidates.h"
#include "plucker/base/math_constants.h"

#include <algorithm>
#include <cmath>

namespace plucker {
namespace matching {

namespace {

// Where the epipolar lines e1, e2 cut the line of `s`, as positions along s measured from s.x1 in
// pixels. False when an epipolar line is (nearly) parallel to s.
bool EpipolarInterval(const MatchingSegment& s, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, double* t1,
                      double* t2) {
  const Eigen::Vector3d q1 = s.line.cross(e1);
  const Eigen::Vector3d q2 = s.line.cross(e2);
  // |q.z| relative to |q.xy| is the sine of the angle between the lines (both have unit-ish normals).
  if (std::abs(q1.z()) < 1e-9 * q1.head<2>().norm() || std::abs(q2.z()) < 1e-9 * q2.head<2>().norm()) return false;
  *t1 = (q1.head<2>() / q1.z() - s.x1).dot(s.direction);
  *t2 = (q2.head<2>() / q2.z() - s.x1).dot(s.direction);
  return std::isfinite(*t1) && std::isfinite(*t2);
}

// True when s's midpoint lies between the two (parallel) epipolar lines.
bool InsideBand(const MatchingSegment& s, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  const Eigen::Vector3d mid = (0.5 * (s.x1 + s.x2)).homogeneous();
  const double d1 = e1.dot(mid) / e1.head<2>().norm(), d2 = e2.dot(mid) / e2.head<2>().norm();
  return d1 * d2 <= 0.0 || std::abs(d1) < 1.0 || std::abs(d2) < 1.0;
}

// Depth λ along `ray` from `center` to `plane` (unit normal). Infinite when parallel.
double RayPlaneDepth(const Eigen::Vector3d& center, const Eigen::Vector3d& ray, const Eigen::Vector4d& plane) {
  const double denominator = plane.head<3>().dot(ray);
  return -(plane.head<3>().dot(center) + plane(3)) / denominator;
}

double SinRayPlane(const Eigen::Vector3d& ray, const Eigen::Vector4d& plane) {
  return std::abs(plane.head<3>().dot(ray)) / ray.norm();
}

}  // namespace

void CandidateStats::Add(const CandidateStats& other) {
  tested += other.tested;
  rejected_overlap += other.rejected_overlap;
  rejected_plane_angle += other.rejected_plane_angle;
  rejected_depth += other.rejected_depth;
  rejected_polarity += other.rejected_polarity;
  candidates += other.candidates;
}

double IntervalOverlapRatio(double a0, double a1, double b0, double b1) {
  if (a0 > a1) std::swap(a0, a1);
  if (b0 > b1) std::swap(b0, b1);
  const double intersection = std::min(a1, b1) - std::max(a0, b0);
  if (intersection <= 0.0) return 0.0;
  return intersection / (std::max(a1, b1) - std::min(a0, b0));
}

std::vector<LineCandidate> FindEpipolarCandidates(const MatchingView& v, const MatchingView& w,
                                                  const LineMatchingOptions& options, CandidateStats* stats) {
  std::vector<LineCandidate> candidates;
  const Eigen::Matrix3d F = FundamentalMatrix(v, w);  // v pixels → epipolar lines in w
  const double min_sin_angle = std::sin(options.min_plane_angle_deg / kRadToDeg);
  std::vector<Eigen::Vector3d> epipolar_in_v(2 * w.segments.size());
  for (size_t k = 0; k < w.segments.size(); ++k) {
    epipolar_in_v[2 * k] = F.transpose() * w.segments[k].x1.homogeneous();
    epipolar_in_v[2 * k + 1] = F.transpose() * w.segments[k].x2.homogeneous();
  }
  CandidateStats local;
  for (size_t ia = 0; ia < v.segments.size(); ++ia) {
    const MatchingSegment& a = v.segments[ia];
    const Eigen::Vector3d e1 = F * a.x1.homogeneous();
    const Eigen::Vector3d e2 = F * a.x2.homogeneous();
    for (size_t ib = 0; ib < w.segments.size(); ++ib) {
      const MatchingSegment& b = w.segments[ib];
      ++local.tested;
      double t1, t2, u1, u2;
      if (!EpipolarInterval(b, e1, e2, &t1, &t2)) {
        // b runs along the epipolar lines: inside the band it lies in an epipolar plane with a (the
        // degenerate geometry of the plane-angle rule), outside it cannot match.
        ++(InsideBand(b, e1, e2) ? local.rejected_plane_angle : local.rejected_overlap);
        continue;
      }
      const double overlap_in_w = IntervalOverlapRatio(t1, t2, 0.0, b.length);
      if (overlap_in_w <= 0.0) {
        ++local.rejected_overlap;
        continue;
      }
      // The plane angle before the overlap threshold: a pair seen along its line has long, thin epipolar
      // intervals (a small overlap ratio), and the reason to report is the geometry.
      const double sin_angle = std::min({SinRayPlane(a.ray1, b.plane), SinRayPlane(a.ray2, b.plane),
                                         SinRayPlane(b.ray1, a.plane), SinRayPlane(b.ray2, a.plane)});
      if (sin_angle < min_sin_angle || sin_angle <= 0.0) {
        ++local.rejected_plane_angle;
        continue;
      }
      if (overlap_in_w < options.min_overlap ||
          !EpipolarInterval(a, epipolar_in_v[2 * ib], epipolar_in_v[2 * ib + 1], &u1, &u2)) {
        ++local.rejected_overlap;
        continue;
      }
      const double overlap = std::min(overlap_in_w, IntervalOverlapRatio(u1, u2, 0.0, a.length));
      if (overlap <= 0.0 || overlap < options.min_overlap) {
        ++local.rejected_overlap;
        continue;
      }
      // The four endpoint rays meet the other segment's plane on the 3D line of the pair.
      const Eigen::Vector3d points[4] = {v.center + RayPlaneDepth(v.center, a.ray1, b.plane) * a.ray1,
                                         v.center + RayPlaneDepth(v.center, a.ray2, b.plane) * a.ray2,
                                         w.center + RayPlaneDepth(w.center, b.ray1, a.plane) * b.ray1,
                                         w.center + RayPlaneDepth(w.center, b.ray2, a.plane) * b.ray2};
      bool in_front = true;
      for (const Eigen::Vector3d& X : points) {
        if (!X.allFinite()) {
          in_front = false;
          continue;
        }
        const double dv = v.Depth(X), dw = w.Depth(X);
        if (dv <= 0.0 || dw <= 0.0 || dv < v.min_depth || dv > v.max_depth || dw < w.min_depth || dw > w.max_depth) {
          in_front = false;
        }
      }
      if (!in_front && options.require_positive_depth) {
        ++local.rejected_depth;
        continue;
      }
      if (!points[0].allFinite() || !points[1].allFinite() || !points[2].allFinite() || !points[3].allFinite()) {
        ++local.rejected_depth;
        continue;
      }
      // points[0] → points[1] is a's x1 → x2 on the 3D line, points[2] → points[3] b's.
      if (options.use_polarity && !((points[1] - points[0]).dot(points[3] - points[2]) > 0.0)) {
        ++local.rejected_polarity;
        continue;
      }
      // The 3D segment spans all four points along the line.
      const Eigen::Vector3d direction = a.plane.head<3>().cross(b.plane.head<3>()).normalized();
      double lo = 0.0, hi = 0.0;
      for (int k = 1; k < 4; ++k) {
        const double s = (points[k] - points[0]).dot(direction);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      LineCandidate candidate;
      candidate.a = static_cast<int>(ia);
      candidate.b = static_cast<int>(ib);
      candidate.overlap = overlap;
      candidate.plane_angle_deg = std::asin(std::min(1.0, sin_angle)) * kRadToDeg;
      candidate.X1 = points[0] + lo * direction;
      candidate.X2 = points[0] + hi * direction;
      if (a.descriptor && b.descriptor)
        candidate.descriptor_distance = colmap::HammingDistance(*a.descriptor, *b.descriptor);
      candidates.push_back(candidate);
      ++local.candidates;
    }
  }
  stats->Add(local);
  return candidates;
}

}  // namespace matching
}  // namespace plucker
