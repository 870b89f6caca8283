// Whole-system checks of the DEM engine.
// - Neighbour search: exactly the pairs that brute force finds (periodic images included).
// - A 1,000-particle elastic gas (no damping, no friction) in a walled box conserves
//   kinetic + Hertz elastic energy to 1e-6 relative over 10^4 steps (velocity Verlet is
//   symplectic).
// - Without walls, linear and angular momentum (orbital + spin) are conserved to round-off with
//   friction and rolling friction on (all pair forces and torques are equal and opposite).
// - DLVO: a sphere released near a wall with damping settles in the secondary minimum at the gap
//   where the Derjaguin profile of docs/formulas.md has it (3.51 nm; tolerance 1%).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/dem_scenes.hpp"

namespace cloglb {
namespace {

using Eigen::Vector3d;
using testing::kRadius;

// Random non-overlapping spheres on a jittered lattice filling the box at about `fraction`.
void fill(dem::Particles& p, const dem::Box& box, int n, double speed, std::mt19937& rng,
          bool polydisperse = false) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Vector3d L = box.hi - box.lo;
  const int per_side = int(std::ceil(std::cbrt(double(n))));
  const double pitch = L.minCoeff() / per_side;
  int added = 0;
  for (int k = 0; k < per_side && added < n; ++k)
    for (int j = 0; j < per_side && added < n; ++j)
      for (int i = 0; i < per_side && added < n; ++i, ++added) {
        const double r = polydisperse ? kRadius * (0.6 + 0.4 * (u(rng) + 1) / 2) : kRadius;
        const double room = 0.5 * pitch - r;
        const Vector3d x = box.lo + pitch * Vector3d(i + 0.5, j + 0.5, k + 0.5) +
                           0.9 * room * Vector3d(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
        p.add(x, speed * Vector3d(u(rng), u(rng), u(rng)), r, 1000);
      }
}

// All pairs with surface gap below the cutoff, by the minimum image, ascending.
std::vector<std::pair<int, int>> brute_force_pairs(const dem::Particles& p, const dem::Box& box,
                                                   double cutoff) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < int(p.size()); ++i)
    for (int j = i + 1; j < int(p.size()); ++j)
      if (box.separation(p.x(i), p.x(j)).norm() - p.radius[i] - p.radius[j] < cutoff)
        pairs.emplace_back(i, j);
  return pairs;
}

TEST(Neighbours, MatchBruteForceIncludingPeriodicImages) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 6; ++trial) {
    dem::Box box;
    box.hi = {60e-6, 45e-6, 50e-6};
    box.periodic = {trial % 2 == 0, trial % 3 == 0, true};
    dem::Particles p;
    std::uniform_real_distribution<double> ux(0, 1);
    for (int i = 0; i < 400; ++i) {  // random, overlaps allowed: only geometry matters here
      const Vector3d x(box.hi.x() * ux(rng), box.hi.y() * ux(rng), box.hi.z() * ux(rng));
      p.add(x, Vector3d::Zero(), kRadius * (0.5 + ux(rng)), 1000);
    }
    const double cutoff = 0.8e-6;
    const auto brute = brute_force_pairs(p, box, cutoff);
    const auto found = dem::NeighbourList::pairs_within(p, box, cutoff);
    EXPECT_EQ(found, brute) << "trial " << trial;
    EXPECT_GT(brute.size(), 50u);
  }
}

// The search's paths: rows of cells (the common case), rows across a periodic face, the general
// stencil at the grid's edges, a hashed sparse box, a box one cell thin, and the parallel loop
// (above 4096 particles), each against all pairs by brute force.
TEST(Neighbours, EverySearchPathMatchesBruteForce) {
  struct Scene {
    Vector3d size;
    int count;
    std::array<bool, 3> periodic;
  };
  const Scene scenes[] = {
      {{60e-6, 45e-6, 50e-6}, 5000, {true, true, true}},     // parallel, dense, periodic
      {{60e-6, 45e-6, 50e-6}, 5000, {false, true, false}},   // parallel, walls on two axes
      {{2e-3, 2e-3, 2e-3}, 300, {true, true, true}},         // sparse: hashed cells
      {{60e-6, 45e-6, 9e-6}, 600, {true, true, true}},       // one cell along z
      {{20e-6, 60e-6, 50e-6}, 600, {true, false, true}}};    // two cells along x: no rows
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0, 1);
  for (const Scene& sc : scenes) {
    dem::Box box;
    box.hi = sc.size;
    box.periodic = sc.periodic;
    dem::Particles p;
    const bool sparse = sc.count == 300;
    for (int i = 0; i < sc.count; ++i) {
      Vector3d x(box.hi.x() * ux(rng), box.hi.y() * ux(rng), box.hi.z() * ux(rng));
      if (sparse)  // a clump of 60 um around the corner, across the periodic faces
        for (int a = 0; a < 3; ++a) x[a] = std::fmod(box.hi[a] + 60e-6 * (ux(rng) - 0.5), box.hi[a]);
      p.add(x, Vector3d::Zero(), kRadius * (0.5 + ux(rng)), 1000);
    }
    const double cutoff = 0.8e-6;
    const auto brute = brute_force_pairs(p, box, cutoff);
    EXPECT_EQ(dem::NeighbourList::pairs_within(p, box, cutoff), brute)
        << "box " << sc.size.transpose() << ", " << sc.count << " particles";
    EXPECT_GT(brute.size(), 50u);
  }
}

TEST(DemSystem, ElasticGasConservesEnergy) {
  dem::DemConfig c = testing::table1_config(2e-9);
  c.particle.restitution = c.wall.restitution = 1.0;  // beta = 0: no damping
  c.tangential = false;
  c.rolling = dem::RollingModel::none;
  c.box.lo = {0, 0, 0};
  c.box.hi = {55e-6, 55e-6, 55e-6};  // 1,000 spheres of 5 um: solid fraction 0.39
  geometry::Geometry walls;
  for (int a = 0; a < 3; ++a) {
    Vector3d n = Vector3d::Zero();
    n[a] = 1;
    walls.add(geometry::HalfSpace{c.box.lo, n});
    walls.add(geometry::HalfSpace{c.box.hi, -n});
  }
  dem::DemSystem s(c, &walls);
  std::mt19937 rng(7);
  fill(s.particles(), c.box, 1000, 0.05, rng);
  s.compute_forces();
  const double e0 = s.kinetic_energy() + s.elastic_energy();
  double worst = 0;
  std::size_t max_contacts = 0;
  for (int n = 1; n <= 10000; ++n) {
    s.step();
    max_contacts = std::max(max_contacts, s.contacts());
    if (n % 500 == 0)
      worst = std::max(worst, std::abs((s.kinetic_energy() + s.elastic_energy()) / e0 - 1));
  }
  RecordProperty("energy_error", std::to_string(worst));
  std::printf("elastic gas: max relative energy error %.2e, up to %zu contacts at once\n", worst,
              max_contacts);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(max_contacts, 20u) << "the gas must actually collide";
}

TEST(DemSystem, MomentumIsConservedWithoutWalls) {
  dem::DemConfig c = testing::table1_config(2e-9);
  c.box.lo = {0, 0, 0};
  c.box.hi = {23e-6, 23e-6, 23e-6};  // 64 spheres, nearly touching: they collide within the run
  c.rolling = dem::RollingModel::epsd;
  dem::DemSystem s(c);
  std::mt19937 rng(3);
  fill(s.particles(), c.box, 64, 0.2, rng, true);
  auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    p.set_w(i, 2e4 * Vector3d(std::sin(i * 1.0), std::cos(i * 2.0), 0.3));
  auto momenta = [&] {
    Vector3d P = Vector3d::Zero(), L = Vector3d::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
      P += p.mass[i] * p.v(i);
      L += p.x(i).cross(p.mass[i] * p.v(i)) + p.inertia[i] * p.w(i);
    }
    return std::make_pair(P, L);
  };
  const auto [P0, L0] = momenta();
  std::size_t max_contacts = 0;
  for (int n = 0; n < 20000; ++n) {
    s.step();
    max_contacts = std::max(max_contacts, s.contacts());
  }
  const auto [P1, L1] = momenta();
  double p_scale = 0, l_scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p_scale += p.mass[i] * p.v(i).norm();
    l_scale += p.x(i).norm() * p.mass[i] * p.v(i).norm() + p.inertia[i] * p.w(i).norm();
  }
  EXPECT_LT((P1 - P0).norm(), 1e-12 * p_scale);
  EXPECT_LT((L1 - L0).norm(), 1e-12 * l_scale);
  EXPECT_GE(max_contacts, 3u) << "contacts (with friction and rolling torques) must occur";
}

TEST(DemSystem, SphereSettlesInTheSecondaryMinimum) {
  dem::DemConfig c = testing::table1_config(1e-9);
  c.dlvo = true;
  for (dem::DlvoParams* d : {&c.dlvo_pp, &c.dlvo_pw}) {
    d->vdw = dem::VanDerWaals::derjaguin;
    d->kappa = dem::inverse_debye_length(100.0, 298.15, 78.5);
  }
  c.dlvo_pw.Z = dem::interaction_constant(-37e-3, -23e-3, 298.15, 78.5);
  dem::set_dlvo_switch(c.dlvo_pp, 15e-9);  // well outside the 3.5 nm minimum
  dem::set_dlvo_switch(c.dlvo_pw, 15e-9);
  c.viscous_damping = 2e6;  // about critical for the well's curvature
  auto floor = testing::floor_wall();
  dem::DemSystem s(c, floor.get());
  s.particles().add({0, kRadius + 6e-9, 0}, Vector3d::Zero(), kRadius, 1000);
  for (int n = 0; n < 50000; ++n) s.step();
  const double gap = s.particles().position[1][0] - kRadius;
  EXPECT_NEAR(gap / 1e-9, 3.513, 0.01 * 3.513);
  EXPECT_LT(std::abs(s.particles().velocity[1][0]), 1e-8) << "at rest";
}

}  // namespace
}  // namespace cloglb
