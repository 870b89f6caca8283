#include "coupling/resolved_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/substep_drag.hpp"

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

ResolvedCoupling::ResolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                                   const ResolvedCouplingConfig& config)
    : fluid_(fluid),
      dem_(dem),
      units_(units),
      config_(config),
      substeps_(dem, units.dt(), config.dem_substeps),
      ibm_(fluid, config.ibm) {}

// New particles become spheres; every sphere takes its particle's state in lattice units.
void ResolvedCoupling::sync_spheres() {
  const auto& p = dem_.particles();
  const double dx = units_.dx(), dt = units_.dt();
  while (ibm_.size() < p.size()) {
    const std::size_t i = ibm_.size();
    ibm_.add({to_lattice(p.x(i)), p.radius[i] / dx});
    before_.emplace_back();
    has_before_.push_back(false);
    force_.emplace_back(Vec3::Zero());
    torque_.emplace_back(Vec3::Zero());
    reaction_.emplace_back(Vec3::Zero());
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    ibm_.set_motion(int(i), to_lattice(p.x(i)), p.v(i) * dt / dx, p.w(i) * dt);
}

MemoryUse ResolvedCoupling::memory_use(double radius_cells, const IbmParams& params) {
  MemoryUse m = ImmersedSpheres::memory_use(radius_cells, params);
  // the drag reaction's shell cells: 4 pi R_s^2 cells of one thickness at R_s = R_c + 1.5
  const double shell = 4 * M_PI * std::pow(radius_cells + 2.0, 2);
  // (before and after a step; the shell's cells held for the step and listed per sphere)
  const double own = 2 * sizeof(InternalFluid) + sizeof(char) + 3 * sizeof(Vec3) +
                     2 * sizeof(double) + 2 * shell * sizeof(std::int64_t) +
                     sizeof(std::vector<std::int64_t>);
  m.per_particle += own;
  m.detail += ", control volume, loads and drag reaction " + std::to_string(int(own)) +
              " B per particle";
  return m;
}

std::vector<int> ResolvedCoupling::remove_particles(const std::vector<char>& flags) {
  const std::vector<int> map = dem_.remove_particles(flags);
  // spheres beyond ibm_.size() are not built yet (particles added since the last step)
  std::vector<int> sphere_map(map.begin(), map.begin() + std::min(map.size(), ibm_.size()));
  ibm_.remove(sphere_map);
  auto compact = [&](auto& v) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < sphere_map.size(); ++i)
      if (sphere_map[i] >= 0) v[sphere_map[i]] = v[i], ++n;
    v.resize(n);
  };
  compact(before_);
  compact(has_before_);
  compact(force_);
  compact(torque_);
  compact(reaction_);  // a removed particle's reaction leaves with it (through an outlet)
  return map;
}

void ResolvedCoupling::save_state(StateMap& s) const {
  auto& r = s.real["coupling/vectors"];
  r.clear();
  for (std::size_t i = 0; i < before_.size(); ++i)
    for (const Vec3* v : {&before_[i].momentum, &before_[i].angular_momentum, &force_[i],
                          &torque_[i]})
      r.insert(r.end(), v->data(), v->data() + 3);
  auto& volume = s.real["coupling/volume"];
  volume.clear();
  for (const auto& b : before_) volume.push_back(b.volume);
  s.integer["coupling/has_before"].assign(has_before_.begin(), has_before_.end());
  s.integer["coupling/steps"] = {steps_};
  auto& reaction = s.real["coupling/drag_reaction"];
  reaction.clear();
  for (const Vec3& f : reaction_) reaction.insert(reaction.end(), f.data(), f.data() + 3);
  s.real["coupling/marker_forces"] = ibm_.marker_forces();
}

void ResolvedCoupling::restore_state(const StateMap& s) {
  const auto& r = s.get_real("coupling/vectors");
  const auto& volume = s.get_real("coupling/volume");
  const auto& has = s.get_integer("coupling/has_before");
  const std::size_t n = has.size();
  if (r.size() != 12 * n || volume.size() != n)
    throw std::runtime_error("checkpoint state 'coupling' has a wrong size");
  const auto& p = dem_.particles();
  while (ibm_.size() < n)
    ibm_.add({to_lattice(p.x(ibm_.size())), p.radius[ibm_.size()] / units_.dx()});
  before_.assign(n, {});
  force_.assign(n, Vec3::Zero());
  torque_ = force_;
  has_before_.assign(has.begin(), has.end());
  for (std::size_t i = 0; i < n; ++i) {
    Vec3* v[] = {&before_[i].momentum, &before_[i].angular_momentum, &force_[i], &torque_[i]};
    for (int k = 0; k < 4; ++k)
      *v[k] = Vec3(r[12 * i + 3 * k], r[12 * i + 3 * k + 1], r[12 * i + 3 * k + 2]);
    before_[i].volume = volume[i];
  }
  steps_ = s.scalar("coupling/steps");
  // the drag reactions in transit (a checkpoint of a version without them has none pending)
  reaction_.assign(n, Vec3::Zero());
  if (s.real.count("coupling/drag_reaction")) {
    const auto& reaction = s.real.at("coupling/drag_reaction");
    if (reaction.size() != 3 * n)
      throw std::runtime_error("checkpoint state 'coupling/drag_reaction' has a wrong size");
    for (std::size_t i = 0; i < n; ++i)
      reaction_[i] = Vec3(reaction[3 * i], reaction[3 * i + 1], reaction[3 * i + 2]);
  }
  reaction_cells_.clear();  // a restarted fluid's force density starts from zero
  // the forcing solve's starting guess (a checkpoint without it starts that solve from zero)
  if (s.real.count("coupling/marker_forces")) ibm_.set_marker_forces(s.real.at("coupling/marker_forces"));
}

std::string ResolvedCoupling::summary() const {
  const auto& s = ibm_.forcing_statistics();
  if (s.solves == 0) return {};
  char line[256];
  std::snprintf(line, sizeof line,
                "immersed-boundary forcing: %.2f iterations per step on average, at most %d, "
                "slip tolerance %.2g; %lld of %lld steps not converged\n",
                double(s.iterations) / double(s.solves), s.most_iterations,
                ibm_.params().slip_tolerance, (long long)s.unconverged, (long long)s.solves);
  std::string out = line;
  const parallel::Comm& comm = fluid_.comm();
  if (comm.size() > 1 && steps_here_ > 0) {
    // (every rank calls this: the counts are summed over them)
    const double steps = double(steps_here_);
    const double neighbours = double(comm.sum(ibm_.bytes_to_neighbours())) / steps;
    const double reduced = double(ibm_.sums_reduced()) / steps;
    const double by_owner = double(ibm_.sums_by_owner() + sums_by_owner_) / steps;
    std::snprintf(line, sizeof line,
                  "immersed boundary over the ranks: %.3g MB sent per step between neighbours "
                  "(moments beyond the blocks, ghost markers); per step %.1f exact sums reduced "
                  "over all ranks (the forcing solve's), %.0f added up on the spheres' owners "
                  "(loads, control volumes)\n",
                  neighbours / 1e6, reduced, by_owner);
    out += line;
  }
  return out;
}

double ResolvedCoupling::control_radius(std::size_t i) const { return ibm_.forcing_radius(int(i)); }

void ResolvedCoupling::clear_drag_reactions() {
  double* F = fluid_.force_density();
  const std::int64_t N = fluid_.grid().ncell;
  for (std::int64_t c : reaction_cells_)
    for (int d = 0; d < 3; ++d) F[d * N + c] = 0.0;
  reaction_cells_.clear();
}

void ResolvedCoupling::spread_drag_reactions() {
  const auto& g = fluid_.grid();
  double* F = fluid_.force_density();
  const std::int64_t n = std::int64_t(reaction_.size());
  shells_.resize(reaction_.size());
  // the shells in parallel (each sphere its own list), the forces added in sphere order
#pragma omp parallel for schedule(dynamic) if (n > 1)
  for (std::int64_t s = 0; s < n; ++s) {
    auto& shell = shells_[s];
    shell.clear();
    if (reaction_[s].isZero()) continue;
    const Vec3 centre = ibm_.sphere(int(s)).centre;
    const double inner = control_radius(s) + 1.0, outer = inner + 1.0;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = int(std::floor(centre[a] - outer));
      hi[a] = int(std::ceil(centre[a] + outer));
    }
    // a cell clearly outside the shell by its squared distance is skipped before the exact test
    // (the margins are far above the rounding of either side, so the same cells pass)
    const double clearly_inside = inner * inner * (1 - 1e-9);
    const double clearly_outside = outer * outer * (1 + 1e-9);
    const BoxFluidCells cells(fluid_, lo, hi);
    if (!cells.any()) continue;  // another block's
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const double dy = j + 0.5 - centre[1], dz = k + 0.5 - centre[2];
        const double across = dy * dy + dz * dz;
        if (across > clearly_outside) continue;
        // the row's chord through the outer sphere, less the part clearly inside the inner one
        int first, last, hole_first = 1, hole_last = 0;
        row_within(centre[0], std::sqrt(std::max(0.0, outer * outer - across)), lo[0], hi[0],
                   first, last);
        if (across < inner * inner) {
          const double h = std::sqrt(inner * inner - across);
          hole_first = int(std::ceil(centre[0] - 0.5 - h)) + 1;
          hole_last = int(std::floor(centre[0] - 0.5 + h)) - 1;
        }
        for (int i = first; i <= last; ++i) {
          if (i >= hole_first && i <= hole_last) {
            i = hole_last;
            continue;
          }
          const Vec3 rel = Vec3(i + 0.5, j + 0.5, k + 0.5) - centre;
          const double r2 = rel.squaredNorm();
          if (r2 < clearly_inside || r2 > clearly_outside) continue;
          const double r = rel.norm();
          if (r < inner || r >= outer) continue;
          const std::int64_t idx = cells.at(i, j, k);
          if (idx >= 0) shell.push_back(idx);
        }
      }
  }
  // each shell's cells over every block
  std::vector<std::int64_t> counts(shells_.size());
  for (std::size_t s = 0; s < shells_.size(); ++s) counts[s] = std::int64_t(shells_[s].size());
  counts = fluid_.comm().sum(counts);
  for (std::int64_t s = 0; s < n; ++s) {
    const auto& shell = shells_[s];
    // a sphere walled in on every side keeps its drag's momentum in the walls
    if (shell.empty()) continue;
    const Vec3 f = reaction_[s] / double(counts[s]);
    for (std::int64_t c : shell)
      for (int d = 0; d < 3; ++d) F[d * g.ncell + c] += f[d];
    reaction_cells_.insert(reaction_cells_.end(), shell.begin(), shell.end());
  }
}

void ResolvedCoupling::step() {
  sync_spheres();
  const std::size_t n = ibm_.size();
  // the fluid in each control sphere moving with its particle: at the last step's position after
  // the last step, and at the current position after this one (Reynolds transport over a volume
  // that moves with the particle, Kempe & Froehlich 2012 eq. 19; a fixed volume would add the
  // momentum that the flow carries through the shell, which grows with Re). A new particle starts
  // from the current position.
  // (the spheres are the same on every rank, and so is which of them are new)
  std::vector<std::size_t> fresh;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  std::vector<int> owners;
  for (std::size_t i = 0; i < n; ++i)
    if (!has_before_[i]) {
      fresh.push_back(i);
      centres.push_back(ibm_.sphere(int(i)).centre);
      radii.push_back(control_radius(i));
      owners.push_back(ibm_.owner(int(i)));
    }
  if (!fresh.empty()) {
    const std::vector<InternalFluid> now = internal_fluid(fluid_, centres, radii, owners);
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      before_[fresh[k]] = now[k];
      has_before_[fresh[k]] = true;
    }
  }
  fluid_.step(true, [this] {
    clear_drag_reactions();
    ibm_.forcing();
    spread_drag_reactions();
  });
  auto& p = dem_.particles();
  const double rho_f = units_.density(), dx = units_.dx();
  const double nu = (fluid_.config().collision.tau - 0.5) / 3 * dx * dx / units_.dt();
  const Vec3 g = dem_.config().gravity;
  // the control volumes' integrals (exact: the same sums on any thread and rank count)
  centres.clear();
  radii.clear();
  owners.clear();
  for (std::size_t i = 0; i < n; ++i) {
    centres.push_back(ibm_.sphere(int(i)).centre);
    radii.push_back(control_radius(i));
    owners.push_back(ibm_.owner(int(i)));
  }
  after_ = internal_fluid(fluid_, centres, radii, owners);
  if (fluid_.comm().size() > 1)
    sums_by_owner_ += kInternalFluidSums * std::int64_t(n + fresh.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double Rc = control_radius(i);
    const InternalFluid& after = after_[i];
    const Vec3 F = ibm_.force(int(i)) + (after.momentum - before_[i].momentum);
    const Vec3 T = ibm_.torque(int(i)) + (after.angular_momentum - before_[i].angular_momentum);
    before_[i] = after;
    Vec3 Fc, Tc;
    for (int d = 0; d < 3; ++d) {
      Fc[d] = units_.force_to_si(F[d]);
      Tc[d] = units_.force_to_si(T[d]) * dx;
    }
    // the shell between R and R_c moves with the particle: the DEM accelerates particle and
    // shell together under F_c and every other force of the sub-step, as it is evaluated
    const double R = p.radius[i], Rs = Rc * dx;
    const double shell_mass = rho_f * 4.0 / 3.0 * M_PI * (std::pow(Rs, 3) - std::pow(R, 3));
    const double shell_inertia = rho_f * 8.0 / 15.0 * M_PI * (std::pow(Rs, 5) - std::pow(R, 5));
    dem_.set_added_inertia(i, shell_mass, shell_inertia);
    force_[i] = Fc;
    torque_[i] = Tc;
    const double volume = 4.0 / 3.0 * M_PI * R * R * R;
    dem_.set_external_force(i, force_[i] - rho_f * volume * g);
    dem_.set_external_torque(i, torque_[i]);
    // the motion the grid will only see in later steps meets its drag in the sub-steps
    const SubstepDrag drag = substep_drag(rho_f * nu, nu, R, units_.dt());
    dem_.set_relative_drag(i, drag.translational, drag.rotational, p.v(i), p.w(i));
  }
  dem_.reset_drag_impulse();
  substeps_.run(dem_, [](int) {}, [](int) {});
  // the fluid takes the opposite of the drag's momentum in the next step (lattice force)
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      reaction_[i][d] = -units_.force_to_lattice(dem_.drag_impulse(i)[d] / units_.dt());
  ++steps_;
  ++steps_here_;
}

}  // namespace cloglb::coupling
