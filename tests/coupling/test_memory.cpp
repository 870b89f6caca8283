// The memory a run prints at its start and `check` estimates (per cell and per particle, from
// the element sizes of the arrays) against what the immersed boundary and the DEM really hold
// (the capacities of their arrays) once particles exist and a step has run. Tolerance 20%: the
// estimate counts the support cells of a sphere from its shell volume, and growing arrays hold
// some spare capacity.
#include <gtest/gtest.h>

#include "coupling/immersed_spheres.hpp"
#include "coupling/lubrication.hpp"
#include "dem/dem_system.hpp"
#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

TEST(Memory, ImmersedBoundaryHoldsWhatItEstimates) {
  lbm::FluidConfig cfg;
  cfg.cells = {32, 32, 32};
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  const coupling::IbmParams params;
  coupling::ImmersedSpheres ibm(fluid, params);
  const double radius = 3.0;  // 6 cells per diameter
  for (int k = 0; k < 4; ++k)
    ibm.add({Eigen::Vector3d(8 + 16 * (k % 2), 8 + 16 * (k / 2), 16), radius});
  for (int s = 0; s < 2; ++s) ibm.step(false);
  const MemoryUse m = coupling::ImmersedSpheres::memory_use(radius, params);
  const double estimate = m.per_cell * double(fluid.grid().ncell) + 4 * m.per_particle;
  EXPECT_NEAR(ibm.held_bytes() / estimate, 1.0, 0.2)
      << "held " << ibm.held_bytes() << " B, estimated " << estimate << " B";
  // and the per-particle part alone: what four spheres add to an empty immersed boundary
  coupling::ImmersedSpheres empty(fluid, params);
  empty.step(false);
  EXPECT_NEAR((ibm.held_bytes() - empty.held_bytes()) / (4 * m.per_particle), 1.0, 0.2);
}

TEST(Memory, DemHoldsWhatItEstimates) {
  dem::DemConfig c;
  c.dt = 1e-9;
  c.box.lo = {0, 0, 0};
  c.box.hi = {1e-4, 1e-4, 1e-4};
  dem::DemSystem s(c);
  const double r = 2.5e-6;
  for (int i = 0; i < 256; ++i)  // 8 x 8 x 4 spheres 1% of a radius apart: neighbour pairs
    s.particles().add({(i % 8 + 1) * 2.02 * r, (i / 8 % 8 + 1) * 2.02 * r, (i / 64 + 1) * 2.02 * r},
                      {0, 0, 0}, r, 1050);
  s.compute_forces();
  for (int k = 0; k < 3; ++k) s.step();
  const MemoryUse m = dem::DemSystem::memory_use(1, false, /*springs=*/true);
  const double pairs = 8 * 8 * 4 * 3 - 3 * 8 * 4 - 2 * 8 * 8;  // cube lattice edges (a lower
                                                               // bound: the skin adds diagonals)
  const double estimate = 256 * m.per_particle + pairs * m.per_pair;
  EXPECT_NEAR(s.held_bytes() / estimate, 1.0, 0.2)
      << "held " << s.held_bytes() << " B, estimated " << estimate << " B";
}

// Coupled, the DEM also holds the fluid's loads, the sub-steps' drag and added inertia and the
// pair resistance's implicit solve. The estimate's workspace is its bound (every particle in one
// cluster), which this lattice of spheres 50 nm apart, all linked by lubrication, reaches.
TEST(Memory, CoupledDemHoldsWhatItEstimates) {
  dem::DemConfig c;
  c.dt = 1e-9;
  c.box.lo = {0, 0, 0};
  c.box.hi = {1e-4, 1e-4, 1e-4};
  const double r = 2.5e-6;
  c.resistance = coupling::pair_resistance(coupling::lubrication_params(true, 1e-3, 0.625e-6, r));
  dem::DemSystem s(c);
  for (int i = 0; i < 256; ++i)
    s.particles().add({(i % 8 + 1) * 2.02 * r, (i / 8 % 8 + 1) * 2.02 * r, (i / 64 + 1) * 2.02 * r},
                      {0, 0, 0}, r, 1050);
  for (std::size_t i = 0; i < 256; ++i) {
    s.set_external_force(i, {1e-12, 0, 0});
    s.set_external_torque(i, {0, 0, 1e-18});
    s.set_applied_force(i, {0, 1e-13, 0});
    s.set_relative_drag(i, 1e-9, 1e-21, {0, 0, 0}, {0, 0, 0});
    s.set_added_inertia(i, 1e-14, 1e-26);
  }
  s.compute_forces();
  for (int k = 0; k < 3; ++k) s.step();
  const MemoryUse m = dem::DemSystem::memory_use(1, true, /*springs=*/true);
  const double pairs = 8 * 8 * 4 * 3 - 3 * 8 * 4 - 2 * 8 * 8;  // the lattice's edges, as above
  const double estimate = 256 * m.per_particle + pairs * m.per_pair;
  EXPECT_NEAR(s.held_bytes() / estimate, 1.0, 0.2)
      << "held " << s.held_bytes() << " B, estimated " << estimate << " B";
  // the resistance was solved (its arrays, the workspace among them, were filled)
  EXPECT_GT(s.last_solve_iterations(), 0);
}

// With tangential and rolling friction off a contact carries no springs: the pairs hold their
// lists and a contact flag only (a term that is off allocates nothing).
TEST(Memory, NoContactSpringsWithoutTangentialOrRollingFriction) {
  for (bool springs : {true, false}) {
    dem::DemConfig c;
    c.dt = 1e-9;
    c.tangential = springs;
    c.rolling = dem::RollingModel::none;
    c.box.lo = {0, 0, 0};
    c.box.hi = {1e-4, 1e-4, 1e-4};
    dem::DemSystem s(c);
    const double r = 2.5e-6;
    for (int i = 0; i < 64; ++i)
      s.particles().add(
          {(i % 4 + 1) * 1.99 * r, (i / 4 % 4 + 1) * 1.99 * r, (i / 16 + 1) * 1.99 * r}, {0, 0, 0},
          r, 1050);
    s.compute_forces();
    const MemoryUse m = dem::DemSystem::memory_use(1, false, springs);
    EXPECT_EQ(m.per_pair, springs ? 17.0 + sizeof(dem::ContactSprings) : 17.0);
    EXPECT_GT(s.contacts(), 0u);  // touching spheres: contacts counted either way
    const double per_particle = 64 * m.per_particle;
    EXPECT_LT(s.held_bytes(), per_particle + 2.0 * 144 * m.per_pair)
        << "a 4 x 4 x 4 lattice has 144 touching pairs";
  }
}

}  // namespace
}  // namespace cloglb
