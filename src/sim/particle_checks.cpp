// The particle part of `cloglb check`: DEM time-step limits, resolution, feed and the initial
// configuration.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "dem/neighbours.hpp"
#include "sim/checks.hpp"
#include "sim/scene.hpp"

namespace cloglb::sim {

namespace {
// The shortest dem.dlvo.range accepted: the switch then starts at 10 nm, twice the outermost
// secondary minimum of the study's pairs (4.4 nm sphere-sphere, docs/formulas.md).
constexpr double kShortestDlvoRange = 20e-9;

std::string vec(const Eigen::Vector3d& x) {
  std::ostringstream s;  // a stream, not "(" + ...: GCC 12 warns falsely on that (PR 105329)
  s.precision(4);
  s << '(' << x[0] << ", " << x[1] << ", " << x[2] << ") m";
  return s.str();
}
}  // namespace

void check_particles(const io::Case& c, const Setup& s, Findings& out) {
  auto add = [&](Severity sev, std::string m) { out.add(sev, std::move(m)); };
  const io::ParticleSpec& p = *c.particles;
  const ParticleNumbers& d = *s.particles;
  const dem::Material& m = p.material;
  const double dt = d.dt;
  const std::string dt_msg =
      (dt == p.dt ? "dem.dt = " + num(p.dt) + " s"
                  : "the DEM step " + num(dt) + " s (the fluid step over " + num(d.substeps) +
                        " sub-steps, dem.dt = " + num(p.dt) + " s)") +
      " is " + num(d.dt_over_rayleigh) + " of the Rayleigh time " + num(d.rayleigh_time) + " s";
  if (d.dt_over_rayleigh > 0.3) {
    if (p.allow_large_dt)
      add(Severity::warning, dt_msg + " (above 0.3, allowed by dem.allow_large_dt)");
    else
      add(Severity::error, io::origin(c, "dem.dt") + ": " + dt_msg +
                               "; valid: at most 0.3 of it (0.1 is common practice), or set "
                               "dem.allow_large_dt = true");
  } else if (d.dt_over_rayleigh > 0.1) {
    add(Severity::info, dt_msg + " (0.1-0.3 is the usual range)");
  }
  // the coupling counts its sub-steps in an int, and a million per fluid step is already slow
  if (d.substeps > 1000000)
    add(Severity::error,
        io::origin(c, "dem.dt") + ": dem.dt = " + num(p.dt) + " s splits the fluid step " +
            num(s.units.dt()) + " s into " + num(double(d.substeps)) +
            " DEM sub-steps; valid: at most 10^6 sub-steps (dem.dt >= " + num(s.units.dt() / 1e6) +
            " s)");
  // a given DLVO range switches the force off over its outer half: that must lie outside the
  // wells (barrier near 1 nm, secondary minimum 3-5 nm for the study's colloids), or the switch
  // reshapes them
  if (p.dlvo && p.dlvo_range > 0 && p.dlvo_range < kShortestDlvoRange)
    add(Severity::error, io::origin(c, "dem.dlvo.range") + ": dem.dlvo.range = " +
                             num(p.dlvo_range) + " m would switch DLVO off from " +
                             num(0.5 * p.dlvo_range) +
                             " m, inside its barrier and secondary minimum; valid: at least " +
                             num(kShortestDlvoRange) + " m, or leave it out to derive it");
  if (c.coupling) {
    // resolution of the particles on the grid (validation/ibm_drag: drag error by resolution)
    const double D = d.cells_per_diameter;
    const std::string res = "particles span " + num(D) + " cells per diameter";
    if (!c.coupling->resolved) {
      add(Severity::info, res + ", coupled unresolved (point particles with " +
                              name_of(coupling::kDragLawNames, c.coupling->drag) + " drag)");
      if (D > 1)
        add(Severity::warning,
            "the unresolved coupling treats particles as points, meant for "
            "particles smaller than a cell; these span " +
                num(D) + " cells (method = \"resolved\" resolves them)");
    } else if (D < 4 - 1e-6)
      add(Severity::error, io::origin(c, "domain.dx") + ": domain.dx = " + num(s.units.dx()) +
                               " m and particles.radius = " + num(p.radius) + " m: " + res +
                               "; the resolved coupling needs at least 4 (8 or more is "
                               "accurate to 1%: validation/ibm_drag/report.md)");
    // the drag errors below are measured on simple cubic arrays at c = 0.125 and 0.343 against
    // Zick & Homsy (validation/speed_accuracy/report.md)
    else if (D < 6 - 1e-6)
      add(Severity::warning, res +
                                 ": below 6 the resolved drag is off by up to a third (-33% "
                                 "measured at 4; the markers' retraction is calibrated at "
                                 "6-16 cells per diameter)");
    else if (D < 8 - 1e-6)
      add(Severity::info, res + " (drag within 6% at 6; 8 or more keeps it within 0.2%)");
    if (c.coupling->resolved && !c.coupling->lubrication)
      add(Severity::warning,
          io::origin(c, "coupling.lubrication") +
              ": coupling.lubrication = false: resolved particles that meet are not kept apart "
              "below the grid; the connected fouling demo without it went unstable at 4.4 ms "
              "(validation/speed_accuracy/report.md)");
    const double mach = std::sqrt(3.0) * s.units.velocity_to_lattice(d.stokes_settling);
    if (mach > 0.3)
      add(Severity::warning, "the Stokes settling speed " + num(d.stokes_settling) +
                                 " m/s is lattice Mach " + num(mach) +
                                 " (an upper estimate; keep the real speed below Mach 0.3)");
    const double ratio = m.density / c.fluid.density;
    if (ratio < 0.5)
      add(Severity::warning, "particle/fluid density ratio " + num(ratio) +
                                 ": the coupling is tested stable down to 0.5 "
                                 "(tests/coupling/test_shear_rotation)");
  }
  if (c.feed) {
    const double rate = d.feed_rate, duration = double(s.steps) * s.units.dt();
    add(Severity::info, "the feed brings " + num(rate) + " particles/s at a volume fraction of " +
                            num(c.feed->volume_fraction) + ": about " + num(rate * duration) +
                            " over the run");
    if (c.feed->volume_fraction > 0.2)
      add(Severity::warning,
          "a feed above 20% by volume may not find room next to the inlet "
          "every step; particles that find none wait (none is lost)");
  }
  if (d.dt_over_hertz > 0.1)
    add(Severity::warning, "dem.dt is " + num(d.dt_over_hertz) + " of the Hertz contact time " +
                               num(d.hertz_time) + " s at " + num(d.impact_speed) +
                               " m/s: a collision spans fewer than 10 steps");

  // a particle that moves a good part of its radius in one step passes through a contact or
  // lands deep in it: the speed to expect is the fastest impact, or without a fluid (no drag) the
  // free fall across the box
  const dem::Box box = case_box(c);
  const double fall =
      c.fluid_enabled ? 0.0 : std::sqrt(2 * p.gravity.norm() * (box.hi - box.lo).maxCoeff());
  const double travel = std::max(d.impact_speed, fall) * dt;
  if (travel > 0.1 * p.radius)
    add(Severity::error, io::origin(c, "dem.dt") + ": a particle at " +
                             num(std::max(d.impact_speed, fall)) + " m/s (" +
                             (fall > d.impact_speed ? "free fall across the box"
                                                    : "the fastest initial or flow speed") +
                             ") moves " + num(travel) + " m per DEM step, " +
                             num(travel / p.radius) +
                             " of its radius; valid: at most 0.1 of it (dem.dt <= " +
                             num(0.1 * p.radius / std::max(d.impact_speed, fall)) + " s)");

  const double smallest_side = (box.hi - box.lo).minCoeff();
  if (2 * p.radius >= smallest_side)
    add(Severity::error, io::origin(c, "particles.radius") + ": particles of diameter " +
                             num(2 * p.radius) + " m do not fit the domain, whose smallest side is " +
                             num(smallest_side) + " m; valid: a diameter below it");

  // the initial configuration
  for (std::size_t i = 0; i < p.positions.size(); ++i)
    for (int a = 0; a < 3; ++a)
      if (p.positions[i][a] < box.lo[a] || p.positions[i][a] > box.hi[a]) {
        add(Severity::error, "particle " + std::to_string(i) + " at " + vec(p.positions[i]) +
                                 " is outside the domain [0, " + num(box.hi[0]) + "] x [0, " +
                                 num(box.hi[1]) + "] x [0, " + num(box.hi[2]) + "] m");
        break;
      }
  dem::Particles probe;
  for (const auto& x : p.positions) probe.add(x, Eigen::Vector3d::Zero(), p.radius, m.density);
  const auto overlaps = dem::NeighbourList::pairs_within(probe, box, 0.0);
  for (std::size_t k = 0; k < std::min<std::size_t>(overlaps.size(), 5); ++k) {
    const auto [i, j] = overlaps[k];
    const double overlap = 2 * p.radius - box.separation(probe.x(i), probe.x(j)).norm();
    add(Severity::error, "particles " + std::to_string(i) + " and " + std::to_string(j) +
                             " overlap by " + num(overlap) +
                             " m at the start; valid: centres at least 2 r = " + num(2 * p.radius) +
                             " m apart");
  }
  if (overlaps.size() > 5)
    add(Severity::error, std::to_string(overlaps.size()) + " overlapping pairs in all");
  const geometry::Geometry walls = case_walls(c);
  int reported = 0;
  for (std::size_t i = 0; i < p.positions.size() && reported < 5; ++i) {
    const auto s = walls.nearest(p.positions[i]);
    if (s.distance < p.radius) {
      ++reported;
      add(Severity::error,
          "particle " + std::to_string(i) + " at " + vec(p.positions[i]) +
              (s.distance < 0 ? " is inside a wall or pillar"
                              : " overlaps a wall by " + num(p.radius - s.distance) + " m") +
              " (nearest surface point " + vec(s.closest) +
              "); valid: at least r = " + num(p.radius) + " m from every wall");
    }
  }
}

}  // namespace cloglb::sim
