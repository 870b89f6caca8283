// Particle insertion (dem/inserter.hpp) and removal (DemSystem::remove_particles): the feed
// arrives at exactly the set rate (the owed fraction carries over), new particles never overlap
// others or walls, a full region delays particles without losing them, the inserter continues
// bit-for-bit from its saved state; removing particles renumbers the others and keeps their
// contact histories (the remaining pair moves exactly as in a system that never had the removed
// particle); a saved DEM state continues bit for bit.
#include <gtest/gtest.h>

#include "dem/inserter.hpp"
#include "support/dem_scenes.hpp"

namespace cloglb {
namespace {

using Vec3 = Eigen::Vector3d;
using testing::kRadius;

dem::InserterConfig feed(double rate) {
  dem::InserterConfig c;
  c.lo = {-4e-5, 1e-5, -4e-5};
  c.hi = {4e-5, 3e-5, 4e-5};
  c.rate = rate;
  c.radius = kRadius;
  c.density = 1050;
  c.clearance = 1e-7;
  c.seed = 7;
  return c;
}

const auto inflow = [](const Vec3&) { return Vec3(0, -4.5e-3, 0); };

TEST(Inserter, RateAndNoOverlap) {
  auto walls = testing::floor_wall();
  dem::DemSystem dem(testing::table1_config(), walls.get());
  dem::Inserter in(feed(2.5e5));  // 2.5 particles per 10 us
  int total = 0;
  for (int s = 0; s < 40; ++s) total += in.insert(dem, 1e-5, inflow, walls.get());
  EXPECT_EQ(total, 100);
  EXPECT_NEAR(in.owed(), 0.0, 1e-9);
  const auto& p = dem.particles();
  ASSERT_EQ(p.size(), 100u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.v(i), Vec3(0, -4.5e-3, 0));
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(p.x(i)[d], feed(0).lo[d]);
      EXPECT_LE(p.x(i)[d], feed(0).hi[d]);
    }
    for (std::size_t j = i + 1; j < p.size(); ++j)
      EXPECT_GE((p.x(i) - p.x(j)).norm(), 2 * kRadius + 1e-7) << i << " " << j;
  }
}

TEST(Inserter, FullRegionDelaysWithoutLoss) {
  dem::DemSystem dem(testing::table1_config());
  auto c = feed(1e7);
  c.lo = {0, 0, 0};
  c.hi = {1e-6, 1e-6, 1e-6};  // room for one particle only
  dem::Inserter in(c);
  EXPECT_EQ(in.insert(dem, 1e-6, inflow, nullptr), 1);  // 10 due
  EXPECT_NEAR(in.owed(), 9.0, 1e-9);
  EXPECT_EQ(in.insert(dem, 0.0, inflow, nullptr), 0);
  dem.remove_particles({1});
  EXPECT_EQ(in.insert(dem, 0.0, inflow, nullptr), 1);  // the room is free again
  EXPECT_NEAR(in.owed(), 8.0, 1e-9);
  EXPECT_EQ(in.inserted(), 2);
}

TEST(Inserter, RestartsBitForBit) {
  dem::DemSystem a(testing::table1_config()), b(testing::table1_config());
  dem::Inserter ia(feed(3.3e5)), ib(feed(3.3e5));
  for (int s = 0; s < 20; ++s) ia.insert(a, 1e-5, inflow, nullptr);
  for (int s = 0; s < 10; ++s) ib.insert(b, 1e-5, inflow, nullptr);
  dem::Inserter resumed(feed(3.3e5));
  resumed.restore(ib.owed(), ib.inserted(), ib.random_counter());
  for (int s = 0; s < 10; ++s) resumed.insert(b, 1e-5, inflow, nullptr);
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    EXPECT_EQ(a.particles().x(i), b.particles().x(i)) << i;
}

// Two particles pressed together and sheared (a contact with tangential history) and a third
// far away, stored first so that the removal renumbers the pair.
void add_pair(dem::Particles& p) {
  p.add({0, 0, 0}, {1e-3, 0, 0}, kRadius, 1050);
  p.add({2 * kRadius - 2e-8, 0, 0}, {-1e-3, 2e-3, 0}, kRadius, 1050);
}

TEST(RemoveParticles, RenumbersAndKeepsHistories) {
  auto config = testing::table1_config();
  dem::DemSystem with(config), without(config);
  with.particles().add({5e-5, 5e-5, 5e-5}, {0, 0, 0}, kRadius, 1050);
  add_pair(with.particles());
  add_pair(without.particles());
  for (int s = 0; s < 50; ++s) {
    with.step();
    without.step();
  }
  ASSERT_GT(with.contacts(), 0u);
  const auto map = with.remove_particles({1, 0, 0});
  EXPECT_EQ(map, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(with.particles().id[0], 1);
  for (int s = 0; s < 50; ++s) {
    with.step();
    without.step();
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(with.particles().x(i), without.particles().x(i)) << i;
    EXPECT_EQ(with.particles().w(i), without.particles().w(i)) << i;
  }
}

// A DEM saved in the middle of a sheared contact (pair and wall histories, external loads) and
// restored into a fresh system continues bit for bit.
TEST(DemState, RestoresBitForBit) {
  auto walls = testing::floor_wall();
  auto config = testing::table1_config();
  config.gravity = {0, -9.81e4, 0};  // presses the pair onto the floor
  auto scene = [&](dem::DemSystem& d) {
    d.particles().add({0, kRadius - 1e-8, 0}, {1e-3, 0, 0}, kRadius, 1050);
    d.particles().add({2 * kRadius - 2e-8, kRadius - 1e-8, 0}, {-1e-3, 0, 0}, kRadius, 1050);
    d.set_external_force(0, {1e-10, 0, 0});
  };
  dem::DemSystem whole(config, walls.get()), half(config, walls.get());
  scene(whole);
  scene(half);
  for (int s = 0; s < 300; ++s) whole.step();
  for (int s = 0; s < 150; ++s) half.step();
  ASSERT_GE(half.contacts(), 3u);  // the pair and both particles on the floor
  StateMap state;
  half.save_state(state);
  dem::DemSystem resumed(config, walls.get());
  resumed.restore_state(state);
  for (int s = 0; s < 150; ++s) resumed.step();
  const auto &a = whole.particles(), &b = resumed.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.x(i), b.x(i)) << i;
    EXPECT_EQ(a.v(i), b.v(i)) << i;
    EXPECT_EQ(a.w(i), b.w(i)) << i;
  }
  EXPECT_EQ(whole.contacts(), resumed.contacts());
}

}  // namespace
}  // namespace cloglb
