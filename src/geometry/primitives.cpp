#include "geometry/primitives.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace cloglb::geometry {

SurfacePoint Box::query(const Vec3& p) const {
  const Vec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const Vec3 local = p - centre;
  const Vec3 q = local.cwiseAbs() - half;
  SurfacePoint s;
  if ((q.array() > 0).any()) {  // outside: clamp onto the box (face, edge or corner)
    s.closest = p.cwiseMax(lo).cwiseMin(hi);
    const Vec3 d = p - s.closest;
    s.distance = d.norm();
    s.normal = d / s.distance;
  } else {  // inside: the nearest face
    int axis = 0;
    q.maxCoeff(&axis);
    s.distance = q[axis];
    s.normal = Vec3::Zero();
    s.normal[axis] = local[axis] >= 0 ? 1.0 : -1.0;
    s.closest = p;
    s.closest[axis] = local[axis] >= 0 ? hi[axis] : lo[axis];
  }
  return s;
}

SurfacePoint HalfSpace::query(const Vec3& p) const {
  SurfacePoint s;
  s.distance = (p - point).dot(normal);
  s.closest = p - s.distance * normal;
  s.normal = normal;
  return s;
}

SurfacePoint Cylinder::query(const Vec3& p) const {
  const Vec3 rel = p - centre;
  const double along = rel.dot(axis);
  Vec3 radial = rel - along * axis;
  double r = radial.norm();
  Vec3 e_r;
  if (r > 1e-300) {
    e_r = radial / r;
  } else {  // on the axis: any direction perpendicular to it
    e_r = axis.unitOrthogonal();
    r = 0;
  }
  // 2-D box problem in (r, |along|) against (radius, half_length)
  const double dr = r - radius, da = std::abs(along) - half_length;
  const double sign_a = along >= 0 ? 1.0 : -1.0;
  SurfacePoint s;
  if (dr > 0 || da > 0) {
    const double cr = std::min(r, radius), ca = std::min(std::abs(along), half_length);
    s.closest = centre + cr * e_r + sign_a * ca * axis;
    const Vec3 d = p - s.closest;
    s.distance = d.norm();
    s.normal = d / s.distance;
  } else if (dr > da) {  // inside, nearest the mantle
    s.distance = dr;
    s.normal = e_r;
    s.closest = centre + radius * e_r + along * axis;
  } else {  // inside, nearest a cap
    s.distance = da;
    s.normal = sign_a * axis;
    s.closest = p + (half_length - std::abs(along)) * sign_a * axis;
  }
  return s;
}

SurfacePoint query(const Solid& s, const Vec3& p) {
  return std::visit([&](const auto& solid) { return solid.query(p); }, s);
}

SurfacePoint Geometry::nearest(const Vec3& p) const {
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& s : solids_) {
    const SurfacePoint q = query(s, p);
    if (q.distance < best.distance) best = q;
  }
  return best;
}

bool Geometry::inside(const Vec3& p) const {
  for (const auto& s : solids_)
    if (query(s, p).distance < 0) return true;
  return false;
}

}  // namespace cloglb::geometry
