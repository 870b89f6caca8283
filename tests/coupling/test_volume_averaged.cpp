// The unresolved coupling's volume-averaged fluid (coupling/unresolved_coupling.hpp), on its own
// terms: the closure's predictions for uniform suspensions, which the scheme must reproduce, and
// the references they are compared with.
// - the divided map: 32 and 81 satellite points for 4 and 5 per diameter (counted by hand); its
//   weights sum to one and their centroid is the particle's centre to round-off (cloud-in-cell
//   keeps the first moment); a shift of 1e-6 cells moves no weight by more than 1e-5 (continuous
//   in the position); the lattice gradient of a linear field is its slope to round-off; the
//   gradient and the neighbour list at every cell of a grid with periodic and closed faces and a
//   solid cell are their link-by-link definitions to the bit;
// - rest: a fluid at rest around fixed particles stays at rest to round-off (1e-15 lattice
//   units; with the plain equilibrium and the force p grad(eps) alone it flowed at 7e-4);
// - hindered settling: a periodic array of 8 spheres per cell (every cell the same void
//   fraction, cells of 3-3.5 diameters), settling under gravity with the mean pressure gradient
//   that carries the suspension's weight. Model A's balance gives a slip u_f - v_p =
//   v_Stokes / (eps F(phi, Re)), which the run reproduces within 0.1% (the residual is the
//   approach to the steady state); the particle velocity in the zero-volume-flux frame,
//   v_Stokes / F, is printed against Richardson & Zaki (1954), (1 - phi)^4.65, which the
//   Koch-Hill closure of fixed arrays does not reproduce for mobile suspensions (it gives 0.35
//   against 0.61 at phi = 0.1: the sqrt(phi) screening term of fixed beds);
// - the same run conserves fluid + particle momentum to round-off (1e-9 of the impulse gravity
//   gave the particles): gravity and the fluid's body force cancel, and the pressure terms cancel
//   exactly;
// - feeding: a particle fed into fluid at rest (after the coupling has stepped, as the feed does)
//   feels no pressure force and leaves the fluid at rest to round-off: its fluid is displaced
//   in the step it arrives, so the pressure it meets is divided by the void fraction before its
//   arrival (with the void fraction after, it met c_s^2 (1 / eps - 1) in its own cells);
// - a particle whose response time is a twelfth of the step (K dt / m = 12), set moving through
//   fluid at rest, ends the first step with the velocity it shares with the fluid its cells hold
//   in the lattice's sense of the step's velocity ((j + F / 2) / rho, half the step's impulse),
//   m v0 / (m + 2 M), M = 1 / sum_c (w_c^2 / m_c) from its map, within 15% (it measures 5.2e-7
//   against 4.6e-7 m/s; solving fluid and particle in turn left it at 6.5e-6, draining its
//   momentum over several steps), behind the velocity it sees by less than 1 / x of its first
//   slip, with momentum conserved to round-off;
// - a free sphere of 2 cells in a slit of 4 moves at the same speed at tau 0.8 to 3 within 2.5%
//   (the TRT's steady solutions do not depend on tau at a fixed Lambda);
// - fixed packed bed: the same arrays held still, driven by a body force G (the mean pressure
//   gradient): the superficial velocity U reproduces the closure's G = 18 mu phi F U / d^2 within
//   0.1%, which at phi = 0.45 is Carman-Kozeny's 180 mu U phi^2 / (eps^3 d^2) (Koch-Hill's dense
//   branch F = 10 phi / eps^3 is that law); Ergun (150, + 1.75 rho U^2 phi / (eps^3 d)) is
//   printed, 17% below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

#include "coupling/drag_correlations.hpp"
#include "coupling/unresolved_coupling.hpp"
#include "kernels/d3q19.hpp"
#include "kernels/void_fraction.hpp"

namespace cloglb {
namespace {

using Eigen::Vector3d;

constexpr double kDx = 10e-6, kNu = 1e-6, kRho = 1000, kMu = kRho * kNu;

struct Scene {
  Units units = Units::from_tau(kDx, kNu, 1.0, kRho);
  std::unique_ptr<lbm::Fluid> fluid;
  std::unique_ptr<dem::DemSystem> dem;
  std::unique_ptr<coupling::UnresolvedCoupling> coupled;
  int L = 0;

  // A periodic box of L^3 cells; `body_force` in N/m^3.
  Scene(int cells, Vector3d gravity, int substeps, Vector3d body_force = Vector3d::Zero())
      : L(cells) {
    lbm::FluidConfig fc;
    fc.cells = {L, L, L};
    fc.collision.tau = 1.0;
    for (int a = 0; a < 3; ++a) fc.body_force[a] = units.force_density_to_lattice(body_force[a]);
    fluid = std::make_unique<lbm::Fluid>(fc);
    fluid->initialize([](int, int, int, double&, double*) {});
    dem::DemConfig dc;
    dc.dt = units.dt() / substeps;
    dc.gravity = gravity;
    dc.box.hi = Vector3d::Constant(L * kDx);
    dc.box.periodic = {true, true, true};
    dem = std::make_unique<dem::DemSystem>(dc);
  }
  void couple(int substeps) {
    coupling::UnresolvedCouplingConfig cc;
    cc.dem_substeps = substeps;
    coupled = std::make_unique<coupling::UnresolvedCoupling>(*fluid, *dem, units, cc, kMu);
  }
  // 8 spheres per cell on a cubic lattice of spacing dx/2: solid fraction phi in every cell.
  void array(double phi, double density) {
    const double d = kDx * std::cbrt(phi / (8 * M_PI / 6));
    for (int k = 0; k < 2 * L; ++k)
      for (int j = 0; j < 2 * L; ++j)
        for (int i = 0; i < 2 * L; ++i)
          dem->particles().add(0.5 * kDx * Vector3d(i + 0.5, j + 0.5, k + 0.5), Vector3d::Zero(),
                               0.5 * d, density);
  }
  double max_speed() const {
    const auto& v = fluid->velocity();
    const std::int64_t N = fluid->grid().ncell;
    double m = 0;
    for (std::int64_t c = 0; c < N; ++c) m = std::max(m, std::hypot(v[c], v[N + c], v[2 * N + c]));
    return m;
  }
  // Mean intrinsic fluid velocity along z (SI), over the fluid cells.
  double fluid_velocity(int a) const {
    const auto& g = fluid->grid();
    double s = 0;
    for (int k = 0; k < L; ++k)
      for (int j = 0; j < L; ++j)
        for (int i = 0; i < L; ++i) s += fluid->velocity()[a * g.ncell + g.interior(i, j, k)];
    return units.velocity_to_si(s / (double(L) * L * L));
  }
  // Fluid + particle momentum along a (SI), less the drag the fluid has still to receive.
  double momentum(int a) const {
    const auto& g = fluid->grid();
    double m = 0;
    for (int k = 0; k < L; ++k)
      for (int j = 0; j < L; ++j)
        for (int i = 0; i < L; ++i)
          for (int q = 0; q < 19; ++q) {
            const int c[3] = {d3q19::cx[q], d3q19::cy[q], d3q19::cz[q]};
            m += fluid->population(q, g.interior(i, j, k)) * c[a];
          }
    m *= kRho * std::pow(kDx, 4) / units.dt();
    const auto& p = dem->particles();
    for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[a][i];
    return m - coupled->pending_reaction()[a] * units.dt();
  }
};

TEST(VoidFractionMap, SatellitePointsKeepVolumeAndCentroidAndMoveContinuously) {
  EXPECT_EQ(kernels::satellite_points(4, nullptr), 32);
  EXPECT_EQ(kernels::satellite_points(5, nullptr), 81);
  const int k = 5, points = kernels::satellite_points(k, nullptr), size = 8 * points;
  std::vector<double> offsets(3 * points);
  kernels::satellite_points(k, offsets.data());
  lbm::PaddedGrid g({12, 12, 12});
  kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {12, 12, 12}, {false, false, false}, nullptr};
  auto map = [&](double x0, std::vector<std::int64_t>& cells, std::vector<double>& w) {
    double xs[3] = {x0, 6.13, 5.71}, d = 2.5;
    const double* x[3] = {&xs[0], &xs[1], &xs[2]};
    int count = 0;
    cells.assign(size, 0);
    w.assign(size, 0.0);
    kernels::divided_stencils(mg, offsets.data(), points, x, &d, 1,
                              {size, &count, cells.data(), w.data()});
    return count;
  };
  std::vector<std::int64_t> cells, cells2;
  std::vector<double> w, w2;
  const int count = map(5.37, cells, w);
  double sum = 0, centroid[3] = {0, 0, 0};
  for (int t = 0; t < count; ++t) {
    const auto c = g.coords(cells[t]);
    sum += w[t];
    for (int a = 0; a < 3; ++a) centroid[a] += w[t] * (c[a] - 1 + 0.5);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(centroid[0], 5.37, 1e-13);
  EXPECT_NEAR(centroid[1], 6.13, 1e-13);
  EXPECT_NEAR(centroid[2], 5.71, 1e-13);
  ASSERT_EQ(map(5.37 + 1e-6, cells2, w2), count);
  double moved = 0;
  for (int t = 0; t < count; ++t) moved = std::max(moved, std::abs(w2[t] - w[t]));
  EXPECT_LT(moved, 1e-5);
  // the lattice gradient of v = 0.3 x - 0.2 y + 0.7 z
  std::vector<double> v(g.ncell, 0.0);
  for (int z = 0; z < 12; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) v[g.interior(x, y, z)] = 0.3 * x - 0.2 * y + 0.7 * z;
  const std::int64_t at = g.interior(4, 5, 6);
  double gx, gy, gz;
  double* grad[3] = {&gx, &gy, &gz};
  kernels::lattice_gradient(mg, v.data(), nullptr, &at, 1, grad);
  EXPECT_NEAR(gx, 0.3, 1e-14);
  EXPECT_NEAR(gy, -0.2, 1e-14);
  EXPECT_NEAR(gz, 0.7, 1e-14);
}

// The lattice gradient and the neighbour list at every cell of a small grid whose faces are
// periodic along x and z and closed along y, with a solid cell, against their definitions link
// by link (a neighbour beyond a closed face or solid gives the cell's own value; periodic faces
// wrap): the same bits at the cells a cell away from every face, which take the strides alone,
// and at those next to a face.
TEST(VoidFractionMap, LatticeGradientAndNeighbourListFollowTheirDefinitionsAtEveryCell) {
  const int n[3] = {5, 4, 3};
  lbm::PaddedGrid g({n[0], n[1], n[2]});
  std::vector<std::uint8_t> solid(g.ncell, 0);
  solid[g.interior(2, 1, 1)] = 1;
  const kernels::MarkerGrid mg{g.ncell,     g.sx, g.sxy, {n[0], n[1], n[2]}, {true, false, true},
                               solid.data()};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<double> v(g.ncell), e(g.ncell);
  for (auto& x : v) x = u(rng);
  for (auto& x : e) x = u(rng);
  auto wrap = [](int c, int m) { return ((c % m) + m) % m; };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (solid[x]) continue;
        double gr[3];
        double* grad[3] = {&gr[0], &gr[1], &gr[2]};
        kernels::lattice_gradient(mg, v.data(), e.data(), &x, 1, grad);
        std::vector<std::int32_t> slot(g.ncell, 0);
        std::vector<std::int64_t> list(19);
        const std::int64_t listed =
            kernels::list_with_neighbours(mg, &x, 1, slot.data(), list.data());
        double s[3] = {0, 0, 0};
        std::vector<std::int64_t> expected = {x};
        for (int q = 1; q < 19; ++q) {
          const int c[3] = {d3q19::cx[q], d3q19::cy[q], d3q19::cz[q]};
          const int y = j + c[1];
          std::int64_t to = -1;
          if (y >= 0 && y < n[1]) to = g.interior(wrap(i + c[0], n[0]), y, wrap(k + c[2], n[2]));
          const bool fluid = to >= 0 && solid[to] == 0;
          const double value = fluid ? v[to] / e[to] : v[x] / e[x];
          for (int a = 0; a < 3; ++a) s[a] += d3q19::w[q] * c[a] * value;
          if (fluid && std::find(expected.begin(), expected.end(), to) == expected.end())
            expected.push_back(to);
        }
        for (int a = 0; a < 3; ++a)
          EXPECT_EQ(gr[a], s[a] / d3q19::cs2) << i << " " << j << " " << k;
        EXPECT_EQ(std::vector<std::int64_t>(list.begin(), list.begin() + listed), expected)
            << i << " " << j << " " << k;
      }
}

// The void fraction a particle sees in its own map (weights times its cells' eps), over 400
// random positions in a cell, at 2 cells per diameter: its spread with position, which the drag
// follows (Koch-Hill's eps^2 F changes by about 2% per 1% of eps near eps = 0.66), shrinks from 3%
// at 4 points per diameter to below 1% from 5 on.
TEST(VoidFractionMap, TheVoidFractionAParticleSeesHardlyDependsOnItsPositionFromFivePoints) {
  lbm::PaddedGrid g({8, 8, 8});
  kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {8, 8, 8}, {false, false, false}, nullptr};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k : {4, 5, 6, 8}) {
    const int points = kernels::satellite_points(k, nullptr), size = 8 * points;
    std::vector<double> offsets(3 * points), w(size), eps(g.ncell);
    std::vector<std::int64_t> cells(size);
    kernels::satellite_points(k, offsets.data());
    double sum = 0, sum2 = 0;
    const int samples = 400;
    for (int s = 0; s < samples; ++s) {
      double xs[3] = {4 + unit(rng), 4 + unit(rng), 4 + unit(rng)}, d = 2.0;
      const double* x[3] = {&xs[0], &xs[1], &xs[2]};
      int count = 0;
      kernels::divided_stencils(mg, offsets.data(), points, x, &d, 1,
                                {size, &count, cells.data(), w.data()});
      std::fill(eps.begin(), eps.end(), 1.0);
      for (int t = 0; t < count; ++t) eps[cells[t]] -= M_PI / 6 * d * d * d * w[t];
      double seen = 0;
      for (int t = 0; t < count; ++t) seen += w[t] * eps[cells[t]];
      sum += seen;
      sum2 += seen * seen;
    }
    const double mean = sum / samples, spread = std::sqrt(sum2 / samples - mean * mean) / mean;
    std::printf("%d points per diameter: seen eps %.4f, spread with position %.2f%%\n", k, mean,
                100 * spread);
    if (k == 4) {
      EXPECT_GT(spread, 0.02);
    }
    if (k >= 5) {
      EXPECT_LT(spread, 0.01);
    }
  }
}

TEST(VolumeAveragedFluid, FluidAtRestAroundParticlesStaysAtRest) {
  Scene s(16, Vector3d::Zero(), 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 10; ++i)
    s.dem->particles().add(s.L * kDx * Vector3d(u(rng), u(rng), u(rng)), Vector3d::Zero(), 2.5e-6,
                           1e12);
  s.couple(1);
  for (int step = 0; step < 300; ++step) s.coupled->step();
  std::printf("max |u| after 300 steps %.3e (lattice)\n", s.max_speed());
  EXPECT_LT(s.max_speed(), 1e-15);
}

TEST(VolumeAveragedFluid, AParticleFedIntoFluidAtRestLeavesItAtRest) {
  Scene s(16, Vector3d::Zero(), 1);
  s.couple(1);
  for (int step = 0; step < 3; ++step) s.coupled->step();
  // fed in after the coupling has stepped: its fluid is displaced within the next step
  s.dem->particles().add(8 * kDx * Vector3d(1.03, 0.97, 1.01), Vector3d::Zero(), 2.5e-6, kRho);
  s.coupled->step();
  const double force = s.coupled->pressure_force(0).norm();
  for (int step = 0; step < 100; ++step) s.coupled->step();
  // the scale of a pressure c_s^2 (1 / eps - 1) over a cell on the particle's volume
  const double scale = s.units.force_to_si(M_PI / 6 * std::pow(5e-6 / kDx, 3));
  std::printf("pressure force at feeding %.3e N (scale %.3e N); max |u| after 100 steps %.3e\n",
              force, scale, s.max_speed());
  EXPECT_LT(force, 1e-12 * scale);
  EXPECT_LT(s.max_speed(), 1e-15);
  EXPECT_LT(s.dem->particles().v(0).norm(), 1e-15 * s.units.velocity_to_si(1.0));
}

TEST(VolumeAveragedFluid, AParticleHeldByAStiffDragMovesWithItsFluidAtOnce) {
  // d = 5 um in cells of 10 um: K dt / m = 3 pi mu d dt / m, about 12 (the response time is a
  // twelfth of the step); set moving through fluid at rest
  Scene s(8, Vector3d::Zero(), 20);
  const Vector3d at = 4 * kDx * Vector3d(1.03, 0.97, 1.01);
  const double v0 = 1e-4;
  s.dem->particles().add(at, Vector3d(v0, 0, 0), 2.5e-6, kRho);
  s.couple(20);
  const double p0 = s.momentum(0), m = s.dem->particles().mass[0];
  const double x = 3 * M_PI * kMu * 5e-6 * s.units.dt() / m;
  // the fluid its cells hold, M = 1 / sum_c (w_c^2 / m_c), from its map (each cell once)
  const int k = s.coupled->points_per_diameter(), points = kernels::satellite_points(k, nullptr);
  std::vector<double> offsets(3 * points), w(8 * points);
  std::vector<std::int64_t> cells(8 * points);
  kernels::satellite_points(k, offsets.data());
  const auto& g = s.fluid->grid();
  const kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {8, 8, 8}, {true, true, true}, nullptr};
  double xs[3] = {at[0] / kDx, at[1] / kDx, at[2] / kDx}, d = 0.5;
  const double* xp[3] = {&xs[0], &xs[1], &xs[2]};
  int count = 0;
  kernels::divided_stencils(mg, offsets.data(), points, xp, &d, 1,
                            {8 * points, &count, cells.data(), w.data()});
  std::map<std::int64_t, double> share;
  for (int t = 0; t < count; ++t) share[cells[t]] += w[t];
  const double volume = M_PI / 6 * d * d * d;  // lattice units: the cells' fluid is 1 - V w
  double mobility = 0;
  for (const auto& [c, wc] : share) mobility += wc * wc / (1 - volume * wc);
  const double mass = s.units.density() * std::pow(kDx, 3), M = mass / mobility;
  s.coupled->step();
  const double v = s.dem->particles().v(0)[0], seen = s.coupled->fluid_velocity(0)[0];
  // the lattice's velocity of the cells over the step (Guo's, (j + F / 2) / rho) when the pair
  // locks: the fluid holds half of the step's impulse, M U = m (v0 - U) / 2
  const double pair = m * v0 / (m + 2 * M);
  std::printf("K dt / m %.1f: after one step v %.4e, seen %.4e m/s; the pair's %.4e; slip %.2e "
              "of the first\n", x, v, seen, pair, (v - seen) / v0);
  EXPECT_GT(x, 10);
  // the particle ends with the velocity it shares with its cells, as momentum conservation and
  // the drag's decay (exp(-x) < e^-10) have it, within 15% (the fluid's cells are not one body:
  // each keeps some of its own velocity)
  EXPECT_NEAR(v, pair, 0.15 * pair);
  // The DEM's lump holds the impulse the exchange predicted at its mean over the step while the
  // drag decays, which leaves the particle I m / (K dt (m + M)) behind its lump: below 1 / x of
  // the first slip.
  EXPECT_LT(std::abs(v - seen), v0 / x);
  // momentum to round-off: the fluid's, summed over 512 x 19 populations of about 1/19 each,
  // against m v0 of 1e-5 in lattice units (the y component, zero at the start, shows the same
  // 1e-11 of m v0 over the next steps)
  EXPECT_LT(std::abs(s.momentum(0) - p0), 1e-10 * m * v0);
}

TEST(VolumeAveragedFluid, HinderedSettlingOfAUniformArrayFollowsTheClosure) {
  for (double phi : {0.05, 0.1, 0.2, 0.3}) {
    // polystyrene-like spheres, whose response time rho_p d^2 / (18 mu eps^2 F), 0.1-0.5 us,
    // is far below the sub-step (the DEM integrates the drag of their own motion exactly)
    const double rho_p = 1050, g = 9.81;
    const int L = 4, substeps = 5;
    const double d = kDx * std::cbrt(phi / (8 * M_PI / 6));
    const double weight = (rho_p - kRho) * M_PI / 6 * d * d * d * g;
    const double n = 8 / std::pow(kDx, 3);  // spheres per volume
    Scene s(L, Vector3d(0, 0, -g), substeps, Vector3d(0, 0, n * weight));
    s.array(phi, rho_p);
    s.couple(substeps);
    const double p0 = s.momentum(2);
    const int steps = 400;
    for (int step = 0; step < steps; ++step) s.coupled->step();
    // what gravity gave the particles, and the fluid's body force took away again
    const double impulse = double(s.dem->particles().size()) * weight * steps * s.units.dt();
    const double v_p = s.dem->particles().velocity[2][0], u_f = s.fluid_velocity(2);
    const double slip = u_f - v_p, eps = 1 - phi, v_stokes = weight / (3 * M_PI * kMu * d);
    const double re = kRho * d * eps * std::abs(slip) / kMu;
    const double F = coupling::koch_hill_factor(phi, re);
    const double ratio = slip * eps * F / v_stokes;
    // in the frame of zero volume flux, eps u_f + phi v_p = 0
    const double v_zero_flux = v_p - (eps * u_f + phi * v_p);
    std::printf(
        "phi %.2f: slip %.4e m/s, closure %.4e (ratio %.5f); v/v_Stokes %.4f, Koch-Hill 1/F "
        "%.4f, Richardson-Zaki %.4f; momentum drift %.1e of an impulse %.1e\n",
        phi, slip, v_stokes / (eps * F), ratio, -v_zero_flux / v_stokes, 1 / F, std::pow(eps, 4.65),
        s.momentum(2) - p0, impulse);
    EXPECT_NEAR(ratio, 1.0, 1e-3) << "phi " << phi;
    EXPECT_NEAR(-v_zero_flux / v_stokes, 1 / F, 1e-3 / F) << "phi " << phi;
    EXPECT_LT(std::abs(s.momentum(2) - p0), 1e-9 * impulse);
  }
}

TEST(VolumeAveragedFluid, PackedBedPressureDropFollowsTheClosureAndCarmanKozeny) {
  const double phi = 0.45, G = 2e4;  // N/m^3: U of about 2 um/s, Re 1e-5
  Scene s(4, Vector3d::Zero(), 1, Vector3d(G, 0, 0));
  s.array(phi, 1e15);  // held still by their mass
  s.couple(1);
  for (int step = 0; step < 600; ++step) s.coupled->step();
  const double eps = 1 - phi, d = 2 * s.dem->particles().radius[0];
  const double U = eps * s.fluid_velocity(0);
  const double re = kRho * d * std::abs(U) / kMu;
  const double closure = 18 * kMu * phi * coupling::koch_hill_factor(phi, re) * U / (d * d);
  const double carman_kozeny = 180 * kMu * U * phi * phi / (eps * eps * eps * d * d);
  const double ergun =
      carman_kozeny * 150 / 180 + 1.75 * kRho * U * U * phi / (eps * eps * eps * d);
  std::printf(
      "U %.4e m/s: G %.4e Pa/m, closure %.4e (%.5f), Carman-Kozeny %.4e (%.4f), Ergun "
      "%.4e (%.4f)\n",
      U, G, closure, G / closure, carman_kozeny, G / carman_kozeny, ergun, G / ergun);
  EXPECT_NEAR(G / closure, 1.0, 1e-3);
  EXPECT_NEAR(G / carman_kozeny, 1.0, 1e-3);
}

// A neutrally buoyant sphere of 2 cells on the mid-plane of a slit 4 cells wide, driven by a body
// force (Stokes flow, Re 2e-3), at steady state after 40 viscous times: its speed over the clear
// slit's peak (the clear slit itself is exact, TRT's walls being halfway at Lambda = 3/16).
double free_sphere_speed_in_a_slit(double tau) {
  const double H = 4 * kDx, Umax = 1e-4, G = 8 * kMu * Umax / (H * H);
  Units units = Units::from_tau(kDx, kNu, tau, kRho);
  lbm::FluidConfig fc;
  fc.cells = {8, 4, 8};
  fc.collision.tau = tau;
  fc.faces[2] = fc.faces[3] = lbm::FaceKind::wall;
  fc.body_force[0] = units.force_density_to_lattice(G);
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  const int substeps = 4;
  dc.dt = units.dt() / substeps;
  dc.box.hi = Vector3d(8 * kDx, 4 * kDx, 8 * kDx);
  dc.box.periodic = {true, false, true};
  dem::DemSystem dem(dc);
  dem.particles().add(Vector3d(4.1 * kDx, 2 * kDx, 4.2 * kDx), Vector3d::Zero(), kDx, kRho);
  coupling::UnresolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  coupling::UnresolvedCoupling coupled(fluid, dem, units, cc, kMu);
  const int steps = int(40 * H * H / kNu / units.dt());
  for (int s = 0; s < steps; ++s) coupled.step();
  return dem.particles().v(0)[0] / Umax;
}

TEST(VolumeAveragedFluid, AFreeSphereInASlitMovesAtTheSameSpeedWhateverTau) {
  // Reference: at a fixed TRT parameter Lambda a steady Stokes solution does not depend on the
  // viscosity's lattice value (Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput. Phys.
  // 3:427), so the same physical scene at another tau must give the same speed; tolerance 2.5%
  // over tau 0.8-3. It measures 1.8%, from the particle's motion: held still, the same sphere
  // feels the same force at every tau to 1e-6 (with 1 or 16 sub-steps alike, the speeds are the
  // same to 5 digits). The particle and its cells exchange momentum at the lattice's
  // velocity of the step, (j + F / 2) / rho: the post-collision velocity (j + F) / rho, which the
  // exchange first solved for, runs F / (2 rho) ahead of it where the particle's drag loads its
  // cells, a bias that grows with tau: that sphere ran at 1.05, 1.06, 1.13 and 1.20 U_max at tau
  // 0.8, 1, 2 and 3.
  std::vector<double> speed;
  for (double tau : {0.8, 1.0, 2.0, 3.0}) {
    speed.push_back(free_sphere_speed_in_a_slit(tau));
    std::printf("tau %.1f: the sphere runs at %.4f U_max\n", tau, speed.back());
  }
  const auto [lo, hi] = std::minmax_element(speed.begin(), speed.end());
  EXPECT_LT(*hi / *lo - 1, 0.025);
}

}  // namespace
}  // namespace cloglb
