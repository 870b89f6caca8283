#include "app/check_report.hpp"

#include <omp.h>

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "core/format.hpp"
#include "coupling/calibrated_roughness.hpp"
#include "coupling/unresolved_coupling.hpp"
#include "dem/dlvo.hpp"
#include "parallel/decomposition.hpp"
#include "sim/cost_model.hpp"
#include "sim/memory_report.hpp"

namespace cloglb::app {
namespace {

// one mode's lubrication switch in words, in nm
std::string mode_switch(const coupling::ModeSwitch& m) {
  if (m.departure > 0)
    return "smooth (the law less the law at h + h_c (1 - h/h_d)^2, h_c = " + num(m.cutoff * 1e9) +
           " nm, h_d = " + num(m.departure * 1e9) + " nm)";
  return "sharp at " + num(m.cutoff * 1e9) + " nm";
}

}  // namespace

void print_report(std::ostream& os, const io::Case& c, const sim::Setup& s,
                  const sim::Findings& findings) {
  auto row = [&](const std::string& k, const std::string& v) {
    os << "  " << std::left << std::setw(20) << k << v << "\n";
  };
  os << "case " << c.name << " (" << c.file << ")\n";
  const auto& n = c.domain.cells;
  row("grid", std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) +
                  " = " + num(double(n[0]) * n[1] * n[2], 6) + " cells");
  row("dx", num(c.domain.dx) + " m");
  if (c.fluid_enabled)
    row("collision", lbm::to_string(c.lbm.collision.model) +
                         (c.lbm.collision.model == lbm::CollisionModel::bgk
                              ? ""
                              : ", magic " + num(c.lbm.collision.magic)) +
                         (c.lbm.precision == lbm::Precision::float64 ? ", double" : ", single"));
  if (c.fluid_enabled) {
    row("tau", num(s.tau, 6));
    row("nu", num(c.fluid.kinematic_viscosity) + " m^2/s");
  } else {
    row("fluid", "off (DEM only)");
  }
  if (s.flow) {
    const sim::FlowNumbers& d = *s.flow;
    row("nu (lattice)", num(d.nu_lattice));
    row("dt", num(s.units.dt()) + " s");
    row("velocity", num(d.char_velocity_m_s) + " m/s (" +
                        (d.velocity_source.empty() ? "none" : d.velocity_source) + ")");
    row("lattice velocity", num(d.u_lattice) + " dx/dt");
    row("lattice Mach", num(d.mach));
    row("Reynolds", num(d.reynolds) + " (length " + num(d.char_length_m) + " m)");
    if (d.density_variation > 0)
      row("density variation", num(100 * d.density_variation) + " % (estimated)");
    row("steps", std::to_string(s.steps) + " (" + num(s.steps * s.units.dt()) + " s simulated)");
  }
  if (s.particles) {
    const sim::ParticleNumbers& d = *s.particles;
    row("particles", std::to_string(d.particles) + " of radius " + num(c.particles->radius) + " m");
    row("dem dt", num(d.dt) + " s = " + num(d.dt_over_rayleigh) + " Rayleigh time (" +
                      num(d.rayleigh_time) + " s)");
    if (d.hertz_time > 0)
      row("Hertz time", num(d.hertz_time) + " s at " + num(d.impact_speed) +
                            " m/s (dt = " + num(d.dt_over_hertz) + " of it)");
    if (d.substeps > 0) row("DEM substeps", num(double(d.substeps)) + " per fluid step");
    if (d.dlvo_onset_pp > 0) {
      const io::ParticleSpec& p = *c.particles;
      row("DLVO", std::string("van der Waals ") + name_of(dem::kVanDerWaalsNames, p.vdw) +
                      (p.vdw == dem::VanDerWaals::retarded ? "" : " (unretarded)") +
                      ", double layer " + name_of(dem::kDoubleLayerNames, p.edl));
      const auto band = [](double on) {
        return num(on * 1e9) + " -> " + num(2 * on * 1e9) + " nm";
      };
      row("DLVO range",
          "switched off smoothly over " + band(d.dlvo_onset_pw) + " (sphere-wall), " +
              band(d.dlvo_onset_pp) + " (sphere-sphere)" +
              (d.dlvo_force_floor > 0 ? ", from where |F| < " + num(d.dlvo_force_floor) + " N, " +
                                            num(100 * dem::kDlvoDragShare) +
                                            "% of the Stokes drag at the deposit speed"
                                      : std::string(", from dem.dlvo.range")));
    }
    if (c.coupling && c.coupling->resolved)
      row("forcing", c.coupling->forcing_iterations > 0
                         ? num(c.coupling->forcing_iterations) +
                               " fixed multi-direct sweeps (the slip they leave grows with tau; "
                               "retraction and lubrication cutoff calibrated at tau = 1)"
                         : "solved to a marker slip of " + num(c.coupling->forcing_tolerance) +
                               " of the unforced one, tangential Navier slip length " +
                               num(coupling::kMarkerSlipLengthCells) +
                               " cells (conjugate gradients, warm-started)");
    if (s.lubrication.enabled)
      row("lubrication",
          "below " + num(s.lubrication.range() * 1e9) + " nm; normal " +
              mode_switch(s.lubrication.normal) + ", tangential " +
              mode_switch(s.lubrication.tangential) + ", least gap " +
              num(s.lubrication.min_gap * 1e9) + " nm (" +
              (c.coupling->roughness_over_radius >= 0 ? std::string("coupling.roughness")
               : c.particles->dlvo
                   ? std::string("the DLVO contact gap")
                   : "calibrated roughness " + num(coupling::kRoughnessOverRadius) + " radius") +
              ")");
    if (d.cells_per_diameter > 0) {
      row("resolution", num(d.cells_per_diameter) + " cells per particle diameter");
      if (c.coupling && c.fluid_enabled) {
        // the reference study reports only its element count, 50,000-100,000: the cell size that
        // count implies over this case's bounding volume
        double volume = 1;
        for (int a = 0; a < 3; ++a) volume *= c.domain.cells[a] * c.domain.dx;
        row("study's mesh", "50,000-100,000 elements over this domain (" + num(volume * 1e18) +
                                " um^3) would be cells of " + num(std::cbrt(volume / 1e5) * 1e6) +
                                " to " + num(std::cbrt(volume / 5e4) * 1e6) + " um (" +
                                num(2 * c.particles->radius / std::cbrt(volume / 5e4)) + " to " +
                                num(2 * c.particles->radius / std::cbrt(volume / 1e5)) +
                                " cells per diameter)");
      }
      if (d.stokes_settling > 0)
        row("settling speed", num(d.stokes_settling) + " m/s (Stokes' law, upper estimate)");
    }
  }
  if (c.fluid_enabled) {
    const double most = s.particles ? s.particles->most_particles : 0;
    const double mean = s.particles ? s.particles->mean_particles : 0;
    if (s.particles && s.particles->feed_rate > 0)
      row("particles fed",
          num(s.particles->feed_rate) + " per s; in the domain " + num(mean) +
              " on average over the run (each about one transit, " +
              num(s.particles->transit_time) + " s, without deposits), at most " + num(most));
    row("memory", num(s.memory_bytes / 1e6) + " MB (estimated, for at most " + num(most) +
                      " particles)");
    sim::print_memory(
        os, sim::case_memory(c, sim::estimated_fluid_memory(c), c.domain.dx, omp_get_max_threads()),
        sim::padded_cells(c), most);
    // the cost of a step grows with the particles in the domain: their mean over the run
    sim::print_ladder(os, sim::ladder_costs(c, s), mean);
  }
  for (const auto& f : findings.list) {
    const char* tag = f.severity == sim::Severity::error
                          ? "error"
                          : (f.severity == sim::Severity::warning ? "warning" : "info");
    os << "  [" << tag << "] " << f.message << "\n";
  }
}

void print_decomposition(std::ostream& os, const io::Case& c, int ranks) {
  auto row = [&](const std::string& k, const std::string& v) {
    os << "  " << std::left << std::setw(20) << k << v << "\n";
  };
  os << "distributed on " << ranks << " ranks (mpirun -np " << ranks << ")\n";
  if (!c.fluid_enabled) {
    row("blocks", "none: a case without a fluid is not split (every rank would run the whole DEM)");
    return;
  }
  const auto& n = c.domain.cells;
  std::array<int, 3> blocks = c.domain.blocks;
  std::string how = "(domain.blocks)";
  try {
    if (blocks[0] > 0)
      parallel::check_blocks(blocks, ranks, n);
    else
      blocks = parallel::choose_blocks(ranks, n), how = "(chosen: the fewest cut cells)";
  } catch (const std::invalid_argument& e) {
    row("blocks", std::string("none: ") + e.what());
    return;
  }
  row("blocks", parallel::to_string(blocks) + " " + how);
  std::array<int, 3> side{};  // the largest block
  for (int a = 0; a < 3; ++a) side[a] = (n[a] + blocks[a] - 1) / blocks[a];
  const double padded = double(side[0] + 2) * (side[1] + 2) * (side[2] + 2);
  row("largest block", parallel::to_string(side) + " = " +
                           num(double(side[0]) * side[1] * side[2], 6) + " cells, " +
                           num(padded * sim::estimated_fluid_memory(c).per_cell / 1e6) +
                           " MB of fluid (estimated)");
  // one exchange per step on average (the AA sweep exchanges twice every odd step; the pull once
  // a step), 5 populations per padded face cell to each neighbour across a cut
  const double real = c.lbm.precision == lbm::Precision::float64 ? 8.0 : 4.0;
  double bytes = 0;
  for (int a = 0; a < 3; ++a)
    if (blocks[a] > 1)
      bytes += 2 * 5 * real * double(side[(a + 1) % 3] + 2) * double(side[(a + 2) % 3] + 2);
  row("halo per step", num(bytes / 1e6) + " MB sent by the largest block (" +
                           num(bytes / (padded * 2 * 19 * real) * 100) +
                           " % of its sweep's population traffic)");
  if (c.particles && c.coupling && !c.coupling->resolved)
    row("particles",
        "on every rank (each moves all of them and runs the unresolved coupling over "
        "the domain's cells, " +
            num(double(c.domain.cells[0] + 2) * (c.domain.cells[1] + 2) * (c.domain.cells[2] + 2) *
                coupling::UnresolvedCoupling::memory_use({}, 2.0).per_cell / 1e6) +
            " MB on every rank); the fluid's state at their cells comes from the "
            "blocks holding them, so any rank count gives the one-rank run's bits");
  else if (c.particles)
    row("particles", "on every rank (each moves all of them); each rank forces the markers in its "
                     "block, and the sums over a sphere are exact, so any rank count gives the "
                     "one-rank run's bits");
}

}  // namespace cloglb::app
