#include "app/case_checks.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/cost_model.hpp"
#include "app/memory_report.hpp"

namespace cloglb::app {

namespace {

std::string num(double v, int precision = 4) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

double padded_cells(const io::Case& c) {
  return double(c.domain.cells[0] + 2) * (c.domain.cells[1] + 2) * (c.domain.cells[2] + 2);
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}

}  // namespace

bool CaseReport::has_error() const {
  return std::any_of(findings.begin(), findings.end(),
                     [](const Finding& f) { return f.severity == Severity::error; });
}

std::string CaseReport::first_error() const {
  for (const auto& f : findings)
    if (f.severity == Severity::error) return f.message;
  return "";
}

namespace {

void assess_fluid(const io::Case& c, CaseReport& r) {
  auto add = [&](Severity s, std::string m) { r.findings.push_back({s, std::move(m)}); };
  const double nu = c.fluid.kinematic_viscosity, dx = c.domain.dx;
  r.tau = c.lbm.tau_given ? c.lbm.collision.tau : Units::tau_for(dx, c.lbm.dt, nu);
  const std::string tau_key = c.lbm.tau_given ? "lbm.tau" : "lbm.dt";
  if (!(r.tau > 0.5)) {
    add(Severity::error, io::origin(c, tau_key) + ": " + tau_key + ": tau = " + num(r.tau, 6) +
                             " <= 0.5 gives a zero or negative lattice viscosity; valid: tau > 0.5 "
                             "(0.55 .. 2 is the accurate range)" +
                             (c.lbm.tau_given ? "" : "; increase dt or dx"));
    return;
  }
  if (r.tau < 0.51)
    add(Severity::warning,
        tau_key + ": tau = " + num(r.tau, 6) + " is within 0.01 of the stability limit 0.5");
  if (c.lbm.collision.model == lbm::CollisionModel::bgk && r.tau > 1.5)
    add(Severity::warning,
        tau_key + ": BGK at tau = " + num(r.tau) +
            " moves halfway bounce-back walls by O((tau-1/2)^2); use collision = \"trt\"");
  if (r.tau > 10)
    add(Severity::warning,
        tau_key + ": tau = " + num(r.tau) + " > 10: transients are poorly resolved in time");

  const Units u = c.lbm.tau_given ? Units::from_tau(dx, nu, r.tau, c.fluid.density)
                                  : Units(dx, c.lbm.dt, c.fluid.density);
  Derived d{u, r.tau, (r.tau - 0.5) / 3.0, 0, 0, "", 0, 0, 0, 0, 0, 0};

  // characteristic length: the narrowest wall-bounded width, else the smallest side
  double walled = 0, smallest = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double len = c.domain.cells[a] * dx;
    smallest = std::min(smallest, len);
    if (lbm::walled_axis(c.domain.faces, a)) walled = walled > 0 ? std::min(walled, len) : len;
  }
  d.char_length_m = walled > 0 ? walled : smallest;

  // characteristic velocity
  double U = 0;
  auto consider = [&](double v, const std::string& source) {
    if (v > U) U = v, d.velocity_source = source;
  };
  const auto& u0 = c.initial.velocity;
  consider(std::sqrt(u0[0] * u0[0] + u0[1] * u0[1] + u0[2] * u0[2]), "initial.velocity");
  const int inlet = lbm::find_face(c.domain.faces, lbm::FaceKind::velocity_inlet);
  if (inlet >= 0) {
    double peak = 1.0;
    if (c.inlet.profile == lbm::InletProfile::parabolic)
      for (int a = 0; a < 3; ++a)
        if (lbm::walled_axis(c.domain.faces, a)) peak *= 1.5;
    consider(std::abs(c.inlet.mean_velocity) * peak, "inlet.mean_velocity (peak of the profile)");
  }
  const auto& G = c.fluid.body_force_density;
  const double g = std::sqrt(G[0] * G[0] + G[1] * G[1] + G[2] * G[2]);
  if (g > 0) {
    if (walled > 0)
      consider(g * walled * walled / (8.0 * c.fluid.density * nu), "body force (Poiseuille peak)");
    else
      add(Severity::warning,
          "fluid.body_force_density: no walls bound the flow, so its speed cannot be "
          "estimated; set fluid.reference_velocity for the Mach check");
  }
  if (c.fluid.reference_velocity > 0)
    U = c.fluid.reference_velocity, d.velocity_source = "fluid.reference_velocity";
  d.char_velocity_m_s = U;
  d.u_lattice = u.velocity_to_lattice(U);
  d.mach = d.u_lattice * std::sqrt(3.0);
  d.reynolds = U * d.char_length_m / nu;
  if (U == 0) add(Severity::info, "no flow is driven (no inlet, body force or initial velocity)");
  const std::string mach = "lattice Mach " + num(d.mach) + " (u = " + num(d.u_lattice) +
                           " dx/dt from " + d.velocity_source + ")";
  if (d.mach > 0.3)
    add(Severity::error,
        mach +
            " > 0.3: compressibility errors dominate; valid: Mach <= 0.3 (<= 0.1 for "
            "accuracy) — lower lbm.dt or tau, or refine dx");
  else if (d.mach > 0.1)
    add(Severity::warning,
        mach + " > 0.1: compressibility error ~ Mach^2; lower dt/tau for accuracy");

  // Weak compressibility: the pressure drop along an inlet-outlet channel becomes a density
  // variation 3 dp (lattice units); estimated from plane Poiseuille flow, dp = 12 mu U L / H^2.
  if (inlet >= 0 && walled > 0) {
    const double length = c.domain.cells[inlet / 2] * dx;
    const double dp =
        12.0 * c.fluid.density * nu * std::abs(c.inlet.mean_velocity) * length / (walled * walled);
    d.density_variation = 3.0 * u.pressure_to_lattice(dp);
    if (d.density_variation > 0.01)
      add(Severity::warning,
          "the estimated pressure drop " + num(dp) + " Pa makes the lattice density vary by " +
              num(100 * d.density_variation) +
              "% along the flow (weak compressibility); lower lbm.dt (or tau) to reduce it");
  }

  d.steps = c.run.steps > 0 ? c.run.steps : std::int64_t(std::ceil(c.run.end_time / u.dt() - 1e-9));
  r.derived = d;
}

// Memory of the parts the case switches on, for its cells and the particles it expects.
void assess_memory(const io::Case& c, CaseReport& r) {
  auto add = [&](Severity s, std::string m) { r.findings.push_back({s, std::move(m)}); };
  Derived& d = *r.derived;
  const double particles = r.dem ? r.dem->expected_particles : 0;
  d.memory_bytes =
      total_bytes(case_memory(c, estimated_fluid_memory(c), c.domain.dx, omp_get_max_threads()),
                  padded_cells(c), particles);
  const double ram = physical_memory_bytes();
  if (ram > 0 && d.memory_bytes > 0.9 * ram)
    add(Severity::error, "memory " + num(d.memory_bytes / 1e9) +
                             " GB exceeds 90% of this machine's " + num(ram / 1e9) +
                             " GB; reduce domain.cells or use lbm.precision = \"single\"");
  else if (ram > 0 && d.memory_bytes > 0.5 * ram)
    add(Severity::warning,
        "memory " + num(d.memory_bytes / 1e9) + " GB is over half of this machine's RAM");
}

}  // namespace

std::int64_t dem_substeps(double dt_fluid, double dt_dem) {
  // a relative slack of 1e-9 so that an exact divisor is not rounded up by round-off
  return std::max<std::int64_t>(1, std::int64_t(std::ceil(dt_fluid / dt_dem * (1 - 1e-9))));
}

CaseReport assess(const io::Case& c) {
  CaseReport r;
  if (c.fluid_enabled) {
    assess_fluid(c, r);
  } else {  // pure DEM: the DEM step is the time step; the grid only sets the box
    const auto& p = *c.particles;
    Derived d{Units(c.domain.dx, p.dt, p.material.density), 0, 0, 0, 0, "", 0, 0, 0, 0, 0, 0};
    d.steps = c.run.steps > 0 ? c.run.steps : std::int64_t(std::ceil(c.run.end_time / p.dt - 1e-9));
    r.derived = d;
  }
  if (c.particles && r.derived) assess_particles(c, r);
  if (r.derived && c.fluid_enabled) assess_memory(c, r);
  return r;
}

void print_report(std::ostream& os, const io::Case& c, const CaseReport& r) {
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
    row("tau", num(r.tau, 6));
    row("nu", num(c.fluid.kinematic_viscosity) + " m^2/s");
  } else {
    row("fluid", "off (DEM only)");
  }
  if (r.derived && c.fluid_enabled) {
    const Derived& d = *r.derived;
    row("nu (lattice)", num(d.nu_lattice));
    row("dt", num(d.units.dt()) + " s");
    row("velocity", num(d.char_velocity_m_s) + " m/s (" +
                        (d.velocity_source.empty() ? "none" : d.velocity_source) + ")");
    row("lattice velocity", num(d.u_lattice) + " dx/dt");
    row("lattice Mach", num(d.mach));
    row("Reynolds", num(d.reynolds) + " (length " + num(d.char_length_m) + " m)");
    if (d.density_variation > 0)
      row("density variation", num(100 * d.density_variation) + " % (estimated)");
    row("steps", std::to_string(d.steps) + " (" + num(d.steps * d.units.dt()) + " s simulated)");
  }
  if (r.dem) {
    const DemDerived& d = *r.dem;
    row("particles", std::to_string(d.particles) + " of radius " + num(c.particles->radius) + " m");
    row("dem dt", num(d.dt) + " s = " + num(d.dt_over_rayleigh) + " Rayleigh time (" +
                      num(d.rayleigh_time) + " s)");
    if (d.hertz_time > 0)
      row("Hertz time", num(d.hertz_time) + " s at " + num(d.impact_speed) +
                            " m/s (dt = " + num(d.dt_over_hertz) + " of it)");
    if (d.substeps > 0) row("DEM substeps", num(d.substeps) + " per fluid step");
    if (d.cells_per_diameter > 0) {
      row("resolution", num(d.cells_per_diameter) + " cells per particle diameter");
      if (d.stokes_settling > 0)
        row("settling speed", num(d.stokes_settling) + " m/s (Stokes' law, upper estimate)");
    }
  }
  if (r.derived && c.fluid_enabled) {
    const double particles = r.dem ? r.dem->expected_particles : 0;
    row("memory", num(r.derived->memory_bytes / 1e6) + " MB (estimated, for " + num(particles) +
                      " particles)");
    print_memory(os, case_memory(c, estimated_fluid_memory(c), c.domain.dx, omp_get_max_threads()),
                 padded_cells(c), particles);
    print_ladder(os, ladder_costs(c, r), particles);
  }
  for (const auto& f : r.findings) {
    const char* tag = f.severity == Severity::error
                          ? "error"
                          : (f.severity == Severity::warning ? "warning" : "info");
    os << "  [" << tag << "] " << f.message << "\n";
  }
}

}  // namespace cloglb::app
