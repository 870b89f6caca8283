#include "io/case_particles.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/case_reader.hpp"

namespace cloglb::io {

namespace {

// Physical bounds, generous, so that a slip of units or exponent is refused: Young's moduli from
// soft gels (about 1 kPa) to diamond (1.2 TPa); Coulomb and rolling friction coefficients of real
// pairs below 10; densities from gases to the densest metals (about 22,600 kg/m^3).
const Range kYoung{1e2, 2e12, false, false};
const Range kFriction{0, 10, false, false};
const Range kDensity{1e-2, 2.5e4, false, false};

dem::Material read_material(CaseReader& r, const std::string& s, const dem::Material& d) {
  dem::Material m;
  m.young = r.quantity(s + ".young_modulus", dim::pressure, kYoung, d.young);
  m.poisson = r.number(s + ".poisson_ratio", {-1, 0.5, true, true}, d.poisson);
  m.restitution = r.number(s + ".restitution", {0, 1, true, false}, d.restitution);
  m.friction = r.number(s + ".friction", kFriction, d.friction);
  m.rolling_friction = r.number(s + ".rolling_friction", kFriction, d.rolling_friction);
  return m;
}

// Zeta potentials beyond 200 mV do not occur in water; a bare -37 (volts) is the typical slip.
const Range kZeta{-0.2, 0.2, false, false};

std::vector<Eigen::Vector3d> read_vectors(CaseReader& r, const std::string& path,
                                          const Dimension& d) {
  std::vector<Eigen::Vector3d> out;
  const int n = r.array_size(path);
  for (int i = 0; i < n; ++i) {
    const auto v = r.quantity3(path + "[" + std::to_string(i) + "]", d, Range::any());
    out.emplace_back(v[0], v[1], v[2]);
  }
  return out;
}

// One line of at most kMaxLine characters (a device such as /dev/zero has no line end).
constexpr std::size_t kMaxLine = 4096;
bool bounded_line(std::istream& in, std::string& line, bool& too_long) {
  line.clear();
  too_long = false;
  for (int ch; (ch = in.get()) != std::char_traits<char>::eof();) {
    if (ch == '\n') return true;
    if (line.size() == kMaxLine) return too_long = true;
    line.push_back(char(ch));
  }
  return !line.empty();
}

std::string trimmed(const std::string& t) {
  const auto b = t.find_first_not_of(" \t\r"), e = t.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
}

// Text of a file for a message: bytes that do not print (a NUL would cut the message) as \xNN.
std::string printable(const std::string& t) {
  std::string out;
  for (unsigned char ch : t.substr(0, 40)) {
    if (ch >= 32 && ch < 127) {
      out.push_back(char(ch));
    } else {
      static const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[ch >> 4] + hex[ch & 15];
    }
  }
  return t.size() > 40 ? out + "..." : out;
}

// The cell as a whole number (nothing before or after it), or false.
bool whole_number(const std::string& cell, double& value) {
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return !cell.empty() && end == cell.c_str() + cell.size();
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// CSV with a header line naming the columns x, y, z (m) and optionally vx, vy, vz (m/s); every
// cell a whole, finite number in SI units.
void read_positions_file(CaseReader& r, const std::string& file, ParticleSpec& s) {
  const std::string valid =
      "a CSV file with the header line x,y,z or x,y,z,vx,vy,vz and one particle per line, "
      "numbers in SI units (m, m/s) without unit suffixes";
  if (std::filesystem::is_directory(file))
    r.fail("particles.file", "'" + file + "' is a folder", valid);
  std::ifstream in(file, std::ios::binary);
  if (!in) r.fail("particles.file", "cannot open '" + file + "'", valid);
  std::string line;
  bool too_long = false;
  int row = 0;
  std::size_t columns = 0;
  auto where = [&](std::size_t column) {
    return file + " line " + std::to_string(row) +
           (column > 0 ? " column " + std::to_string(column) : std::string());
  };
  while (bounded_line(in, line, too_long)) {
    ++row;
    if (too_long)
      r.fail("particles.file",
             where(0) + " is longer than " + std::to_string(kMaxLine) + " characters", valid);
    const std::vector<std::string> cells = cells_of(line);
    if (row == 1) {
      std::string names;
      for (const auto& c : cells) names += (names.empty() ? "" : ",") + c;
      double first = 0;
      if (names != "x,y,z" && names != "x,y,z,vx,vy,vz")
        r.fail("particles.file",
               where(0) + ": the header is '" + printable(line) + "'" +
                   (!cells.empty() && whole_number(cells[0], first)
                        ? " (a row of numbers: the header line is missing)"
                        : ""),
               valid);
      columns = cells.size();
      continue;
    }
    if (trimmed(line).empty()) continue;
    if (cells.size() != columns)
      r.fail("particles.file",
             where(0) + " has " + std::to_string(cells.size()) + " columns, the header " +
                 std::to_string(columns),
             valid);
    double v[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!whole_number(cells[k], v[k]))
        r.fail("particles.file", where(k + 1) + ": '" + printable(cells[k]) + "' is not a number",
               valid);
      if (!std::isfinite(v[k]))
        r.fail("particles.file", where(k + 1) + ": " + printable(cells[k]) + " is not finite",
               valid);
    }
    s.positions.emplace_back(v[0], v[1], v[2]);
    s.velocities.emplace_back(v[3], v[4], v[5]);
  }
  if (s.positions.empty())
    r.fail("particles.file",
           "'" + file + "' holds no particles (" + std::to_string(row) + " lines read)", valid);
}

}  // namespace

ParticleSpec read_particles(CaseReader& r, const std::string& case_dir) {
  ParticleSpec s;
  s.radius = r.quantity("particles.radius", dim::length, {0, 0.1, true, false}, s.radius);
  s.material = read_material(r, "particles", s.material);
  s.material.density =
      r.quantity("particles.density", dim::density, kDensity, s.material.density);
  s.zeta_particle = r.quantity("particles.zeta_potential", dim::voltage, kZeta, s.zeta_particle);
  if (r.has("particles.file") && r.has("particles.positions"))
    r.fail("particles.positions", "both particles.file and particles.positions are given",
           "one of them");
  // ask for every key, present or not, so that an unknown-key message lists them all
  const std::string file = r.text("particles.file", "");
  const bool inline_velocities =
      r.array_size("particles.velocities") > 0 || r.has("particles.velocities");
  if (!file.empty()) {
    if (inline_velocities)
      r.fail("particles.velocities", "velocities given inline with particles.file",
             "velocities as columns of the file");
    read_positions_file(r, (std::filesystem::path(case_dir) / file).string(), s);
  } else {
    s.positions = read_vectors(r, "particles.positions", dim::length);
    s.velocities = inline_velocities
                       ? read_vectors(r, "particles.velocities", dim::velocity)
                       : std::vector<Eigen::Vector3d>(s.positions.size(), Eigen::Vector3d::Zero());
    if (s.velocities.size() != s.positions.size())
      r.fail("particles.velocities",
             std::to_string(s.velocities.size()) + " velocities for " +
                 std::to_string(s.positions.size()) + " positions",
             "one velocity per position");
  }
  s.wall_material = read_material(r, "walls", s.wall_material);
  s.zeta_wall = r.quantity("walls.zeta_potential", dim::voltage, kZeta, s.zeta_wall);

  s.dt = r.quantity("dem.dt", dim::time, Range::positive(), s.dt);
  s.allow_large_dt = r.boolean("dem.allow_large_dt", false);
  s.tangential = r.choice("dem.tangential", dem::kTangentialModelNames,
                          {dem::TangentialModel::mindlin}) == dem::TangentialModel::mindlin;
  s.rolling = r.choice("dem.rolling", dem::kRollingModelNames, {dem::RollingModel::cdt});
  const auto g =
      r.quantity3("dem.gravity", dim::acceleration, Range::any(), std::array<double, 3>{0, 0, 0});
  s.gravity = {g[0], g[1], g[2]};
  s.dlvo = r.boolean("dem.dlvo.enabled", true);
  // Hamaker constants of real materials in water lie within 1e-21..1e-19 J (Israelachvili)
  s.hamaker = r.quantity("dem.dlvo.hamaker", dim::energy, {0, 1e-17, false, false}, s.hamaker);
  s.ionic_strength = r.quantity("dem.dlvo.ionic_strength", dim::concentration, {1e-4, 1e4, false, false},
                                s.ionic_strength);
  s.temperature =
      r.quantity("dem.dlvo.temperature", dim::temperature, {200, 500, false, false}, s.temperature);
  s.eps_r = r.number("dem.dlvo.relative_permittivity", {1, 200, false, false}, s.eps_r);
  s.cutoff_gap = r.quantity("dem.dlvo.cutoff_gap", dim::length, {0, 1e-7, true, false}, s.cutoff_gap);
  // beyond ten Debye lengths of the purest water (about 1 um) DLVO is nil: a longer range only
  // widens every neighbour search
  s.dlvo_range = r.quantity("dem.dlvo.range", dim::length, {0, 1e-5, true, false}, s.dlvo_range);
  s.vdw = r.choice("dem.dlvo.van_der_waals", dem::kVanDerWaalsNames, {dem::VanDerWaals::hamaker});
  s.edl = r.choice("dem.dlvo.double_layer", dem::kDoubleLayerNames,
                   {dem::DoubleLayer::linear_superposition});
  return s;
}

dem::DemConfig dem_config(const ParticleSpec& s) {
  dem::DemConfig c;
  c.particle = s.material;
  c.wall = s.wall_material;
  c.tangential = s.tangential;
  c.rolling = s.rolling;
  c.dlvo = s.dlvo;
  c.gravity = s.gravity;
  c.dt = s.dt;
  const double kappa = dem::inverse_debye_length(s.ionic_strength, s.temperature, s.eps_r);
  for (auto [d, z2] :
       {std::pair{&c.dlvo_pp, s.zeta_particle}, std::pair{&c.dlvo_pw, s.zeta_wall}}) {
    d->hamaker = s.hamaker;
    d->kappa = kappa;
    d->psi1 = s.zeta_particle;
    d->psi2 = z2;
    d->Z = dem::interaction_constant(s.zeta_particle, z2, s.temperature, s.eps_r);
    d->eps_r = s.eps_r;
    d->cutoff_gap = s.cutoff_gap;
    d->vdw = s.vdw;
    d->edl = s.edl;
  }
  return c;
}

}  // namespace cloglb::io
