#pragma once
// The settling sphere of ten Cate et al. (2002, Phys. Fluids 14:4012), cases E1-E4
// (validation/reference/ten_cate_2002_settling_sphere.csv): a 15 mm sphere of 1120 kg/m^3
// released at rest with its centre 120 mm above the bottom of a closed 100 x 100 x 160 mm box
// of silicone oil, resolved by the immersed boundary and moved by the DEM (ResolvedCoupling).
// Shared by the ctest check and the study program.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "coupling/resolved_coupling.hpp"
#include "dem/dem_system.hpp"
#include "dem/time_scales.hpp"
#include "geometry/primitives.hpp"
#include "lbm/fluid.hpp"
#include "support/numerics.hpp"

namespace cloglb::validation {

struct TenCateCase {
  const char* name;
  double rho_f, mu, u_max_ref;  // kg/m^3, Pa s, m/s (ten Cate et al. Table 2)
};
inline const TenCateCase kTenCate[4] = {{"E1", 970, 0.373, 0.035986},
                                        {"E2", 965, 0.212, 0.05718},
                                        {"E3", 962, 0.113, 0.087269},
                                        {"E4", 960, 0.058, 0.12224}};

struct TrajectoryPoint {
  double t, height, velocity;  // s, centre above the bottom (m), settling velocity (m/s, > 0 down)
};

struct SettlingResult {
  std::vector<TrajectoryPoint> trajectory;
  double u_max = 0, tau = 0;
  int nx = 0, nz = 0, substeps = 0;
  double seconds_per_step = 0;
};

// cells_per_diameter sets dx = 15 mm / D; the time step makes the reference peak speed a lattice
// velocity of `lattice_speed` (Mach number 0.05 / c_s = 0.09 by default).
inline SettlingResult settle(const TenCateCase& c, double cells_per_diameter,
                             double lattice_speed = 0.05, const Numerics& numerics = {}) {
  const double d = 0.015, rho_s = 1120, g = 9.81;
  const double dx = d / cells_per_diameter;
  const double dt = lattice_speed * dx / c.u_max_ref;
  const Units units(dx, dt, c.rho_f);
  SettlingResult r;
  r.nx = int(std::lround(0.1 / dx));
  r.nz = int(std::lround(0.16 / dx));
  lbm::FluidConfig fc;
  fc.cells = {r.nx, r.nx, r.nz};
  for (auto& f : fc.faces) f = lbm::FaceKind::wall;
  r.tau = 0.5 + 3.0 * units.viscosity_to_lattice(c.mu / c.rho_f);
  fc.collision.tau = r.tau;
  fc.precision = numerics.precision;
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});

  geometry::Geometry bottom;
  bottom.add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
  dem::DemConfig dc;
  dc.gravity = {0, 0, -g};
  dc.rolling = dem::RollingModel::none;
  dc.particle.density = rho_s;
  dc.box.hi = {r.nx * dx, r.nx * dx, r.nz * dx};
  dc.resistance = coupling::pair_resistance(
      coupling::lubrication_params(numerics.lubrication, c.mu, dx, 0.5 * d));
  // sub-steps: the DEM step at most a fraction (0.2) of the Rayleigh time of the (Table 1)
  // sphere material
  const double rayleigh = dem::rayleigh_time(0.5 * d, dc.particle);
  r.substeps = std::max(1, int(std::ceil(dt / (numerics.dem_dt_over_rayleigh * rayleigh))));
  dc.dt = dt / r.substeps;
  dem::DemSystem dem(dc, &bottom);
  const double x0 = 0.5 * r.nx * dx;
  dem.particles().add({x0, x0, 0.12}, Eigen::Vector3d::Zero(), 0.5 * d, rho_s);
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = r.substeps;
  cc.ibm = numerics.ibm();
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  const auto& p = dem.particles();
  const auto start = std::chrono::steady_clock::now();
  long steps = 0;
  // until the gap to the bottom is a tenth of a diameter (the peak speed comes well before)
  while (p.position[2][0] - 0.5 * d > 0.1 * d && steps < long(6.0 / dt)) {
    coupled.step();
    ++steps;
    const double v = -p.velocity[2][0];
    r.trajectory.push_back({steps * dt, p.position[2][0], v});
    r.u_max = std::max(r.u_max, v);
  }
  r.seconds_per_step =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
  return r;
}

}  // namespace cloglb::validation
