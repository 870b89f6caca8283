// The fluid on blocks of a distributed grid against the same fluid on one block (run under
// mpirun with 1 to 4 ranks). Reference: the one-block run, which every rank also computes itself;
// tolerance: none. The halo moves populations without arithmetic and every sum the fluid makes
// over the grid (the inlet's normalisation) is taken in one fixed order, so every population and
// moment of every cell must be bit-identical, for every way the rank count splits the grid.
// Also the communicator's owner sums, which the immersed boundary's loads use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/exact_sum.hpp"
#include "lbm/diagnostics.hpp"
#include "lbm/fluid.hpp"
#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"

using namespace cloglb;
using lbm::FaceKind;

namespace {

using Solid = std::function<bool(int, int, int)>;

// Every factorisation of the rank count that fits the grid: splits along one, two, three axes.
std::vector<std::array<int, 3>> all_splits(int ranks, std::array<int, 3> n) {
  std::vector<std::array<int, 3>> out;
  for (int bx = 1; bx <= ranks; ++bx)
    for (int by = 1; by <= ranks; ++by)
      for (int bz = 1; bz <= ranks; ++bz)
        if (bx * by * bz == ranks && bx <= n[0] && by <= n[1] && bz <= n[2])
          out.push_back({bx, by, bz});
  return out;
}

void build(lbm::Fluid& f, const Solid& solid) {
  const auto& n = f.config().cells;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (solid && solid(i, j, k)) f.set_solid(i, j, k);
  f.initialize([](int i, int j, int k, double& rho, double u[3]) {
    // a state that differs from cell to cell, so a population in the wrong place shows
    rho = 1.0 + 1e-3 * std::sin(0.7 * i + 0.3 * j + 0.2 * k);
    u[0] = 0.01 * std::cos(0.4 * j), u[1] = 0.005 * std::sin(0.5 * k), u[2] = 0.003 * std::cos(i);
  });
}

// Runs the case on one block and on the world's blocks and counts, over every rank, the
// populations and moments that differ in any bit.
template <class Real>
std::int64_t differences(lbm::FluidConfig c, const Solid& solid, int steps,
                         std::array<int, 3> blocks) {
  const parallel::Comm world = parallel::Comm::world();
  lbm::Fluid one(c);
  build(one, solid);
  c.block = parallel::Decomposition{c.cells, blocks, lbm::periodic_axes(c.faces)}.block(world.rank());
  lbm::Fluid part(c, world);
  build(part, solid);
  for (int s = 0; s < steps; ++s) {
    one.step(s + 1 == steps);
    part.step(s + 1 == steps);
  }
  std::vector<Real> a, b;
  if constexpr (sizeof(Real) == 8)
    a = one.post_collision_state64(), b = part.post_collision_state64();
  else
    a = one.post_collision_state32(), b = part.post_collision_state32();
  const auto& g1 = one.grid();
  const auto& gp = part.grid();
  const auto& o = c.block.offset;
  std::int64_t differ = 0;
  for (int k = 0; k < gp.n[2]; ++k)
    for (int j = 0; j < gp.n[1]; ++j)
      for (int i = 0; i < gp.n[0]; ++i) {
        const std::int64_t x = gp.interior(i, j, k), y = g1.interior(i + o[0], j + o[1], k + o[2]);
        if (part.cell_type(x) != one.cell_type(y)) ++differ;
        if (part.cell_type(x) != lbm::CellType::fluid) continue;
        for (int q = 0; q < 19; ++q)
          differ += std::memcmp(&b[q * gp.ncell + x], &a[q * g1.ncell + y], sizeof(Real)) != 0;
        differ += std::memcmp(&part.density()[x], &one.density()[y], sizeof(double)) != 0;
        for (int d = 0; d < 3; ++d)
          differ += std::memcmp(&part.velocity()[d * gp.ncell + x],
                                &one.velocity()[d * g1.ncell + y], sizeof(double)) != 0;
      }
  return world.sum(differ);
}

template <class Real = double>
void expect_identical_on_every_split(const lbm::FluidConfig& c, const Solid& solid, int steps) {
  const parallel::Comm world = parallel::Comm::world();
  for (const auto& blocks : all_splits(world.size(), c.cells))
    EXPECT_EQ(differences<Real>(c, solid, steps, blocks), 0)
        << "blocks " << parallel::to_string(blocks) << ", " << steps << " steps";
}

lbm::FluidConfig channel() {
  lbm::FluidConfig c;
  c.cells = {20, 9, 8};
  c.collision.tau = 0.8;
  c.faces = {FaceKind::velocity_inlet, FaceKind::pressure_outlet,
             FaceKind::wall,           FaceKind::wall,
             FaceKind::wall,           FaceKind::wall};
  c.inlet_mean_velocity = 0.02;
  return c;
}

// A pillar across the channel's height, where the blocks meet.
bool pillar(int i, int j, int) { return (i - 9.5) * (i - 9.5) + (j - 4.0) * (j - 4.0) < 6.0; }

}  // namespace

TEST(MpiFluid, PeriodicBoxWithABodyForceAndASolid) {
  lbm::FluidConfig c;
  c.cells = {12, 10, 8};
  c.collision.tau = 0.7;
  c.body_force = {1e-5, 2e-6, 0};
  auto solid = [](int i, int j, int k) { return i >= 5 && i <= 7 && j >= 3 && j <= 6 && k < 5; };
  expect_identical_on_every_split(c, solid, 200);
  expect_identical_on_every_split(c, solid, 201);  // the AA sweep's other parity
}

TEST(MpiFluid, ChannelWithAPillarInTheAaSweep) {
  expect_identical_on_every_split(channel(), pillar, 300);
  expect_identical_on_every_split(channel(), pillar, 301);
}

TEST(MpiFluid, ChannelWithAPillarInTheTwoArraySweep) {
  lbm::FluidConfig c = channel();
  c.kernel = lbm::SweepKernel::vector;
  expect_identical_on_every_split(c, pillar, 300);
}

TEST(MpiFluid, ChannelInMrt) {
  lbm::FluidConfig c = channel();
  c.collision.model = lbm::CollisionModel::mrt;
  expect_identical_on_every_split(c, pillar, 150);
}

TEST(MpiFluid, ChannelInSinglePrecision) {
  lbm::FluidConfig c = channel();
  c.precision = lbm::Precision::float32;
  expect_identical_on_every_split<float>(c, pillar, 300);
}

TEST(MpiFluid, PlugInletWithPeriodicSidesAndMovingWalls) {
  lbm::FluidConfig c;
  c.cells = {16, 8, 9};
  c.collision.tau = 0.9;
  c.faces = {FaceKind::velocity_inlet, FaceKind::pressure_outlet,
             FaceKind::periodic,       FaceKind::periodic,
             FaceKind::wall,           FaceKind::wall};
  c.inlet_profile = lbm::InletProfile::plug;
  c.inlet_mean_velocity = 0.01;
  c.wall_velocity[int(lbm::Face::z_max)] = {0.02, 0.01, 0};
  expect_identical_on_every_split(c, pillar, 250);
}

// The reductions of lbm/diagnostics.hpp and the total mass, on blocks against one block.
TEST(MpiFluid, DiagnosticsAreTheSameBitsOnEveryRank) {
  const parallel::Comm world = parallel::Comm::world();
  lbm::FluidConfig c = channel();
  for (const auto& blocks : all_splits(world.size(), c.cells)) {
    c.block = parallel::Decomposition{c.cells, blocks, {false, false, false}}.block(world.rank());
    lbm::Fluid part(c, world);
    build(part, pillar);
    lbm::Fluid ref(channel());
    build(ref, pillar);
    for (int s = 0; s < 120; ++s) {
      ref.step(s + 1 == 120);
      part.step(s + 1 == 120);
    }
    auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    const auto f1 = lbm::plane_flux(ref, 0, 13), fp = lbm::plane_flux(part, 0, 13);
    EXPECT_TRUE(same(f1.mass, fp.mass) && same(f1.volume, fp.volume) && f1.cells == fp.cells)
        << parallel::to_string(blocks);
    const auto w1 = lbm::window_flux(ref, 1, {3, 2, 1}, {17, 3, 7});
    const auto wp = lbm::window_flux(part, 1, {3, 2, 1}, {17, 3, 7});
    EXPECT_TRUE(same(w1.mass, wp.mass) && w1.cells == wp.cells) << parallel::to_string(blocks);
    EXPECT_TRUE(same(lbm::plane_mean_density(ref, 0, 0), lbm::plane_mean_density(part, 0, 0)));
    EXPECT_TRUE(same(lbm::window_mean_density(ref, {2, 1, 1}, {18, 8, 7}),
                     lbm::window_mean_density(part, {2, 1, 1}, {18, 8, 7})));
    const auto h1 = lbm::check_health(ref), hp = lbm::check_health(part);
    EXPECT_TRUE(same(h1.max_speed, hp.max_speed) && h1.where == hp.where && hp.finite)
        << parallel::to_string(blocks);
    const auto m1 = lbm::mean_velocity(ref), mp = lbm::mean_velocity(part);
    for (int d = 0; d < 3; ++d) EXPECT_TRUE(same(m1[d], mp[d]));
    EXPECT_TRUE(same(ref.total_mass(), part.total_mass())) << parallel::to_string(blocks);
  }
}

// Comm::sum_by_owner against one exact sum of every rank's terms, which each rank forms itself
// (the terms are a function of rank and group). Reference: ExactSum over all terms; tolerance:
// none. Groups nonzero on some ranks only, zero on all, and terms over 60 decades and both signs.
TEST(MpiComm, SumByOwnerIsTheExactSumOfEveryRanksTerms) {
  const parallel::Comm comm = parallel::Comm::world();
  constexpr int kGroups = 7, kGroup = 3;
  auto term = [](int rank, int g, int k, int i) {
    const double magnitude = std::pow(10.0, double((rank * 7 + g * 5 + k * 3 + i) % 60) - 30);
    return ((rank + g + k + i) % 2 ? -1.0 : 1.0) * magnitude * (1.0 + 0.1 * i);
  };
  auto touches = [](int rank, int g) { return g != 3 && (g + rank) % 3 != 0; };
  std::vector<ExactSum> mine(kGroups * kGroup);
  std::vector<int> owners(kGroups);
  for (int g = 0; g < kGroups; ++g) {
    owners[g] = (g * 2) % comm.size();
    if (!touches(comm.rank(), g)) continue;
    for (int k = 0; k < kGroup; ++k)
      for (int i = 0; i < 5; ++i) mine[g * kGroup + k].add(term(comm.rank(), g, k, i));
  }
  const std::vector<double> by_owner = comm.sum_by_owner(mine, kGroup, owners);
  const std::vector<double> reduced = comm.sum(mine);
  for (int g = 0; g < kGroups; ++g)
    for (int k = 0; k < kGroup; ++k) {
      ExactSum all;
      for (int r = 0; r < comm.size(); ++r)
        if (touches(r, g))
          for (int i = 0; i < 5; ++i) all.add(term(r, g, k, i));
      const double expected = all.value();
      EXPECT_EQ(std::memcmp(&by_owner[g * kGroup + k], &expected, sizeof expected), 0)
          << "group " << g << " sum " << k << ": " << by_owner[g * kGroup + k] << " vs "
          << expected;
      EXPECT_EQ(std::memcmp(&reduced[g * kGroup + k], &expected, sizeof expected), 0);
    }
}
