#include "coupling/unresolved_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "coupling/drag_correlations.hpp"
#include "kernels/drag_exchange.hpp"
#include "kernels/void_fraction.hpp"

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

namespace {
// The exchange's solve: a residual of 1e-8 of the cells' momenta, far below the closure's own
// errors (momentum balances to round-off whatever the residual: the cells' force is built from
// the particles' impulses), and a bound that a converging solve of this system never reaches.
constexpr double kExchangeTolerance = 1e-8;
constexpr int kExchangeMaxIterations = 200;
}  // namespace

double drag_coefficient(DragLaw law, double d, double eps, double mu, double rho, double slip) {
  const double phi = 1.0 - eps, re = rho * d * eps * slip / mu;
  // both Hill-Koch-Ladd forms, as the study applies them: 3 pi mu d eps^2 F (docs/formulas.md)
  if (law == DragLaw::koch_hill || law == DragLaw::koch_hill_integer_division)
    return 3.0 * M_PI * mu * d * eps * eps *
           koch_hill_factor(phi, re, law == DragLaw::koch_hill_integer_division);
  if (law == DragLaw::hill_koch_ladd)
    return 3.0 * M_PI * mu * d * eps * eps * hill_koch_ladd_factor(phi, re);
  return 3.0 * M_PI * mu * d * eps * beetstra_factor(phi, re);
}

Vec3 drag_force(DragLaw law, double d, double eps, double mu, double rho, const Vec3& u_f,
                const Vec3& v_p) {
  const Vec3 slip = u_f - v_p;
  return drag_coefficient(law, d, eps, mu, rho, slip.norm()) * slip;
}

int divided_points_per_diameter(double cells_per_diameter) {
  return std::max(6, int(std::ceil(2.0 * cells_per_diameter - 1e-9)));
}

int map_size(const UnresolvedCouplingConfig& config, double cells_per_diameter) {
  if (config.map == VoidFractionMap::smoothed)
    return kernels::stencil_size(kernels::DeltaKernel::peskin4, config.smoothing_cells);
  const int k = config.points_per_diameter > 0 ? config.points_per_diameter
                                               : divided_points_per_diameter(cells_per_diameter);
  return 8 * kernels::satellite_points(k, nullptr);
}

namespace {

double largest_diameter(const UnresolvedCouplingConfig& config, const dem::DemSystem& dem) {
  double d = config.particle_diameter;
  const auto& p = dem.particles();
  for (std::size_t i = 0; i < p.size(); ++i) d = std::max(d, 2.0 * p.radius[i]);
  return d;
}

}  // namespace

UnresolvedCoupling::UnresolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                                       const UnresolvedCouplingConfig& config,
                                       double dynamic_viscosity)
    : fluid_(fluid),
      dem_(dem),
      units_(units),
      config_(config),
      substeps_(dem, units.dt(), config.dem_substeps),
      mu_(dynamic_viscosity),
      domain_(fluid) {
  if (!(config.smoothing_cells >= 1.0 && config.smoothing_cells <= 2.0))
    throw std::invalid_argument("the smoothing width must be between 1 and 2 cells");
  if (!(config.void_fraction_min > 0.0 && config.void_fraction_min < 1.0))
    throw std::invalid_argument("the void fraction floor must lie between 0 and 1");
  fluid.prepare_boundaries();
  grid_ = domain_.marker_grid();
  const double cells_per_diameter = largest_diameter(config, dem) / units.dx();
  map_size_ = map_size(config, cells_per_diameter);
  if (config.map == VoidFractionMap::divided) {
    points_per_diameter_ = config.points_per_diameter > 0
                               ? config.points_per_diameter
                               : divided_points_per_diameter(cells_per_diameter);
    points_ = kernels::satellite_points(points_per_diameter_, nullptr);
    offsets_.resize(3 * points_);
    kernels::satellite_points(points_per_diameter_, offsets_.data());
  }
  // held from the start, so that the memory a run reports at its start is what it holds
  eps_.assign(std::size_t(grid_.ncell), 1.0);
  rho_.assign(std::size_t(grid_.ncell), 1.0);
  mark_.assign(std::size_t(grid_.ncell), 0);
  fluid.force_density();
  if (fluid.config().collision.model == lbm::CollisionModel::mrt)
    throw std::invalid_argument(
        "the unresolved coupling's volume-averaged fluid needs the TRT or BGK collision");
  shift_ = fluid.pressure_shift();
  if (fluid.steps_done() == 0) {
    map_particles();
    rescale_fluid_to_void_fraction();
  }
  pending_.assign(dem.particles().size(), Vec3::Zero());
}

MemoryUse UnresolvedCoupling::memory_use(const UnresolvedCouplingConfig& config,
                                         double cells_per_diameter) {
  MemoryUse m;
  m.part = "unresolved coupling";
  m.per_cell = 2 * sizeof(double) + sizeof(std::int32_t) + 1;
  const int cells = map_size(config, cells_per_diameter);
  // the map; the exchange's map with each cell once, at most the cells the particle's footprint
  // spans (its diameter plus a cell of cloud-in-cell spread each side), and per such cell the
  // exchange's slot, right-hand side, solution, loss and solver vectors (1 + 3 x 3 + 14 doubles);
  // per particle the seen state, forces, response, lump and solver entries
  const double span = std::ceil(cells_per_diameter) + 2.0;
  const double unique = std::min(double(cells), span * span * span);
  m.per_particle = sizeof(int) + cells * (sizeof(std::int64_t) + sizeof(double)) +
                   unique * (sizeof(std::int32_t) + sizeof(double) + 24.0 * sizeof(double)) +
                   12 * sizeof(double) + 7 * sizeof(Vec3);
  m.detail =
      "void fraction, density, cell marks and flags 21 B per cell of the domain on every rank; " +
      std::to_string(cells) +
      (config.map == VoidFractionMap::divided ? " satellite-point weights" : " smoothing cells") +
      " per particle";
  return m;
}

// Each particle's map (satellite points or smoothing stencil, cells beyond closed faces and
// solid cells dropped and the rest renormalised, so the exchanged force is conserved), the
// void fraction field it gives, and the floor.
void UnresolvedCoupling::map_particles() {
  const auto& p = dem_.particles();
  const std::size_t n = p.size();
  count_.assign(n, 0);
  cells_.resize(n * map_size_);
  weights_.resize(n * map_size_);
  lattice_d_.resize(n);
  for (int a = 0; a < 3; ++a) {
    lattice_x_[a].resize(n);
    for (std::size_t i = 0; i < n; ++i)
      lattice_x_[a][i] = (p.position[a][i] - config_.origin[a]) / units_.dx();
  }
  for (std::size_t i = 0; i < n; ++i) lattice_d_[i] = 2.0 * p.radius[i] / units_.dx();
  const double* x[3] = {lattice_x_[0].data(), lattice_x_[1].data(), lattice_x_[2].data()};
  const kernels::Stencils out{map_size_, count_.data(), cells_.data(), weights_.data()};
  if (config_.map == VoidFractionMap::divided)
    kernels::divided_stencils(grid_, offsets_.data(), points_, x, lattice_d_.data(),
                              std::int64_t(n), out);
  else
    kernels::build_stencils(grid_, kernels::DeltaKernel::peskin4, config_.smoothing_cells, x,
                            std::int64_t(n), out);
  for (std::int64_t c : touched_) {
    eps_[c] = 1.0;
    if (const std::int64_t l = domain_.local(c); l >= 0) shift_[l] = 0.0;
  }
  touched_.clear();
  particle_volume_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double volume = M_PI / 6.0 * std::pow(lattice_d_[i], 3);
    particle_volume_ += volume;
    const std::size_t base = i * map_size_;
    for (int t = 0; t < count_[i]; ++t) {
      const std::int64_t cell = cells_[base + t];
      if (eps_[cell] == 1.0) touched_.push_back(cell);
      eps_[cell] -= volume * weights_[base + t];
    }
  }
  // The floor, and the share of each cell's solid it keeps: the particles' pressure terms count
  // that share of their volume in the cell, so that they stay the complement of the fluid's
  // (eps G and -eps grad p where the fluid has eps) and momentum stays conserved under the floor.
  double dropped = 0;
  solid_kept_.assign(touched_.size(), 1.0);
  for (std::size_t s = 0; s < touched_.size(); ++s) {
    const std::int64_t c = touched_[s];
    if (eps_[c] < config_.void_fraction_min) {
      dropped += config_.void_fraction_min - eps_[c];
      solid_kept_[s] = (1.0 - config_.void_fraction_min) / (1.0 - eps_[c]);
      eps_[c] = config_.void_fraction_min;
    }
  }
  for (std::int64_t c : touched_)
    if (const std::int64_t l = domain_.local(c); l >= 0) shift_[l] = 1.0 - eps_[c];
  const double cell_volume = std::pow(units_.dx(), 3);
  dropped_ = dropped * cell_volume;
  particle_volume_ *= cell_volume;
}

// The fluid's density becomes eps rho at the same velocity: the pressure rho c_s^2 is unchanged,
// so the particles' arrival is not a pressure pulse.
void UnresolvedCoupling::rescale_fluid_to_void_fraction() {
  if (touched_.empty()) return;
  const auto& g = fluid_.grid();
  const std::vector<double> rho = fluid_.density(), u = fluid_.velocity();
  const auto& o = fluid_.block().offset;
  // the callback gets the domain's interior coordinates
  fluid_.initialize([&](int i, int j, int k, double& r, double* v) {
    const std::int64_t x = g.interior(i - o[0], j - o[1], k - o[2]);
    r = rho[x] * eps_[domain_.grid().interior(i, j, k)];
    for (int d = 0; d < 3; ++d) v[d] = u[d * g.ncell + x];
  });
}

// The force field's volume-averaging terms at the particles' cells and their neighbours, and
// grad p there for the particles (p = c_s^2 rho / eps, the intrinsic pressure, from the last
// step's density). The equilibrium's pressure shift 1 - eps (map_particles) makes the lattice
// pressure P = c_s^2 (rho + 1 - eps) = p_0 + eps (p - p_0), uniform in a fluid at rest whatever
// eps does; the force (p - p_0) grad(eps) turns -grad P into -eps grad p, and (eps - 1) G makes
// the fluid's body force eps G (the fluid adds G itself).
void UnresolvedCoupling::pressure_terms() {
  const std::int64_t ncell = fluid_.grid().ncell;
  double* F = fluid_.force_density();
  for (std::int64_t c : forced_) {
    if (const std::int64_t l = domain_.local(c); l >= 0)
      for (int d = 0; d < 3; ++d) F[d * ncell + l] = 0.0;
    mark_[c] = 0;
  }
  forced_.resize(19 * touched_.size());
  forced_.resize(std::size_t(kernels::list_with_neighbours(
      grid_, touched_.data(), std::int64_t(touched_.size()), mark_.data(), forced_.data())));
  gather_fluid_state();
  const std::int64_t n = std::int64_t(forced_.size()), m = std::int64_t(touched_.size());
  std::array<std::vector<double>, 3> grad_eps;
  for (int a = 0; a < 3; ++a) {
    grad_[a].resize(m);
    grad_eps[a].resize(n);
    field_[a].resize(n);
  }
  double* ge[3] = {grad_eps[0].data(), grad_eps[1].data(), grad_eps[2].data()};
  double* gp[3] = {grad_[0].data(), grad_[1].data(), grad_[2].data()};
  kernels::lattice_gradient(grid_, eps_.data(), nullptr, forced_.data(), n, ge);
  // The intrinsic pressure p = c_s^2 rho / eps. Where particles entered or left, rho is still the
  // density before their fluid is displaced (in this step's streaming, displacement_factors), so
  // it is divided there by the void fraction before the event: rho / eps_b = rho factor / eps.
  // Without that, a particle fed in would meet a pressure of c_s^2 (eps_b / eps - 1) in its own
  // cells and be thrown out of them.
  event_eps_.resize(scaled_cells_.size());
  for (std::size_t k = 0; k < scaled_cells_.size(); ++k) {
    event_eps_[k] = eps_[scaled_cells_[k]];
    eps_[scaled_cells_[k]] /= scale_factors_[k];
  }
  // rho / eps at the listed cells, in place of rho (each once: its gradient at the touched cells,
  // the particles' (forced_ lists them first), reads 18 neighbours of each)
  for (std::int64_t c : forced_) rho_[c] /= eps_[c];
  kernels::lattice_gradient(grid_, rho_.data(), nullptr, forced_.data(), m, gp);
  excess_.resize(n);
  for (std::int64_t i = 0; i < n; ++i) excess_[i] = (rho_[forced_[i]] - 1.0) / 3.0;  // p - p_0
  for (std::size_t k = 0; k < scaled_cells_.size(); ++k) eps_[scaled_cells_[k]] = event_eps_[k];
  const auto& G = fluid_.config().body_force;
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t c = forced_[i];
    for (int d = 0; d < 3; ++d) field_[d][i] = excess_[i] * ge[d][i] + (eps_[c] - 1.0) * G[d];
  }
  for (int d = 0; d < 3; ++d)
    for (std::int64_t i = 0; i < m; ++i) gp[d][i] /= 3.0;
}

// The fluid's density at the listed cells and its velocity u^n at the touched ones, from the
// blocks holding them.
void UnresolvedCoupling::gather_fluid_state() {
  const std::int64_t n = std::int64_t(forced_.size()), m = std::int64_t(touched_.size());
  for (int d = 0; d < 3; ++d) start_u_[d].resize(m);
  if (!restored_.empty()) {  // the first step after a restart: the checkpoint's moments
    for (std::int64_t i = 0; i < n; ++i) rho_[forced_[i]] = restored_[4 * forced_[i]];
    for (int d = 0; d < 3; ++d)
      for (std::int64_t s = 0; s < m; ++s) start_u_[d][s] = restored_[4 * touched_[s] + 1 + d];
    restored_ = {};
    return;
  }
  const std::int64_t ncell = fluid_.grid().ncell;
  const double* rho = fluid_.density().data();
  const double* u = fluid_.velocity().data();
  gathered_.resize(std::size_t(std::max(n, 3 * m)));
  domain_.gather(
      forced_.data(), n, 1, [rho](std::int64_t l, double* v) { v[0] = rho[l]; }, gathered_.data());
  for (std::int64_t i = 0; i < n; ++i) rho_[forced_[i]] = gathered_[i];
  domain_.gather(
      touched_.data(), m, 3,
      [u, ncell](std::int64_t l, double* v) {
        for (int d = 0; d < 3; ++d) v[d] = u[d * ncell + l];
      },
      gathered_.data());
  for (int d = 0; d < 3; ++d)
    for (std::int64_t s = 0; s < m; ++s) start_u_[d][s] = gathered_[3 * s + d];
}

// The domain's interior cells, in the order of their padded index.
std::vector<std::int64_t> UnresolvedCoupling::interior_cells() const {
  const auto& g = domain_.grid();
  std::vector<std::int64_t> cells;
  cells.reserve(std::size_t(g.interior_cells()));
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) cells.push_back(g.interior(i, j, k));
  return cells;
}

// The force field of the first `slots` listed cells, into the cells of this rank's block.
void UnresolvedCoupling::write_force_field(std::int64_t slots) const {
  const std::int64_t ncell = fluid_.grid().ncell;
  double* F = fluid_.force_density();
  for (std::int64_t i = 0; i < slots; ++i)
    if (const std::int64_t l = domain_.local(forced_[i]); l >= 0)
      for (int d = 0; d < 3; ++d) F[d * ncell + l] = field_[d][i];
}

std::vector<int> UnresolvedCoupling::remove_particles(const std::vector<char>& remove) {
  // the fluid fills the room they leave (displacement_factors)
  for (std::size_t i = 0; i < remove.size() && i < count_.size(); ++i)
    if (remove[i]) {
      const double volume = M_PI / 6.0 * std::pow(lattice_d_[i], 3);
      for (int t = 0; t < count_[i]; ++t) {
        event_cells_.push_back(cells_[i * map_size_ + t]);
        event_volume_.push_back(-volume * weights_[i * map_size_ + t]);
      }
    }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pending_.size() && i < remove.size(); ++i)
    if (!remove[i]) pending_[kept++] = pending_[i];
  if (pending_.size() > remove.size())
    for (std::size_t i = remove.size(); i < pending_.size(); ++i) pending_[kept++] = pending_[i];
  pending_.resize(kept);
  return dem_.remove_particles(remove);
}

// The pending reaction is held for the particles the last step moved; a particle fed in since
// (the checkpoint's DEM holds it) is new to the next step, which displaces its fluid. Cells
// whose particles left since are given their fluid back in the next step too (event cells, in
// the domain's indices: the same on any rank count).
void UnresolvedCoupling::save_state(StateMap& s) const {
  auto& r = s.real["coupling/pending_reaction"];
  r.clear();
  for (const Vec3& v : pending_) r.insert(r.end(), v.data(), v.data() + 3);
  s.integer["coupling/steps"] = {steps_};
  s.integer["coupling/event_cells"] = event_cells_;
  s.real["coupling/event_volume"] = event_volume_;
  const std::vector<std::int64_t> cells = interior_cells();
  const std::int64_t ncell = fluid_.grid().ncell;
  const double* rho = fluid_.density().data();
  const double* u = fluid_.velocity().data();
  auto& moments = s.real["coupling/fluid_moments"];
  moments.resize(4 * cells.size());
  domain_.gather(
      cells.data(), std::int64_t(cells.size()), 4,
      [rho, u, ncell](std::int64_t l, double* v) {
        v[0] = rho[l];
        for (int d = 0; d < 3; ++d) v[1 + d] = u[d * ncell + l];
      },
      moments.data());
}

void UnresolvedCoupling::restore_state(const StateMap& s) {
  const auto& r = s.get_real("coupling/pending_reaction");
  if (r.size() % 3 != 0 || r.size() > 3 * dem_.particles().size())
    throw std::runtime_error("checkpoint state 'coupling/pending_reaction' has a wrong size");
  pending_.resize(r.size() / 3);
  for (std::size_t i = 0; i < pending_.size(); ++i)
    pending_[i] = Vec3(r[3 * i], r[3 * i + 1], r[3 * i + 2]);
  steps_ = s.scalar("coupling/steps");
  event_cells_ = s.get_integer("coupling/event_cells");
  event_volume_ = s.get_real("coupling/event_volume");
  if (event_volume_.size() != event_cells_.size())
    throw std::runtime_error(
        "checkpoint states 'coupling/event_cells' and 'event_volume' differ in size");
  for (std::int64_t c : event_cells_)
    if (c < 0 || c >= grid_.ncell)
      throw std::runtime_error("checkpoint state 'coupling/event_cells' lies outside the grid");
  const auto& moments = s.get_real("coupling/fluid_moments");
  const std::vector<std::int64_t> cells = interior_cells();
  if (moments.size() != 4 * cells.size())
    throw std::runtime_error("checkpoint state 'coupling/fluid_moments' has a wrong size");
  restored_.assign(4 * std::size_t(grid_.ncell), 0.0);
  for (std::size_t k = 0; k < cells.size(); ++k)
    std::copy_n(moments.data() + 4 * k, 4, restored_.data() + 4 * cells[k]);
}

std::string UnresolvedCoupling::summary() const {
  if (solves_ == 0) return {};
  char line[256];
  std::snprintf(line, sizeof line,
                "momentum exchange: %.2f iterations per step on average, at most %d, tolerance "
                "%.2g; %lld of %lld steps not converged\n",
                double(total_iterations_) / double(solves_), most_iterations_, kExchangeTolerance,
                (long long)unconverged_, (long long)solves_);
  return line;
}

Vec3 UnresolvedCoupling::pending_reaction() const {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& c : pending_) sum += c;
  return sum;
}

// What each particle sees at the step's start: void fraction, fluid velocity u^n, the pressure
// force, and the drag coefficient at its slip.
void UnresolvedCoupling::gather_at_particles() {
  const auto& p = dem_.particles();
  const std::size_t n = p.size();
  eps_p_.assign(n, 1.0);
  u_p_.assign(n, Vec3::Zero());
  pressure_force_.assign(n, Vec3::Zero());
  coefficient_.assign(n, 0.0);
  v0_.resize(n);
  const auto& G = fluid_.config().body_force;
  for (std::size_t i = 0; i < n; ++i) {
    v0_[i] = p.v(i);
    if (count_[i] == 0) continue;
    double e = 0;
    Vec3 v = Vec3::Zero(), pressure = Vec3::Zero();
    for (int t = 0; t < count_[i]; ++t) {
      const std::int64_t c = cells_[i * map_size_ + t];
      const double w = weights_[i * map_size_ + t];
      const std::int64_t slot = mark_[c] - 1;
      // the part of the particle's share the cell keeps under the floor (solid_kept_)
      const double share = w * solid_kept_[slot];
      e += w * eps_[c];
      for (int d = 0; d < 3; ++d) {
        v[d] += w * start_u_[d][slot];
        pressure[d] += share * (G[d] - grad_[d][slot]);
      }
    }
    eps_p_[i] = e;
    u_p_[i] = v * units_.dx() / units_.dt();
    const double volume = M_PI / 6.0 * std::pow(lattice_d_[i], 3);
    for (int d = 0; d < 3; ++d) pressure_force_[i][d] = units_.force_to_si(volume * pressure[d]);
    coefficient_[i] = drag_coefficient(config_.drag, 2.0 * p.radius[i], e, mu_, units_.density(),
                                       (u_p_[i] - v0_[i]).norm());
  }
}

// The exchange's coefficients for the step (kernels/drag_exchange.hpp): each particle's map with
// each cell once, and its response over the step to the fluid velocity U it will see, held,
// with its drag coefficient K, mass m and its smooth loads E held as well (the pressure-gradient
// force, gravity and buoyancy; contacts change within a step, so the DEM's response to them
// reaches the fluid in the next step, pending_):
//   m dv/dt = E + K (U - v)  gives the drag impulse  K dt h (U - v^n) - (1 - h) E dt,
// h = (1 - e^-x) / x, x = K dt / m. So a = K h, which tends to m / dt for a particle whose
// response time is far below the step, and b = 1 - h (lattice units, dt = 1). The cells' share of
// a v + b E is the particles' part of the system's right-hand side.
void UnresolvedCoupling::exchange_coefficients() {
  const auto& p = dem_.particles();
  const std::size_t n = count_.size(), m = touched_.size();
  exchange_start_.assign(n + 1, 0);
  exchange_slot_.clear();
  exchange_weight_.clear();
  entry_of_slot_.assign(m, -1);
  response_a_.assign(n, 0.0);
  response_b_.assign(n, 0.0);
  response_k_.assign(n, 0.0);
  for (auto& a : particle_rhs_) a.assign(m, 0.0);
  const double k_to_lattice = units_.force_to_lattice(1.0) / units_.velocity_to_lattice(1.0);
  const Vec3 gravity = dem_.config().gravity;
  load_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = 2.0 * p.radius[i], volume = M_PI / 6.0 * d * d * d;
    const Vec3 load = pressure_force_[i] + (p.mass[i] - units_.density() * volume) * gravity;
    for (int a = 0; a < 3; ++a) load_[i][a] = units_.force_to_lattice(load[a]);
    const std::int64_t first = std::int64_t(exchange_slot_.size());
    for (int t = 0; t < count_[i]; ++t) {
      const std::int32_t slot = mark_[cells_[i * map_size_ + t]] - 1;
      if (entry_of_slot_[slot] < first) {
        entry_of_slot_[slot] = std::int64_t(exchange_slot_.size());
        exchange_slot_.push_back(slot);
        exchange_weight_.push_back(0.0);
      }
      exchange_weight_[entry_of_slot_[slot]] += weights_[i * map_size_ + t];
    }
    exchange_start_[i + 1] = std::int64_t(exchange_slot_.size());
    if (count_[i] == 0 || coefficient_[i] <= 0) continue;
    const double x = coefficient_[i] * units_.dt() / p.mass[i];
    const double h = x > 1e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
    response_k_[i] = coefficient_[i] * k_to_lattice;
    response_a_[i] = response_k_[i] * h;
    response_b_[i] = 1.0 - h;
    Vec3 source;
    for (int d = 0; d < 3; ++d)
      source[d] =
          response_a_[i] * units_.velocity_to_lattice(v0_[i][d]) + response_b_[i] * load_[i][d];
    for (std::int64_t e = first; e < exchange_start_[i + 1]; ++e)
      for (int d = 0; d < 3; ++d)
        particle_rhs_[d][exchange_slot_[e]] += exchange_weight_[e] * source[d];
  }
}

// Inside the fluid step, once streamed: the exchange solved for the touched cells' velocity over
// the step, the lattice's (j + F / 2) / rho of Guo's forcing, with the cells' other forces F_o
// (the field and G) held, from their streamed mass rho and momentum j:
// rho u = j + (F_o - sum_p w_pc I_p) / 2, given to kernels/drag_exchange.hpp as the cells' mass
// 2 rho and momentum 2 j + F_o. That is the velocity the collision relaxes to, so that in a
// steady state a particle's drag sees the flow the lattice has; solved for the post-collision
// velocity (j + F) / rho, a particle saw its cells' fluid F / (2 rho) faster where its drag loads
// them, a bias growing with tau: a free sphere of 2 cells in a slit of 4 ran at 1.05, 1.06, 1.13
// and 1.20 of the slit's peak at tau 0.8, 1, 2 and 3, and runs at 1.048-1.066 now
// (tests/coupling/test_volume_averaged.cpp). This is
// the study's implicit momentum exchange (its eqs. 2-3), which treats the fluid implicitly with
// the particles' velocities held, made implicit on both sides. Solving the two sides in turn,
// each held while the other moves, leaves a particle and its cells slipping for many steps where
// K dt exceeds their masses: for one particle in one cell of equal mass the relative velocity
// decays by a factor 0.45, 0.82 and 0.96 per step at K dt / m = 2, 10 and 50 instead of at once
// (the joint solve locks them: the particle ends at its cells' velocity over the step, and the
// fluid, holding the step's whole impulse, at twice that offset from where it started, which the
// next step's solve closes). The cells' force is made from the particles' impulses at the solution,
// so that the momentum exchanged balances to round-off whatever the solver's residual:
// F = F_o - sum_p w_pc I_p (less G: the fluid adds G). Each particle's lump (kernels::lump_masses)
// is the fluid its sub-steps move with it.
void UnresolvedCoupling::implicit_reaction() {
  rescale_displaced();
  const std::int64_t m = std::int64_t(touched_.size());
  const std::int64_t n = std::int64_t(count_.size());
  streamed_rho_.resize(m);
  for (int d = 0; d < 3; ++d) {
    streamed_j_[d].resize(m);
    cell_u_[d].resize(m);
    seen_[d].resize(n);
    impulse_[d].resize(n);
  }
  double* j[3] = {streamed_j_[0].data(), streamed_j_[1].data(), streamed_j_[2].data()};
  streamed_moments(j);
  const auto& G = fluid_.config().body_force;
  // the right-hand side, into streamed_j_; the cells' velocity of the last step (the exchange's
  // solution then) as the start
  exchange_mass_.resize(m);
  for (std::int64_t s = 0; s < m; ++s) {
    exchange_mass_[s] = 2.0 * streamed_rho_[s];
    for (int d = 0; d < 3; ++d) {
      const double other = G[d] + field_[d][s];
      cell_u_[d][s] = start_u_[d][s];
      j[d][s] = 2.0 * j[d][s] + other + particle_rhs_[d][s];
    }
  }
  const kernels::DragExchangeMap map{n, m, exchange_start_.data(), exchange_slot_.data(),
                                     exchange_weight_.data()};
  work_.resize(std::size_t(14 * m + 4 * n));
  double* u[3] = {cell_u_[0].data(), cell_u_[1].data(), cell_u_[2].data()};
  const double* rhs[3] = {j[0], j[1], j[2]};
  exchange_iterations_ = kernels::solve_drag_exchange(
      map, exchange_mass_.data(), response_a_.data(), response_k_.data(), rhs, u,
      kExchangeTolerance, kExchangeMaxIterations, work_.data());
  ++solves_;
  total_iterations_ += exchange_iterations_;
  most_iterations_ = std::max(most_iterations_, exchange_iterations_);
  if (exchange_iterations_ >= kExchangeMaxIterations) ++unconverged_;
  double* U[3] = {seen_[0].data(), seen_[1].data(), seen_[2].data()};
  kernels::gather_to_particles(map, u, U);
  for (std::int64_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      impulse_[d][i] = response_a_[i] * (U[d][i] - units_.velocity_to_lattice(v0_[i][d])) -
                       response_b_[i] * load_[i][d];
  lump_.resize(n);
  kernels::lump_masses(map, streamed_rho_.data(), response_a_.data(), lump_.data(), work_.data());
  const double* I[3] = {impulse_[0].data(), impulse_[1].data(), impulse_[2].data()};
  for (auto& l : loss_) l.resize(m);
  double* loss[3] = {loss_[0].data(), loss_[1].data(), loss_[2].data()};
  const double* solved[3] = {u[0], u[1], u[2]};
  const double* seen[3] = {U[0], U[1], U[2]};
  kernels::exchange_loss(map, response_k_.data(), solved, seen, I, loss);
  for (std::int64_t s = 0; s < m; ++s)
    for (int d = 0; d < 3; ++d) field_[d][s] -= loss[d][s];
  write_force_field(m);
}

// The displaced cells of this rank's block rescaled (displacement_factors).
void UnresolvedCoupling::rescale_displaced() {
  const std::size_t events = scaled_cells_.size();
  local_cells_.clear();
  local_values_.resize(2 * events);  // this block's factors, then its shifts
  for (std::size_t k = 0; k < events; ++k)
    if (const std::int64_t l = domain_.local(scaled_cells_[k]); l >= 0) {
      local_values_[local_cells_.size()] = scale_factors_[k];
      local_values_[events + local_cells_.size()] = scale_shifts_[k];
      local_cells_.push_back(l);
    }
  if (local_cells_.empty()) return;
  fluid_.rescale_streamed(local_cells_.data(), std::int64_t(local_cells_.size()),
                          local_values_.data(), local_values_.data() + events);
}

// The streamed density (into streamed_rho_) and momentum of the touched cells, from the blocks
// holding them.
void UnresolvedCoupling::streamed_moments(double* const j[3]) {
  const std::int64_t m = std::int64_t(touched_.size());
  local_cells_.clear();
  for (std::int64_t c : touched_)
    if (const std::int64_t l = domain_.local(c); l >= 0) local_cells_.push_back(l);
  const std::int64_t n = std::int64_t(local_cells_.size());
  local_values_.resize(std::size_t(4 * n));
  double* const local_j[3] = {local_values_.data() + n, local_values_.data() + 2 * n,
                              local_values_.data() + 3 * n};
  fluid_.streamed_moments(local_cells_.data(), n, local_values_.data(), local_j);
  gathered_.resize(std::size_t(4 * m));
  std::int64_t next = 0;
  domain_.gather(
      touched_.data(), m, 4,
      [&](std::int64_t, double* v) {
        v[0] = local_values_[std::size_t(next)];
        for (int d = 0; d < 3; ++d) v[1 + d] = local_j[d][next];
        ++next;
      },
      gathered_.data());
  for (std::int64_t s = 0; s < m; ++s) {
    streamed_rho_[s] = gathered_[4 * s];
    for (int d = 0; d < 3; ++d) j[d][s] = gathered_[4 * s + 1 + d];
  }
}

// A particle that enters (the feed) or leaves (an outlet) changes its cells' void fraction at
// once, which the fluid's mass, eps rho, cannot follow: the weakly compressible lattice would see
// a pressure jump of (delta eps / eps) p, which no flow speed bounds. The fluid it displaces is
// therefore taken out of (given back to) those cells as it enters (leaves): each cell's
// populations are scaled by eps_after / eps_before, and their pressure shift moved to the new
// eps. A particle that moves changes eps at the rate of its velocity, which the lattice's mass
// flux follows.
void UnresolvedCoupling::displacement_factors(std::size_t known) {
  for (std::size_t i = known; i < count_.size(); ++i) {
    const double volume = M_PI / 6.0 * std::pow(lattice_d_[i], 3);
    for (int t = 0; t < count_[i]; ++t) {
      event_cells_.push_back(cells_[i * map_size_ + t]);
      event_volume_.push_back(volume * weights_[i * map_size_ + t]);
    }
  }
  // each cell once, with the solid fraction its events added
  std::vector<std::size_t> order(event_cells_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return event_cells_[a] < event_cells_[b]; });
  scaled_cells_.clear();
  scale_factors_.clear();
  scale_shifts_.clear();
  for (std::size_t k = 0; k < order.size();) {
    const std::int64_t c = event_cells_[order[k]];
    double added = 0;
    for (; k < order.size() && event_cells_[order[k]] == c; ++k) added += event_volume_[order[k]];
    const double before = std::clamp(eps_[c] + added, config_.void_fraction_min, 1.0);
    // eps rho and the equilibrium's pressure shift 1 - eps both as if the cell had always held
    // what it holds now: f <- (f - s_b e) eps/eps_b + s_a e, e_q = w_q - delta_q0
    const double factor = eps_[c] / before;
    scaled_cells_.push_back(c);
    scale_factors_.push_back(factor);
    scale_shifts_.push_back((1.0 - eps_[c]) - factor * (1.0 - before));
  }
  event_cells_.clear();
  event_volume_.clear();
}

void UnresolvedCoupling::step() {
  auto& p = dem_.particles();
  const std::size_t n = p.size();
  const std::size_t known = pending_.size();  // the particles before this step's new ones
  map_particles();
  displacement_factors(known);
  pressure_terms();
  gather_at_particles();
  // the loads first: the exchange predicts each particle's response to them
  const double rho = units_.density();
  const Vec3 gravity = dem_.config().gravity;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = 2.0 * p.radius[i], volume = M_PI / 6.0 * d * d * d;
    dem_.set_external_force(i, pressure_force_[i] - rho * volume * gravity);
  }
  exchange_coefficients();
  // what the exchange mispredicted last step (the particles' contacts changed within it), which
  // the particles felt and the fluid has not yet returned
  pending_.resize(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f;
    for (int d = 0; d < 3; ++d) f[d] = units_.force_to_lattice(pending_[i][d]);
    for (int t = 0; t < count_[i]; ++t) {
      const std::int32_t slot = mark_[cells_[i * map_size_ + t]] - 1;
      const double w = weights_[i * map_size_ + t];
      for (int d = 0; d < 3; ++d) field_[d][slot] -= w * f[d];
    }
  }
  write_force_field(std::int64_t(forced_.size()));
  fluid_.step(true, [this] { implicit_reaction(); });
  const double lattice_mass = units_.density() * std::pow(units_.dx(), 3);
  predicted_.resize(n);
  // Sub-steps: the drag K (U - v) toward the velocity U the exchange found, integrated exactly in
  // every kick (stable however short the particle's response time), U carried by the particle's
  // lump of fluid, which takes the drag's reaction and the predicted impulse's: it keeps U where
  // the exchange predicted the step and moves with the particle where a contact pushes it. A
  // reference held at U instead makes a particle pushed by a contact drag its cells' fluid as if
  // that fluid were immovable, an impulse K dt / m times the one that moves particle and fluid
  // together, which the cells then receive in the next step: at K dt / m = 14 (2 cells per
  // diameter, tau = 2), two particles that meet are thrown apart and the runs went unstable within
  // 600 steps. The fluid received the impulse the exchange predicted; what the DEM's drag gave
  // beyond it it receives in the next step (pending_).
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 seen;
    for (int d = 0; d < 3; ++d) seen[d] = seen_[d][i] * units_.dx() / units_.dt();
    if (count_[i] > 0) u_p_[i] = seen;
    for (int d = 0; d < 3; ++d) predicted_[i][d] = units_.force_to_si(impulse_[d][i]);
    dem_.set_relative_drag(i, coefficient_[i], 0.0, seen, p.w(i));
    dem_.set_drag_lump(i, lump_[i] * lattice_mass, predicted_[i]);
  }
  dem_.reset_drag_impulse();
  substeps_.run(
      dem_, [](int) {}, [](int) {});
  mean_drag_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    mean_drag_[i] = dem_.drag_impulse(i) / units_.dt();
    pending_[i] = mean_drag_[i] - predicted_[i];
  }
  ++steps_;
}

}  // namespace cloglb::coupling
