#pragma once
// Signed-distance solids: the one description of walls for the fluid (voxelised flags) and the
// particles (distance, normal and closest point to the nearest wall). Distances are negative
// inside a solid. SI units (m).
#include <Eigen/Core>
#include <variant>
#include <vector>

namespace cloglb::geometry {

using Vec3 = Eigen::Vector3d;

// Where a point stands relative to a solid surface.
struct SurfacePoint {
  double distance = 0;  // signed: < 0 inside the solid
  Vec3 closest;         // nearest point on the surface
  Vec3 normal;          // unit outward normal of the solid at `closest`
};

// Axis-aligned box [lo, hi]: exact distance to faces, edges and corners (Quilez's box SDF).
struct Box {
  Vec3 lo, hi;
  SurfacePoint query(const Vec3& p) const;
};

// Half-space of points with (p - point) . normal < 0 (the solid lies against the normal), e.g. a
// channel wall; `normal` is unit and points into the fluid.
struct HalfSpace {
  Vec3 point, normal;
  SurfacePoint query(const Vec3& p) const;
};

// Capped cylinder around an axis through `centre` along unit `axis`, radius and half-length.
struct Cylinder {
  Vec3 centre, axis;
  double radius = 0, half_length = 0;
  SurfacePoint query(const Vec3& p) const;
};

using Solid = std::variant<Box, HalfSpace, Cylinder>;

SurfacePoint query(const Solid& s, const Vec3& p);

// A union of solids. nearest() is exact outside the solids (the minimum over them) and gives the
// nearest surface of the solid a point is inside of otherwise.
class Geometry {
 public:
  void add(Solid s) { solids_.push_back(std::move(s)); }
  const std::vector<Solid>& solids() const { return solids_; }
  bool empty() const { return solids_.empty(); }

  SurfacePoint nearest(const Vec3& p) const;
  bool inside(const Vec3& p) const;

 private:
  std::vector<Solid> solids_;
};

}  // namespace cloglb::geometry
