#pragma once
// A case: one scene in SI units, as read from cases/<name>.toml (docs/design.md section 1).
// The reader checks meaning (types, units, ranges, consistency); numerical safety of the derived
// lattice parameters (tau, Mach) is judged by app/case_checks.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/devices.hpp"
#include "io/case_coupling.hpp"
#include "io/case_fouling.hpp"
#include "io/case_particles.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::io {

struct Case {
  std::string file;
  std::vector<std::string> overrides;  // --set assignments applied on top of the file
  std::string name;
  std::string description;

  struct Fluid {
    double density = 0;                                 // kg/m^3
    double kinematic_viscosity = 0;                     // m^2/s
    std::array<double, 3> body_force_density{0, 0, 0};  // N/m^3
    double reference_velocity = 0;  // m/s; 0: estimated from the boundary conditions
  } fluid;

  // Particles and their DEM physics; absent for a fluid-only case.
  std::optional<ParticleSpec> particles;
  // False for a pure-DEM case (no [fluid] section): the grid then only sets the box.
  bool fluid_enabled = true;
  // How particles and fluid are coupled; present exactly when both are.
  std::optional<CouplingSpec> coupling;
  // A continuous particle feed through the inlet (coupled cases with a velocity inlet).
  std::optional<FeedSpec> feed;
  // Deposits and events of a coupled case (absent otherwise).
  std::optional<AnalysisSpec> analysis;

  // A pillar device (geometry/devices.hpp); when present it sets the grid and the boundaries.
  std::optional<geometry::DeviceParams> device;

  struct Domain {
    std::array<int, 3> cells{};
    double dx = 0;  // m
    lbm::Faces faces{};
    // The blocks along x, y, z of a distributed run, one per rank (their product must be the
    // rank count); 0 0 0: chosen to cut the fewest cells (parallel::choose_blocks).
    std::array<int, 3> blocks{0, 0, 0};
  } domain;

  struct Inlet {
    double mean_velocity = 0;  // m/s, along the inward normal
    lbm::InletProfile profile = lbm::InletProfile::parabolic;
  } inlet;

  struct Outlet {
    double pressure = 0;  // Pa, relative to the reference pressure
  } outlet;

  struct Lbm {
    lbm::CollisionParams collision;  // tau filled in from tau or dt
    bool tau_given = false;          // else dt was given
    double dt = 0;                   // s, when given
    lbm::Precision precision = lbm::Precision::float64;
    lbm::SweepKernel streaming = lbm::SweepKernel::vector;  // two_arrays or aa
  } lbm;

  struct Initial {
    std::array<double, 3> velocity{0, 0, 0};  // m/s
  } initial;

  struct Run {
    // the most steps a run may take, given as run.steps or derived from run.end_time
    static constexpr std::int64_t kMaxSteps = std::int64_t(1) << 50;
    double end_time = 0;     // s (0 when steps is given)
    std::int64_t steps = 0;  // fluid steps (0 when end_time is given)
    std::int64_t diagnostics_every = 100;
    double progress_every_s = 2.0;  // wall-clock seconds between progress lines
    double max_mach = 0.5;          // a lattice speed above max_mach * c_s stops the run
  } run;

  struct Output {
    std::string directory = "out";
    double vtk_interval = 0;  // s of simulated time between VTK snapshots; 0: no VTK
    bool vtk_velocity = true, vtk_pressure = true, vtk_flags = true;
    double checkpoint_interval = 0;  // s between checkpoints (and one at the end); 0: none
    bool hdf5 = true, csv = true;    // data files: run.h5; diagnostics.csv and events.csv
    double flush_every_s = 60;       // s of wall time between rewrites of the data files
  } output;
};

// The largest case file read (a case is a short TOML text; larger input is refused unread).
inline constexpr std::size_t kMaxCaseFileBytes = std::size_t(16) << 20;

// Reads and validates a case file; `overrides` are `--set key=value` assignments applied first.
// Throws CaseError (or IoError when the file cannot be read).
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});
Case parse_case(const std::string& text, const std::string& file_label,
                const std::vector<std::string>& overrides = {});

// Where a key's value came from, for messages: "--set key=value" or the case file.
std::string origin(const Case& c, const std::string& key);

}  // namespace cloglb::io
