#include "io/case.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/case_reader.hpp"

namespace cloglb::io {

namespace {

// The key of face f in [boundaries].
std::string face_key(int f) { return name_of(lbm::kFaceNames, lbm::Face(f)); }

void read_fluid(CaseReader& r, Case& c) {
  r.require_section("fluid", "density and kinematic_viscosity or dynamic_viscosity");
  // gases to liquid metals; viscosities from gases to pastes (a slip of units is refused)
  const Range density{1e-2, 2.5e4, false, false}, nu{1e-9, 1, false, false}, mu{1e-7, 1e4, false, false};
  c.fluid.density = r.quantity("fluid.density", dim::density, density);
  const bool kin = r.has("fluid.kinematic_viscosity"), dyn = r.has("fluid.dynamic_viscosity");
  if (kin && dyn)
    r.fail("fluid.dynamic_viscosity", "both kinematic_viscosity and dynamic_viscosity are given",
           "exactly one of them");
  if (dyn) {
    c.fluid.kinematic_viscosity =
        r.quantity("fluid.dynamic_viscosity", dim::dynamic_viscosity, mu) /
        c.fluid.density;
    r.quantity("fluid.kinematic_viscosity", dim::kinematic_viscosity, nu, 0.0);
  } else {
    r.quantity("fluid.dynamic_viscosity", dim::dynamic_viscosity, mu, 0.0);
    c.fluid.kinematic_viscosity =
        r.quantity("fluid.kinematic_viscosity", dim::kinematic_viscosity, nu);
  }
  c.fluid.body_force_density = r.quantity3("fluid.body_force_density", dim::force_density,
                                           Range::any(), std::array<double, 3>{0, 0, 0});
  c.fluid.reference_velocity =
      r.quantity("fluid.reference_velocity", dim::velocity, Range::non_negative(), 0.0);
}

// A device length as a whole number of cells: the pillar faces must fall on cell faces so that
// halfway bounce-back puts the walls where the device has them.
int cells_of(CaseReader& r, const std::string& key, double length, double dx) {
  const double n = length / dx;
  const double rounded = std::round(n);
  if (std::abs(n - rounded) > 1e-6 * std::max(1.0, n) || (rounded < 1 && length > 0)) {
    std::ostringstream valid;
    valid << "a whole number of cells of domain.dx = " << dx << " m, e.g. "
          << std::max(1.0, std::floor(n)) * dx << " m or " << (std::floor(n) + 1) * dx << " m";
    r.fail(key, "length " + std::to_string(length) + " m is " + std::to_string(n) + " cells",
           valid.str());
  }
  return int(rounded);
}

void read_device(CaseReader& r, Case& c) {
  geometry::DeviceParams p;
  p.kind = r.choice("device.kind", geometry::kDeviceKindNames);
  // a microfluidic device: every length below 10 cm
  const Range device_length{0, 0.1, true, false};
  p.pore_width = r.quantity("device.pore_width", dim::length, device_length, p.pore_width);
  p.pillar_side = r.quantity("device.pillar_side", dim::length, device_length, p.pillar_side);
  p.channels = int(r.integer("device.channels", 1, 1000, p.channels));
  p.rows = int(r.integer("device.rows", 1, 1000, p.rows));
  p.depth = r.quantity("device.depth", dim::length, device_length, p.depth);
  p.depth_walls = r.boolean("device.depth_walls", p.depth_walls);
  p.inlet_length =
      r.quantity("device.inlet_length", dim::length, device_length, p.inlet_length);
  p.outlet_length =
      r.quantity("device.outlet_length", dim::length, device_length, p.outlet_length);
  const double dx = c.domain.dx;
  cells_of(r, "device.pore_width", p.pore_width, dx);
  cells_of(r, "device.pillar_side", p.pillar_side, dx);
  cells_of(r, "device.inlet_length", p.inlet_length, dx);
  cells_of(r, "device.outlet_length", p.outlet_length, dx);
  const geometry::Device d = geometry::build_device(p);
  c.domain.cells = {int(std::lround(d.size.x() / dx)), int(std::lround(d.size.y() / dx)),
                    cells_of(r, "device.depth", p.depth, dx)};
  using lbm::FaceKind;
  const FaceKind z = p.depth_walls ? FaceKind::wall : FaceKind::periodic;
  c.domain.faces = {
      FaceKind::wall, FaceKind::wall, FaceKind::pressure_outlet, FaceKind::velocity_inlet, z, z};
  c.device = p;
}

void read_domain(CaseReader& r, Case& c) {
  r.require_section("domain", "dx, and cells unless a [device] sets them");
  c.domain.dx = r.quantity("domain.dx", dim::length, {0, 1, true, false});
  if (r.has("domain.blocks")) c.domain.blocks = r.integer3("domain.blocks", 1, 1 << 20);
  if (r.has("device")) {
    if (r.has("domain.cells"))
      r.fail("domain.cells", "the [device] sets the grid from its dimensions",
             "remove domain.cells");
    if (r.has("boundaries"))
      r.fail("boundaries",
             "the [device] sets the boundaries (side walls, inlet at y_max, outlet at y_min)",
             "remove [boundaries]; use device.depth_walls for the z faces");
    read_device(r, c);
    return;
  }
  c.domain.cells = r.integer3("domain.cells", 1, 1 << 20);
  r.require_section("boundaries", "x_min, x_max, y_min, y_max, z_min, z_max");
  for (int f = 0; f < 6; ++f)
    c.domain.faces[f] = r.choice(std::string("boundaries.") + face_key(f), lbm::kFaceKindNames);
  for (int a = 0; a < 3; ++a) {
    const bool lo = c.domain.faces[2 * a] == lbm::FaceKind::periodic;
    const bool hi = c.domain.faces[2 * a + 1] == lbm::FaceKind::periodic;
    if (lo != hi)
      r.fail(std::string("boundaries.") + face_key(2 * a + (lo ? 1 : 0)),
             std::string("face ") + face_key(2 * a + (lo ? 0 : 1)) +
                 " is periodic but its partner is not",
             "both faces of an axis periodic, or neither");
  }
  int inlets = 0, outlets = 0;
  for (auto k : c.domain.faces) {
    inlets += k == lbm::FaceKind::velocity_inlet;
    outlets += k == lbm::FaceKind::pressure_outlet;
  }
  if (inlets > 1) r.fail("boundaries", "more than one velocity_inlet", "at most one inlet face");
  if (outlets > 1) r.fail("boundaries", "more than one pressure_outlet", "at most one outlet face");
}

void read_open_boundaries(CaseReader& r, Case& c) {
  if (lbm::find_face(c.domain.faces, lbm::FaceKind::velocity_inlet) >= 0) {
    r.require_section("inlet", "mean_velocity and profile, for the velocity_inlet face");
    c.inlet.mean_velocity = r.quantity("inlet.mean_velocity", dim::velocity, Range::any());
    c.inlet.profile =
        r.choice("inlet.profile", lbm::kInletProfileNames, {lbm::InletProfile::parabolic});
  } else if (r.has("inlet")) {
    r.fail("inlet", "an [inlet] section but no face is a velocity_inlet",
           "set one face in [boundaries] to \"velocity_inlet\"");
  }
  if (lbm::find_face(c.domain.faces, lbm::FaceKind::pressure_outlet) >= 0) {
    c.outlet.pressure = r.quantity("outlet.pressure", dim::pressure, Range::any(), 0.0);
  } else if (r.has("outlet")) {
    r.fail("outlet", "an [outlet] section but no face is a pressure_outlet",
           "set one face in [boundaries] to \"pressure_outlet\"");
  }
}

void read_lbm(CaseReader& r, Case& c) {
  r.require_section("lbm", "collision and tau or dt");
  auto& col = c.lbm.collision;
  col.model = r.choice("lbm.collision", lbm::kCollisionModelNames, {lbm::CollisionModel::trt});
  const bool tau = r.has("lbm.tau"), dt = r.has("lbm.dt");
  if (tau == dt)
    r.fail(tau ? "lbm.dt" : "lbm.tau",
           tau ? "both tau and dt are given" : "neither tau nor dt is given",
           "exactly one: tau (relaxation time, > 0.5) or dt (fluid time step, s)");
  c.lbm.tau_given = tau;
  col.tau = r.number("lbm.tau", Range::any(), 0.0);
  c.lbm.dt = r.quantity("lbm.dt", dim::time, Range::positive(), 0.0);
  // TRT's magic number Lambda = (tau+ - 1/2)(tau- - 1/2) (Ginzburg, d'Humieres & Kuzmin 2008):
  // the usual choices lie in 1/12..1/4; far above 1 the odd rate tends to zero and halfway
  // bounce-back walls drift off their place by a growing multiple of Lambda, towards 0 the odd
  // rate tends to 2, the edge of stability
  col.magic = r.number("lbm.magic", Range{0.01, 1, false, false}, 3.0 / 16.0);
  const Range rate{0, 2, true, true};
  col.mrt.bulk = r.number("lbm.mrt.bulk_rate", rate, col.mrt.bulk);
  col.mrt.even_ghost = r.number("lbm.mrt.even_ghost_rate", rate, col.mrt.even_ghost);
  col.mrt.q = r.number("lbm.mrt.energy_flux_rate", rate, -1.0);
  col.mrt.m = r.number("lbm.mrt.third_order_rate", rate, -1.0);
  if (col.model != lbm::CollisionModel::mrt && r.has("lbm.mrt"))
    r.fail("lbm.mrt", "MRT rates given but lbm.collision is \"" + lbm::to_string(col.model) + "\"",
           "set lbm.collision = \"mrt\" or remove [lbm.mrt]");
  c.lbm.precision = r.choice("lbm.precision", lbm::kPrecisionNames, {lbm::kDefaultPrecision});
  // in place by default; MRT has the two-array sweep only
  c.lbm.streaming =
      r.choice("lbm.streaming", lbm::kStreamingNames,
               {col.model == lbm::CollisionModel::mrt ? lbm::SweepKernel::vector
                                                      : lbm::SweepKernel::aa});
  if (c.lbm.streaming == lbm::SweepKernel::aa && col.model == lbm::CollisionModel::mrt)
    r.fail("lbm.streaming", "the AA sweep runs the TRT and BGK collisions, not MRT",
           "lbm.streaming = \"two_arrays\" with MRT, or lbm.collision = \"trt\"");
}

void read_run(CaseReader& r, Case& c) {
  r.require_section("run", "end_time or steps");
  const bool t = r.has("run.end_time"), s = r.has("run.steps");
  if (t == s)
    r.fail(t ? "run.steps" : "run.end_time",
           t ? "both end_time and steps are given" : "neither end_time nor steps is given",
           "exactly one: end_time (simulated time, s) or steps (fluid steps)");
  c.run.end_time = r.quantity("run.end_time", dim::time, Range::positive(), 0.0);
  c.run.steps = r.integer("run.steps", 1, Case::Run::kMaxSteps, 0);
  c.run.diagnostics_every = r.integer("run.diagnostics_every", 1, std::int64_t(1) << 40, 100);
  c.run.progress_every_s = r.quantity("run.progress_every", dim::time, Range::positive(), 2.0);
  c.run.max_mach = r.number("run.max_mach", {0, 1.5, true, false}, 0.5);
}

}  // namespace

std::string origin(const Case& c, const std::string& key) {
  for (auto it = c.overrides.rbegin(); it != c.overrides.rend(); ++it)
    if (it->rfind(key + "=", 0) == 0) return "--set " + *it;
  return c.file;
}

Case parse_case(const std::string& text, const std::string& file_label,
                const std::vector<std::string>& overrides) {
  CaseReader r(text, file_label);
  r.apply_overrides(overrides);
  Case c;
  c.file = file_label;
  c.overrides = overrides;
  r.require_section("case", "name and description");
  c.name = r.text("case.name");
  c.description = r.text("case.description", "");
  c.fluid_enabled = r.has("fluid") || !r.has("particles");
  if (c.fluid_enabled) read_fluid(r, c);
  read_domain(r, c);
  if (c.fluid_enabled) {
    read_open_boundaries(r, c);
    read_lbm(r, c);
  } else {
    for (const char* s : {"lbm", "inlet", "outlet", "initial"})
      if (r.has(s))
        r.fail(s, "a fluid section in a case without [fluid]",
               "add [fluid] or remove [" + std::string(s) + "]");
  }
  if (r.has("particles"))
    c.particles = read_particles(r, std::filesystem::path(file_label).parent_path().string());
  if (c.particles && c.fluid_enabled)
    c.coupling = read_coupling(r);
  else if (r.has("coupling"))
    r.fail("coupling", "a [coupling] section without both [fluid] and [particles]",
           "remove [coupling], or add the missing section");
  if (r.has("feed")) {
    if (!c.coupling)
      r.fail("feed", "a [feed] section in a case without both [fluid] and [particles]",
             "remove [feed], or add the missing section");
    if (lbm::find_face(c.domain.faces, lbm::FaceKind::velocity_inlet) < 0)
      r.fail("feed", "a [feed] section but no face is a velocity_inlet",
             "a velocity_inlet face ([boundaries] or a [device]) for the feed to enter through");
    c.feed = read_feed(r);
  }
  if (c.coupling)
    c.analysis = read_analysis(r);
  else if (r.has("analysis"))
    r.fail("analysis", "an [analysis] section in a case without both [fluid] and [particles]",
           "remove [analysis], or add the missing section");
  c.initial.velocity =
      r.quantity3("initial.velocity", dim::velocity, Range::any(), std::array<double, 3>{0, 0, 0});
  read_run(r, c);
  c.output.directory = r.text("output.directory", "out/" + c.name);
  c.output.vtk_interval = r.quantity("output.vtk_interval", dim::time, Range::non_negative(), 0.0);
  const auto fields = r.choice_list("output.vtk_fields", {"velocity", "pressure", "flags"},
                                    std::vector<std::string>{"velocity", "pressure", "flags"});
  auto has = [&](const char* f) {
    return std::find(fields.begin(), fields.end(), f) != fields.end();
  };
  c.output.vtk_velocity = has("velocity");
  c.output.vtk_pressure = has("pressure");
  c.output.vtk_flags = has("flags");
  c.output.checkpoint_interval =
      r.quantity("output.checkpoint_interval", dim::time, Range::non_negative(), 0.0);
  const auto data =
      r.choice_list("output.data_files", {"hdf5", "csv"}, std::vector<std::string>{"hdf5", "csv"});
  c.output.hdf5 = std::find(data.begin(), data.end(), "hdf5") != data.end();
  c.output.csv = std::find(data.begin(), data.end(), "csv") != data.end();
  c.output.flush_every_s = r.quantity("output.flush_every", dim::time, Range::positive(), 60.0);
  r.finish();
  return c;
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the case file for reading");
  // read at most one byte past the limit, so that a device or a huge file cannot exhaust memory
  std::string text(kMaxCaseFileBytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  if (in.bad()) throw IoError(path + ": cannot read the case file");
  text.resize(std::size_t(in.gcount()));
  if (text.size() > kMaxCaseFileBytes)
    throw CaseError(path + ": the case file is larger than " +
                    std::to_string(kMaxCaseFileBytes >> 20) +
                    " MiB; valid: a TOML text of a few kB (particle positions go into "
                    "particles.file, a CSV)");
  return parse_case(text, path, overrides);
}

}  // namespace cloglb::io
