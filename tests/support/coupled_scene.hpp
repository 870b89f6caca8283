#pragma once
// A lattice fluid, a DEM and the resolved coupling between them, for the coupling's validation
// tests. The scenes are set up in lattice terms (cells, tau) and mapped to SI with dx = 1 um,
// water-like density 1000 kg/m^3 and viscosity 1e-6 m^2/s, so the DEM works in its usual units.
#include <memory>

#include "core/units.hpp"
#include "coupling/resolved_coupling.hpp"
#include "dem/dem_system.hpp"
#include "geometry/primitives.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::testing {

struct CoupledScene {
  Units units{1e-6, 1e-7, 1000};
  std::unique_ptr<lbm::Fluid> fluid;
  std::unique_ptr<dem::DemSystem> dem;
  std::unique_ptr<coupling::ResolvedCoupling> coupling;
  std::unique_ptr<geometry::Geometry> walls;  // the particles' walls, if any

  double dx() const { return units.dx(); }
  // Lattice-unit helpers for the test's assertions.
  double lattice_velocity(double v_si) const { return units.velocity_to_lattice(v_si); }
};

constexpr double kNu = 1e-6, kRhoFluid = 1000, kDx = 1e-6;

// The DEM box spans the fluid domain, periodic where the fluid is; `walls` (SI, the same origin)
// are the particles' walls where the fluid has wall faces.
inline CoupledScene coupled_scene(const lbm::FluidConfig& fluid_config, dem::DemConfig dem_config,
                                  int substeps = 1,
                                  std::unique_ptr<geometry::Geometry> walls = nullptr) {
  CoupledScene s;
  s.walls = std::move(walls);
  s.units = Units::from_tau(kDx, kNu, fluid_config.collision.tau, kRhoFluid);
  s.fluid = std::make_unique<lbm::Fluid>(fluid_config);
  dem_config.dt = s.units.dt() / substeps;
  for (int a = 0; a < 3; ++a) {
    dem_config.box.lo[a] = 0;
    dem_config.box.hi[a] = fluid_config.cells[a] * kDx;
    dem_config.box.periodic[a] = fluid_config.faces[2 * a] == lbm::FaceKind::periodic;
  }
  s.dem = std::make_unique<dem::DemSystem>(dem_config, s.walls.get());
  return s;
}

// The lubrication correction of a resolved scene (the cutoff calibrated in cells, the roughness
// floor at 1e-3 of the particle radius), in the scene's SI units.
inline dem::PairResistance scene_lubrication(double radius_m) {
  return coupling::pair_resistance(
      coupling::lubrication_params(true, kRhoFluid * kNu, kDx, radius_m));
}

// Call after the particles are added and the fluid initialised.
inline void couple(CoupledScene& s, int substeps = 1,
                   const coupling::IbmParams& ibm = coupling::IbmParams{}) {
  coupling::ResolvedCouplingConfig c;
  c.ibm = ibm;
  c.dem_substeps = substeps;
  s.coupling = std::make_unique<coupling::ResolvedCoupling>(*s.fluid, *s.dem, s.units, c);
}

}  // namespace cloglb::testing
