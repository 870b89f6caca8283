#pragma once
// The particle side of a case: [particles] (material, zeta potential, initial positions),
// [walls] (wall material and zeta potential) and [dem] (time step, contact sub-models, DLVO,
// gravity). Defaults are the reference study's Table 1.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"

namespace cloglb::io {

class CaseReader;

struct ParticleSpec {
  double radius = 2.5e-6;         // m: 5 um diameter (docs/design.md section 6)
  dem::Material material;         // particle material (Table 1)
  dem::Material wall_material;    // [walls]
  double zeta_particle = -37e-3;  // V (polystyrene, Table 1)
  double zeta_wall = -23e-3;      // V (PDMS)
  std::vector<Eigen::Vector3d> positions, velocities;  // initial state, m and m/s

  double dt = 1e-8;             // DEM time step (s), Table 1
  bool allow_large_dt = false;  // accept dt above 0.3 of the Rayleigh time
  bool tangential = true;
  dem::RollingModel rolling = dem::RollingModel::cdt;
  bool dlvo = true;
  double hamaker = 1.4e-20, ionic_strength = 100, temperature = 298.15,
         eps_r = 78.5;                             // J, mol/m^3, K
  double cutoff_gap = 0.4e-9;  // m
  double dlvo_range = 0;  // m: DLVO switched off over [range/2, range]; 0: from the drag (sim/setup)
  dem::VanDerWaals vdw = dem::VanDerWaals::hamaker;
  dem::DoubleLayer edl = dem::DoubleLayer::linear_superposition;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
};

// Reads [particles], [walls] and [dem]; `case_dir` resolves particles.file.
ParticleSpec read_particles(CaseReader& r, const std::string& case_dir);

// The DEM configuration a spec describes (DLVO constants derived from zeta, ionic strength, T).
dem::DemConfig dem_config(const ParticleSpec& s);

}  // namespace cloglb::io
