// Signed distances, closest points and normals of the wall primitives near faces, edges and
// corners, against hand-computed Euclidean values (tolerance 1e-15 m on micrometre scales).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/devices.hpp"
#include "geometry/primitives.hpp"
#include "geometry/voxelize.hpp"

namespace cloglb::geometry {
namespace {

constexpr double um = 1e-6;

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-15) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << a.transpose() << " vs " << b.transpose();
}

TEST(Box, FaceEdgeCornerAndInside) {
  const Box b{Vec3(0, 0, 0), Vec3(20 * um, 20 * um, 10 * um)};
  // face: 3 um above the top face
  auto s = b.query(Vec3(5 * um, 5 * um, 13 * um));
  EXPECT_NEAR(s.distance, 3 * um, 1e-15);
  expect_vec(s.normal, Vec3(0, 0, 1));
  expect_vec(s.closest, Vec3(5 * um, 5 * um, 10 * um));
  // edge: 3 um beyond x = 20, 4 um beyond z = 10: distance 5 um along (3, 0, 4)/5
  s = b.query(Vec3(23 * um, 7 * um, 14 * um));
  EXPECT_NEAR(s.distance, 5 * um, 1e-15);
  expect_vec(s.normal, Vec3(0.6, 0, 0.8), 1e-12);
  expect_vec(s.closest, Vec3(20 * um, 7 * um, 10 * um));
  // corner: (-1, -2, -2) um from the origin corner: distance 3 um
  s = b.query(Vec3(-1 * um, -2 * um, -2 * um));
  EXPECT_NEAR(s.distance, 3 * um, 1e-15);
  expect_vec(s.normal, Vec3(-1, -2, -2) / 3.0, 1e-12);
  expect_vec(s.closest, Vec3(0, 0, 0));
  // inside: 1 um below the top face, farther from the others
  s = b.query(Vec3(10 * um, 10 * um, 9 * um));
  EXPECT_NEAR(s.distance, -1 * um, 1e-15);
  expect_vec(s.normal, Vec3(0, 0, 1));
  expect_vec(s.closest, Vec3(10 * um, 10 * um, 10 * um));
}

TEST(HalfSpace, SignedDistance) {
  const HalfSpace wall{Vec3(0, 0, 0), Vec3(1, 0, 0)};  // solid at x < 0
  auto s = wall.query(Vec3(2.5 * um, 1 * um, 0));
  EXPECT_NEAR(s.distance, 2.5 * um, 1e-18);
  expect_vec(s.closest, Vec3(0, 1 * um, 0));
  EXPECT_LT(wall.query(Vec3(-1 * um, 0, 0)).distance, 0);
}

TEST(Cylinder, MantleCapAndRim) {
  const Cylinder c{Vec3(0, 0, 0), Vec3(0, 0, 1), 5 * um, 10 * um};
  auto s = c.query(Vec3(8 * um, 0, 2 * um));  // mantle
  EXPECT_NEAR(s.distance, 3 * um, 1e-15);
  expect_vec(s.normal, Vec3(1, 0, 0));
  s = c.query(Vec3(0, 1 * um, 12 * um));  // cap
  EXPECT_NEAR(s.distance, 2 * um, 1e-15);
  expect_vec(s.normal, Vec3(0, 0, 1));
  s = c.query(Vec3(0, 8 * um, 14 * um));  // rim: (3, 4) from the edge circle
  EXPECT_NEAR(s.distance, 5 * um, 1e-15);
  expect_vec(s.closest, Vec3(0, 5 * um, 10 * um), 1e-15);
  s = c.query(Vec3(4 * um, 0, 0));  // inside, 1 um from the mantle
  EXPECT_NEAR(s.distance, -1 * um, 1e-15);
  expect_vec(s.normal, Vec3(1, 0, 0));
}

TEST(Geometry, NearestOfAUnion) {
  Geometry g;
  g.add(Box{Vec3(0, 0, 0), Vec3(1 * um, 1 * um, 1 * um)});
  g.add(HalfSpace{Vec3(0, 10 * um, 0), Vec3(0, -1, 0)});  // solid above y = 10 um
  const auto s = g.nearest(Vec3(0.5 * um, 8 * um, 0.5 * um));
  EXPECT_NEAR(s.distance, 2 * um, 1e-15);
  expect_vec(s.normal, Vec3(0, -1, 0));
  EXPECT_TRUE(g.inside(Vec3(0.5 * um, 0.5 * um, 0.5 * um)));
  EXPECT_FALSE(g.inside(Vec3(0.5 * um, 5 * um, 0.5 * um)));
}

TEST(Devices, LayoutOfTheThreeKinds) {
  DeviceParams p;  // 4 channels of 20 um, pillars 20 um, 5 rows
  p.kind = DeviceKind::straight;
  Device d = build_device(p);
  EXPECT_NEAR(d.size.x(), 140 * um, 1e-15);
  EXPECT_NEAR(d.size.y(), 40 * um + 180 * um + 40 * um, 1e-15);
  EXPECT_EQ(d.pillars.size(), 3u);
  EXPECT_EQ(d.gate_y.size(), 1u);
  p.kind = DeviceKind::connected;
  d = build_device(p);
  EXPECT_EQ(d.pillars.size(), 15u);
  EXPECT_EQ(d.gate_y.size(), 5u);
  p.kind = DeviceKind::staggered;  // rows of 3 and 4 (two touching the side walls)
  d = build_device(p);
  EXPECT_EQ(d.pillars.size(), 3u * 3 + 2u * 4);
  for (const Box& b : d.pillars) {
    EXPECT_GE(b.lo.x(), 0.0);
    EXPECT_LE(b.hi.x(), d.size.x() + 1e-18);
  }
}

TEST(Devices, VoxelisedSolidVolumeMatchesPillars) {
  DeviceParams p;
  p.kind = DeviceKind::staggered;
  const Device d = build_device(p);
  const double dx = 2 * um;
  const std::array<int, 3> n = {int(std::lround(d.size.x() / dx)),
                                int(std::lround(d.size.y() / dx)),
                                int(std::lround(d.size.z() / dx))};
  const auto mask = voxelize(d.solids, n, dx);
  double solid = 0, pillars = 0;
  for (auto m : mask) solid += m;
  for (const Box& b : d.pillars) pillars += (b.hi - b.lo).prod();
  EXPECT_NEAR(solid * dx * dx * dx, pillars, 1e-6 * pillars);  // aligned to cells: exact
}

}  // namespace
}  // namespace cloglb::geometry
