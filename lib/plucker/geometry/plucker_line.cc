#include "plucker/geometry/plucker_line.h"

#include <algorithm>
#include <cmath>

namespace plucker {

PluckerLine PluckerLine::FromPoints(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  Vector6d coords;
  coords << x.cross(y), y - x;
  return PluckerLine(coords);
}

PluckerLine PluckerLine::FromHomogeneousPoints(const Eigen::Vector4d& x, const Eigen::Vector4d& y) {
  Vector6d coords;
  coords << x.head<3>().cross(y.head<3>()), x(3) * y.head<3>() - y(3) * x.head<3>();
  return PluckerLine(coords);
}

PluckerLine PluckerLine::FromPlanes(const Eigen::Vector4d& plane_a, const Eigen::Vector4d& plane_b) {
  // The dual Plücker coordinates of the intersection are (a × b ; a4·b − b4·a) with the roles of
  // moment and direction exchanged: direction ∝ a × b, moment ∝ a4·b − b4·a.
  const Eigen::Vector3d a = plane_a.head<3>();
  const Eigen::Vector3d b = plane_b.head<3>();
  Vector6d coords;
  coords << plane_a(3) * b - plane_b(3) * a, a.cross(b);
  return PluckerLine(coords);
}

PluckerLine PluckerLine::FromPointDirection(const Eigen::Vector3d& point, const Eigen::Vector3d& direction) {
  Vector6d coords;
  coords << point.cross(direction), direction;
  return PluckerLine(coords);
}

double PluckerLine::KleinResidual() const { return moment().dot(direction()) / coords_.squaredNorm(); }

Eigen::Vector3d PluckerLine::PointClosestToOrigin() const {
  const Eigen::Vector3d d = direction();
  return d.cross(moment()) / d.squaredNorm();
}

PluckerLine PluckerLine::SignAlignedTo(const PluckerLine& reference) const {
  return coords_.dot(reference.coords_) < 0.0 ? PluckerLine(-coords_) : *this;
}

double KleinForm(const Vector6d& a, const Vector6d& b) {
  return a.head<3>().dot(b.tail<3>()) + a.tail<3>().dot(b.head<3>());
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ClosestPoints(const PluckerLine& a, const PluckerLine& b) {
  const Eigen::Vector3d pa = a.PointClosestToOrigin();
  const Eigen::Vector3d pb = b.PointClosestToOrigin();
  const Eigen::Vector3d da = a.UnitDirection();
  const Eigen::Vector3d db = b.UnitDirection();
  // Minimise |pa + s·da − pb − t·db|²: a 2×2 linear system, singular only for parallel lines.
  const double c = da.dot(db);
  const Eigen::Vector3d w = pa - pb;
  const double denom = 1.0 - c * c;
  if (denom < 1e-14) {
    const double t = w.dot(db);
    return {pa, pb + t * db};
  }
  const double s = (c * w.dot(db) - w.dot(da)) / denom;
  const double t = (w.dot(db) - c * w.dot(da)) / denom;
  return {pa + s * da, pb + t * db};
}

double LineDistance(const PluckerLine& a, const PluckerLine& b) {
  const auto [on_a, on_b] = ClosestPoints(a, b);
  return (on_a - on_b).norm();
}

double LineAngle(const PluckerLine& a, const PluckerLine& b) {
  const double c = std::abs(a.UnitDirection().dot(b.UnitDirection()));
  const double s = a.UnitDirection().cross(b.UnitDirection()).norm();
  return std::atan2(s, c);
}

PluckerLine TransformLine(const PluckerLine& line, double scale, const Eigen::Vector3d& translation) {
  // For x' = s·x + c: m' = s²·m + s·(c × d) and d' = s·d (from m = x × y, d = y − x); divide by s.
  const Eigen::Vector3d d = line.direction();
  Vector6d coords;
  coords << scale * line.moment() + translation.cross(d), d;
  return PluckerLine(coords.normalized());
}

PluckerLine TransformLine(const PluckerLine& line, const Eigen::Matrix3d& rotation, double scale,
                          const Eigen::Vector3d& translation) {
  // For x' = s·R·x + t: d' = s·R·d and m' = x' × y' = s²·R·m + s·(t × R·d); divide by s.
  const Eigen::Vector3d d = rotation * line.direction();
  Vector6d coords;
  coords << scale * (rotation * line.moment()) + translation.cross(d), d;
  return PluckerLine(coords.normalized());
}

}  // namespace plucker
